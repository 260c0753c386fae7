// End to end: a conversation about an object the captioner could not name for sure.
// ttr-stack (all five services) gets "bring me the horse" with a scene in which one box
// is captioned both as a horse and as a cow (a dense captioner's alternatives, as
// services/captioning writes them for close classes): grounding must make it one
// candidate, and the robot's question must say the name is uncertain. Then the same
// with Debian's person.jpg through the real captioner (NanoDet calls its horse a cow).
#include <iostream>
#include <string>

#include "absl/strings/match.h"
#include "gtest/gtest.h"
#include "tests/captioning/stack_resolve.h"

namespace {

void AddRegion(const std::string& caption, float x, float y, float w, float h, float score,
               ttr::v1::Scene* scene) {
  ttr::v1::Region* r = scene->mutable_regions()->add_regions();
  r->set_caption(caption);
  r->mutable_box()->set_x(x);
  r->mutable_box()->set_y(y);
  r->mutable_box()->set_w(w);
  r->mutable_box()->set_h(h);
  r->set_score(score);
}

TEST(UncertainNameE2eTest, QuestionSaysTheObjectOnlyLooksLikeAHorse) {
  ttr::v1::ResolveRequest request;
  request.set_robot_id("e2e-uncertain-name");
  request.set_turn(0);
  request.mutable_instruct()->set_instruction("bring me the horse");
  ttr::v1::Scene* scene = request.mutable_instruct()->mutable_scene();
  // As the captioner writes a detection scored cow 0.52, horse 0.48 (close classes).
  AddRegion("a white cow on the right", 405, 140, 197, 207, 0.52f, scene);
  AddRegion("the cow is white", 397, 132, 213, 223, 0.49f, scene);
  AddRegion("white cow", 409, 144, 189, 199, 0.46f, scene);
  AddRegion("a white horse on the right", 405, 140, 197, 207, 0.48f, scene);
  AddRegion("white horse", 405, 140, 197, 207, 0.45f, scene);
  AddRegion("a black dog on the left", 65, 263, 137, 82, 0.8f, scene);
  AddRegion("black dog", 68, 266, 131, 77, 0.75f, scene);
  absl::StatusOr<ttr::v1::ResolveResponse> resolved =
      captioning_test::ResolveOnStack(request, /*require_model=*/false);
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  const ttr::v1::ResolveResponse& response = *resolved;
  int on_the_box = 0;
  for (const auto& c : response.candidates()) on_the_box += c.box().x() < 400 ? 0 : 1;
  EXPECT_EQ(on_the_box, 1) << response.DebugString();  // one object, not a cow and a horse
  ASSERT_TRUE(response.has_question()) << response.DebugString();
  EXPECT_TRUE(absl::StrContains(response.question().text(), "looks like a white horse"))
      << response.question().text();
  std::cout << "say: " << response.question().text() << "\n";
}

// The same through the real captioner: in Debian's darknet person.jpg NanoDet scores the
// horse as a cow (0.45) with horse close behind (0.36); "bring me the horse" must get
// one candidate on it and a question that says it only looks like a horse.
TEST(UncertainNameE2eTest, ThePhotoOfAHorseTheDetectorCallsACow) {
  const std::string image = captioning_test::ReadAll(captioning_test::PhotoPath("person.jpg"));
  ASSERT_FALSE(image.empty()) << captioning_test::kSetupHint;
  ttr::v1::ResolveRequest request;
  request.set_robot_id("e2e-uncertain-photo");
  request.set_turn(0);
  request.mutable_instruct()->set_instruction("bring me the horse");
  request.mutable_instruct()->mutable_scene()->set_image(image);
  absl::StatusOr<ttr::v1::ResolveResponse> resolved =
      captioning_test::ResolveOnStack(request, /*require_model=*/true);
  ASSERT_TRUE(resolved.ok()) << resolved.status();
  const ttr::v1::ResolveResponse& response = *resolved;
  int on_the_horse = 0;  // the horse is at x 405-602 (data/captioning/photo_objects.jsonl)
  for (const auto& c : response.candidates()) on_the_horse += c.box().x() < 380 ? 0 : 1;
  EXPECT_EQ(on_the_horse, 1) << response.DebugString();
  ASSERT_TRUE(response.has_question()) << response.DebugString();
  EXPECT_TRUE(absl::StrContains(response.question().text(), "looks like a white horse"))
      << response.question().text();
  std::cout << "say: " << response.question().text() << "\n";
}

}  // namespace
