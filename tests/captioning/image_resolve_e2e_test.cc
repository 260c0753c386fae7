// End to end with a real photo: ttr-stack (all five services, the converted NanoDet
// detector) gets "bring me the dog" with Debian's darknet dog.jpg as the scene and must
// answer with candidates, and a question or a plan, that name the dog it saw.
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "gtest/gtest.h"
#include "grpcpp/grpcpp.h"
#include "tests/captioning/test_paths.h"
#include "tests/common/subprocess.h"
#include "ttr/v1/session.grpc.pb.h"

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ImageResolveE2eTest, BringMeTheDogOnTheDarknetPhotoNamesTheDog) {
  const std::string image = ReadAll(captioning_test::PhotoPath("dog.jpg"));
  ASSERT_FALSE(image.empty()) << captioning_test::kSetupHint;
  const std::string models = captioning_test::BuildDir() + "/models";
  auto stack = testing_util::StartServer(
      "ttr-stack", {"--captioning_models_dir=" + models, "--captioning_require_model=true",
                    "--language_models_dir=" + models});
  ASSERT_TRUE(stack.ok()) << stack.status();
  auto stub = ttr::v1::SessionService::NewStub(
      grpc::CreateChannel(stack->address(), grpc::InsecureChannelCredentials()));
  ttr::v1::ResolveRequest request;
  request.set_robot_id("e2e-camera");
  request.set_turn(0);
  request.mutable_instruct()->set_instruction("bring me the dog");
  request.mutable_instruct()->mutable_scene()->set_image(image);
  ttr::v1::ResolveResponse response;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  grpc::Status status = stub->Resolve(&context, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_code() << " " << status.error_message();
  ASSERT_GT(response.candidates_size(), 0) << response.DebugString();
  bool candidate_names_dog = false;
  for (const auto& c : response.candidates()) {
    candidate_names_dog = candidate_names_dog || absl::StrContains(c.caption(), "dog");
  }
  EXPECT_TRUE(candidate_names_dog) << response.DebugString();
  ASSERT_TRUE(response.has_question() || response.has_plan()) << response.DebugString();
  if (response.has_question()) {
    EXPECT_TRUE(absl::StrContains(absl::AsciiStrToLower(response.question().text()), "dog"))
        << response.question().text();
  } else {
    bool grounded_dog = false;
    for (const auto& action : response.plan().actions()) {
      for (const auto& argument : action.arguments()) {
        grounded_dog = grounded_dog || (argument.has_object() &&
                                        absl::StrContains(argument.object().caption(), "dog"));
      }
    }
    EXPECT_TRUE(grounded_dog) << response.DebugString();
  }
  std::cout << "say: " << response.say() << "\n";
}

}  // namespace
