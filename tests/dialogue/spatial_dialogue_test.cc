// Specification of a spatial dialogue (issue 13): "grab the mug" in front of a
// red cup on the left and a white cup in the middle, with a laptop right of the
// white cup and no caption linking them. The question names the options; the
// answer "the one next to the laptop" picks the white cup from the boxes; and
// when the question itself names the landmark, answering with it works too.
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"

namespace dialogue {
namespace {

using ::testing::HasSubstr;

class SpatialDialogueTest : public ::testing::Test {
 protected:
  SpatialDialogueTest() {
    Candidate red, white;
    red.caption = "a red cup";
    red.box = {80, 220, 50, 60};
    red.region_indices = {0};
    white.caption = "a white cup";
    white.box = {300, 215, 50, 62};
    white.region_indices = {1};
    candidates_ = {red, white};
    scene_ = {{{80, 220, 50, 60}, "a red cup"},
              {{300, 215, 50, 62}, "a white cup"},
              {{370, 180, 160, 100}, "a silver laptop"},
              {{0, 280, 640, 200}, "a wooden table"}};
  }

  Question AskAA(int phrasing) const {
    AskInput in;
    in.state = State::kAA;
    in.argument.text = "the mug";
    in.candidates = candidates_;
    in.scene_regions = scene_;
    in.seed = 3;  // Phrasing == attempt.
    in.attempt = phrasing;
    absl::StatusOr<AskResult> r = Ask(in, AskOptions());
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() && r->question.has_value() ? *r->question : Question();
  }

  Interpretation Answer(const Question& q, const std::string& answer) const {
    InterpretInput in;
    in.answer = answer;
    in.question = q;
    in.candidates = candidates_;
    in.argument.text = "the mug";
    in.scene_regions = scene_;
    in.image_width = 640;
    return Interpret(in, InterpretOptions());
  }

  std::vector<Candidate> candidates_;
  std::vector<Region> scene_;
};

TEST_F(SpatialDialogueTest, AskNamesTheOptionsByColour) {
  EXPECT_EQ(AskAA(0).text, "I see a red cup and a white cup. Which one did you mean?");
}

TEST_F(SpatialDialogueTest, TheOneNextToTheLaptopIsTheWhiteCup) {
  const Question q = AskAA(0);
  for (const char* answer : {"the one next to the laptop", "the cup by the laptop",
                             "the one beside the computer", "uh the one near the laptop",
                             "the one closest to the laptop"}) {
    Interpretation r = Answer(q, answer);
    EXPECT_EQ(r.act, Act::kSelect) << answer;
    EXPECT_EQ(r.choice, 1) << answer;
  }
}

TEST_F(SpatialDialogueTest, TheOneOnTheLeftOfTheLaptopIsAmbiguousButTheFarOneIsNot) {
  const Question q = AskAA(0);
  // Both cups are left of the laptop: the relation does not narrow them, so the
  // reply is read as a new description.
  EXPECT_EQ(Answer(q, "the one on the left of the laptop").act, Act::kRephrase);
  EXPECT_EQ(Answer(q, "the one on the table").act, Act::kRephrase);
}

TEST_F(SpatialDialogueTest, QuestionNamesTheLandmarkAndTheAnswerUsesIt) {
  const Question q = AskAA(2);
  EXPECT_EQ(q.text, "Do you mean the red cup or the cup next to the laptop?");
  EXPECT_EQ(q.options[1].label, "cup next to the laptop");
  Interpretation r = Answer(q, "the cup next to the laptop");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  r = Answer(q, "the red one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
}

TEST_F(SpatialDialogueTest, ALandmarkThatIsNotInTheSceneIsANewDescription) {
  Interpretation r = Answer(AskAA(0), "the one next to the sink");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.new_description, "the mug next to the sink");
}

TEST(SpatialLookAlikesTest, AskPlacesOneLookAlikeByItsLandmark) {
  Candidate left, right;
  left.caption = right.caption = "a white cup";
  left.box = {80, 220, 50, 60};
  right.box = {300, 215, 50, 62};
  AskInput in;
  in.state = State::kAOA;
  in.argument.text = "the cup";
  in.candidates = {left, right};
  in.scene_regions = {{{370, 180, 160, 100}, "a laptop"}};
  in.seed = 3;
  in.attempt = 2;
  absl::StatusOr<AskResult> r = Ask(in, AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->text,
            "I can see 2 white cups, one on the left and one next to the laptop. Which one "
            "should it be?");
  InterpretInput answer;
  answer.answer = "the one by the laptop";
  answer.question = *r->question;
  answer.candidates = in.candidates;
  answer.argument = in.argument;
  answer.scene_regions = in.scene_regions;
  Interpretation read = Interpret(answer, InterpretOptions());
  EXPECT_EQ(read.act, Act::kSelect);
  EXPECT_EQ(read.choice, 1);
}

}  // namespace
}  // namespace dialogue
