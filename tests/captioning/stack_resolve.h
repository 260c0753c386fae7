// One Resolve turn against a fresh ttr-stack (all five services) with the build's models,
// for the captioning end-to-end tests. Header-only; each call starts its own stack.
#ifndef TTR_TESTS_CAPTIONING_STACK_RESOLVE_H_
#define TTR_TESTS_CAPTIONING_STACK_RESOLVE_H_

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "grpcpp/grpcpp.h"
#include "tests/captioning/test_paths.h"
#include "tests/common/subprocess.h"
#include "ttr/v1/session.grpc.pb.h"

namespace captioning_test {

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts ttr-stack (the detector model required when `require_model`) and sends
// `request` with a 60 s deadline.
inline absl::StatusOr<ttr::v1::ResolveResponse> ResolveOnStack(
    const ttr::v1::ResolveRequest& request, bool require_model) {
  const std::string models = BuildDir() + "/models";
  auto stack = testing_util::StartServer(
      "ttr-stack", {"--captioning_models_dir=" + models,
                    std::string("--captioning_require_model=") + (require_model ? "true" : "false"),
                    "--language_models_dir=" + models});
  if (!stack.ok()) return stack.status();
  auto stub = ttr::v1::SessionService::NewStub(
      grpc::CreateChannel(stack->address(), grpc::InsecureChannelCredentials()));
  ttr::v1::ResolveResponse response;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  grpc::Status status = stub->Resolve(&context, request, &response);
  if (!status.ok()) {
    return absl::InternalError(absl::StrCat("Resolve: ", status.error_code(), " ",
                                            status.error_message()));
  }
  return response;
}

}  // namespace captioning_test

#endif  // TTR_TESTS_CAPTIONING_STACK_RESOLVE_H_
