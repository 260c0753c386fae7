// End to end with a real photo: ttr-stack (all five services, the converted NanoDet
// detector) gets "bring me the dog" with Debian's darknet dog.jpg as the scene and must
// answer with candidates, and a question or a plan, that name the dog it saw.
#include <iostream>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "gtest/gtest.h"
#include "tests/captioning/stack_resolve.h"

namespace {

TEST(ImageResolveE2eTest, BringMeTheDogOnTheDarknetPhotoNamesTheDog) {
  const std::string image = captioning_test::ReadAll(captioning_test::PhotoPath("dog.jpg"));
  ASSERT_FALSE(image.empty()) << captioning_test::kSetupHint;
  ttr::v1::ResolveRequest request;
  request.set_robot_id("e2e-camera");
  request.set_turn(0);
  request.mutable_instruct()->set_instruction("bring me the dog");
  request.mutable_instruct()->mutable_scene()->set_image(image);
  absl::StatusOr<ttr::v1::ResolveResponse> resolved =
      captioning_test::ResolveOnStack(request, /*require_model=*/true);
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  const ttr::v1::ResolveResponse& response = *resolved;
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
