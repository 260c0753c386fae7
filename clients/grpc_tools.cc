#include "clients/grpc_tools.h"

#include <thread>

#include <google/protobuf/descriptor.pb.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/grpc_status.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"

namespace clients {
namespace {

namespace refl = grpc::reflection::v1alpha;

absl::StatusOr<refl::ServerReflectionResponse> ReflectOnce(grpc::Channel& channel,
                                                           const refl::ServerReflectionRequest& req,
                                                           absl::Duration timeout) {
  auto stub = refl::ServerReflection::NewStub(
      std::shared_ptr<grpc::Channel>(&channel, [](grpc::Channel*) {}));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  auto stream = stub->ServerReflectionInfo(&context);
  refl::ServerReflectionResponse response;
  if (!stream->Write(req) || !stream->Read(&response)) {
    stream->WritesDone();
    return common::FromGrpcStatus(stream->Finish());
  }
  stream->WritesDone();
  grpc::Status status = stream->Finish();
  if (!status.ok()) return common::FromGrpcStatus(status);
  if (response.has_error_response()) {
    return absl::Status(static_cast<absl::StatusCode>(response.error_response().error_code()),
                        response.error_response().error_message());
  }
  return response;
}

}  // namespace

std::shared_ptr<grpc::Channel> InsecureChannel(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  args.SetMaxSendMessageSize(64 << 20);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

absl::StatusOr<std::string> CheckHealth(grpc::Channel& channel, const std::string& service,
                                        absl::Duration timeout) {
  auto stub = grpc::health::v1::Health::NewStub(
      std::shared_ptr<grpc::Channel>(&channel, [](grpc::Channel*) {}));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  grpc::Status status = stub->Check(&context, request, &response);
  if (!status.ok()) return common::FromGrpcStatus(status);
  return grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
}

absl::Status WaitUntilServing(grpc::Channel& channel, const std::vector<std::string>& services,
                              absl::Duration timeout) {
  const absl::Time deadline = absl::Now() + timeout;
  std::string last = "no answer";
  while (absl::Now() < deadline) {
    bool all = true;
    for (const std::string& name : services) {
      absl::StatusOr<std::string> s = CheckHealth(channel, name, absl::Milliseconds(500));
      if (!s.ok() || *s != "SERVING") {
        all = false;
        last = absl::StrCat(name, ": ", s.ok() ? *s : s.status().ToString());
        break;
      }
    }
    if (all) return absl::OkStatus();
    channel.WaitForConnected(absl::ToChronoTime(absl::Now() + absl::Milliseconds(100)));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return absl::DeadlineExceededError(
      absl::StrCat("not SERVING after ", absl::FormatDuration(timeout), " (", last, ")"));
}

absl::StatusOr<std::vector<std::string>> ListServicesByReflection(grpc::Channel& channel,
                                                                  absl::Duration timeout) {
  refl::ServerReflectionRequest request;
  request.set_list_services("*");
  absl::StatusOr<refl::ServerReflectionResponse> response = ReflectOnce(channel, request, timeout);
  if (!response.ok()) return response.status();
  std::vector<std::string> names;
  for (const auto& s : response->list_services_response().service()) names.push_back(s.name());
  return names;
}

absl::StatusOr<std::vector<std::string>> ListMethodsByReflection(grpc::Channel& channel,
                                                                 const std::string& service,
                                                                 absl::Duration timeout) {
  refl::ServerReflectionRequest request;
  request.set_file_containing_symbol(service);
  absl::StatusOr<refl::ServerReflectionResponse> response = ReflectOnce(channel, request, timeout);
  if (!response.ok()) return response.status();
  for (const std::string& bytes : response->file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    if (!file.ParseFromString(bytes)) continue;
    for (const auto& s : file.service()) {
      if (absl::StrCat(file.package(), ".", s.name()) != service) continue;
      std::vector<std::string> methods;
      for (const auto& m : s.method()) methods.push_back(m.name());
      return methods;
    }
  }
  return absl::NotFoundError(absl::StrCat("reflection has no service ", service));
}

}  // namespace clients
