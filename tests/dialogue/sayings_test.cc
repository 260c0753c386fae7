// dialogue::Say: every saying's words, the slots each needs, and the phrasing
// chosen by the seed.
#include "services/dialogue/sayings.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace dialogue {
namespace {

using ::testing::HasSubstr;

SayingInput Of(SayingKind kind, uint64_t seed = 0) {
  SayingInput in;
  in.kind = kind;
  in.seed = seed;
  return in;
}

std::string Text(const SayingInput& in) {
  absl::StatusOr<Saying> said = Say(in);
  EXPECT_TRUE(said.ok()) << said.status();
  return said.ok() ? said->text : "";
}

TEST(SayingsTest, WillLookNamesTheObjectAndTheMapArea) {
  SayingInput in = Of(SayingKind::kWillLook);
  in.object = "the red cup";
  in.area = "kitchen";
  in.place = "from the kitchen";
  EXPECT_EQ(Text(in), "OK, I'll look for the red cup in the kitchen.");
}

TEST(SayingsTest, WillLookUsesThePlaceAsSaidWithoutAnArea) {
  SayingInput in = Of(SayingKind::kWillLook);
  in.object = "the cup";
  in.place = "on the table";
  EXPECT_EQ(Text(in), "OK, I'll look for the cup on the table.");
  in.place.clear();
  EXPECT_EQ(Text(in), "OK, I'll look for the cup.");
}

TEST(SayingsTest, WillLookNeedsAnObject) {
  EXPECT_EQ(Say(Of(SayingKind::kWillLook)).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(Say(Of(SayingKind::kWillLook)).status().message(), HasSubstr("object"));
}

TEST(SayingsTest, WillDoSaysTheGoalOfAMotionTask) {
  SayingInput in = Of(SayingKind::kWillDo);
  in.task_text = "Go to the corridor";
  in.goal = "to the corridor";
  EXPECT_EQ(Text(in), "OK, I'll go to the corridor.");
}

TEST(SayingsTest, WillDoRepeatsTheInstructionInLowerCase) {
  SayingInput in = Of(SayingKind::kWillDo);
  in.task_text = "Switch ON the lamp";
  EXPECT_EQ(Text(in), "OK, I'll switch on the lamp.");
  EXPECT_EQ(Say(Of(SayingKind::kWillDo)).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SayingsTest, CannotPlanGivesTheReason) {
  SayingInput in = Of(SayingKind::kCannotPlan);
  in.reason = "no plan within 12 steps";
  EXPECT_EQ(Text(in), "Sorry, I can't plan that: no plan within 12 steps.");
  EXPECT_EQ(Say(Of(SayingKind::kCannotPlan)).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SayingsTest, FixedSentencesOfStopping) {
  EXPECT_EQ(Text(Of(SayingKind::kStopped)), "OK, I'll stop.");
  EXPECT_EQ(Text(Of(SayingKind::kCancelled)), "OK, I've cancelled the task.");
  EXPECT_EQ(Text(Of(SayingKind::kDeclined)),
            "OK, I'll stop here. Tell me if you want something else.");
  EXPECT_EQ(Text(Of(SayingKind::kTooManyQuestions)),
            "Sorry, I couldn't work out which one you mean, so I'll stop here.");
  EXPECT_THAT(Text(Of(SayingKind::kStillUnclear)), HasSubstr("still don't understand"));
  EXPECT_THAT(Text(Of(SayingKind::kNotUnderstood)), HasSubstr("didn't understand what to do"));
}

TEST(SayingsTest, AskObjectAlwaysAsksWhichObject) {
  ASSERT_EQ(PhrasingCount(SayingKind::kAskObject), 2);
  for (uint64_t seed = 0; seed < 2; ++seed) {
    absl::StatusOr<Saying> said = Say(Of(SayingKind::kAskObject, seed));
    ASSERT_TRUE(said.ok());
    EXPECT_EQ(said->phrasing, static_cast<int>(seed));
    EXPECT_THAT(said->text, HasSubstr("Which object do you mean?"));
  }
}

TEST(SayingsTest, SeedChoosesThePhrasingOfADescriptionRequest) {
  ASSERT_EQ(PhrasingCount(SayingKind::kAskDescription), 3);
  ASSERT_EQ(PhrasingCount(SayingKind::kAskDescriptionAgain), 2);
  EXPECT_EQ(Text(Of(SayingKind::kAskDescription, 0)),
            "OK, not that one. What should I look for instead?");
  EXPECT_EQ(Text(Of(SayingKind::kAskDescription, 4)),
            "All right. Can you describe the one you want?");
  EXPECT_EQ(Say(Of(SayingKind::kAskDescription, 5))->phrasing, 2);
  EXPECT_THAT(Text(Of(SayingKind::kAskDescriptionAgain, 3)), HasSubstr("Which object do you mean?"));
  EXPECT_EQ(PhrasingCount(SayingKind::kStopped), 1);
}

}  // namespace
}  // namespace dialogue
