// Specification of the question templates: every state's text for fixed seeds,
// grammar (a/an, plurals, two colours), options, asking again in other words.
#include "services/dialogue/question.h"

#include <set>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/dialogue/dialogue_test_util.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;
using ::testing::Field;

using dialogue_test::Cand;

// Seed 3 starts at phrasing 0, so attempt k gives phrasing k.
constexpr uint64_t kSeed = 3;

AskInput Input(State state, const std::string& argument, std::vector<Candidate> candidates,
               int attempt = 0, uint64_t seed = kSeed) {
  AskInput in;
  in.state = state;
  in.argument.text = argument;
  in.candidates = std::move(candidates);
  in.attempt = attempt;
  in.seed = seed;
  return in;
}

std::string Text(const AskInput& in) {
  absl::StatusOr<AskResult> r = Ask(in, AskOptions());
  EXPECT_TRUE(r.ok()) << r.status();
  if (!r.ok() || !r->question.has_value()) return r.ok() ? r->acknowledgement : "";
  return r->question->text;
}

TEST(QuestionTest, SeedChoosesThePhrasing) {
  absl::StatusOr<AskResult> r =
      Ask(Input(State::kIMA, "the cup", {Cand("a red cup", 10)}), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->phrasing, 0);
  r = Ask(Input(State::kIMA, "the cup", {Cand("a red cup", 10)}, 0, /*seed=*/0), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->phrasing, 1);
  EXPECT_EQ(r->question->text, "There is a red cup here. Is that the one?");
}

// The captioner named the candidate's box two ways: the question says the name is a guess.
TEST(QuestionTest, UncertainNameSaysItLooksLikeOne) {
  Candidate horse = Cand("a white horse", 100, 100, 200, 150);
  horse.region_indices = {1};
  AskInput in = Input(State::kIMA, "the horse", {horse});
  in.scene_regions = {{{100, 100, 200, 150}, "a white cow"},
                      {{100, 100, 200, 150}, "a white horse"},
                      {{400, 100, 50, 50}, "a brown dog"}};
  EXPECT_EQ(Text(in), "I see something that looks like a white horse. Should I continue?");
  in.attempt = 2;
  EXPECT_EQ(Text(in), "I found something that looks like a white horse. Shall I go ahead with it?");
  // Another box (not the same detection) or the same name: sure of the name.
  in.attempt = 0;
  in.scene_regions[0].box = {103, 100, 200, 150};
  EXPECT_EQ(Text(in), "I see a white horse. Should I continue?");
  in.scene_regions[0] = {{100, 100, 200, 150}, "white horses"};
  EXPECT_EQ(Text(in), "I see a white horse. Should I continue?");
}

// People's descriptions of one object name it several ways (a cup, a mug), on its own
// box or on one box: that is no doubt about the name.
TEST(QuestionTest, OneObjectDescribedWithSynonymsIsNotAnUncertainName) {
  Candidate cup = Cand("a red cup", 100, 100, 60, 80);
  cup.region_indices = {0, 1};
  AskInput in = Input(State::kIMA, "the cup", {cup});
  in.scene_regions = {{{100, 100, 60, 80}, "a red cup"},
                      {{101, 99, 58, 82}, "a small red bowl"},  // Its own box: no guess.
                      {{300, 100, 50, 50}, "a laptop"}};
  EXPECT_EQ(Text(in), "I see a red cup. Should I continue?");
  in.scene_regions[1] = {{100, 100, 60, 80}, "a red mug"};  // Same box, a synonym.
  EXPECT_EQ(Text(in), "I see a red cup. Should I continue?");
  in.scene_regions[1] = {{100, 100, 60, 80}, "a red bowl"};  // Same box, another object.
  EXPECT_EQ(Text(in), "I see something that looks like a red cup. Should I continue?");
}

TEST(QuestionTest, AmbiguousAttributeListsCandidatesByTheirAttributes) {
  std::vector<Candidate> c = {Cand("a red cup", 80), Cand("a white cup", 300)};
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c, 0)),
            "I see a red cup and a white cup. Which one did you mean?");
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c, 1)),
            "There's a red cup and a white cup here. Which one do you want?");
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c, 2)), "Do you mean the red cup or the white cup?");
}

TEST(QuestionTest, AmbiguousAttributeOmitsSharedAttributesAndUsesAn) {
  std::vector<Candidate> c = {Cand("an orange plastic cup", 80), Cand("a white plastic cup", 300),
                              Cand("a blue plastic cup", 500)};
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c)),
            "I see an orange cup, a white cup and a blue cup. Which one did you mean?");
}

TEST(QuestionTest, AmbiguousAttributeNamesTwoColourCandidates) {
  std::vector<Candidate> c = {Cand("a red and white mug", 80), Cand("a black mug", 300)};
  EXPECT_EQ(Text(Input(State::kAA, "the mug", c)),
            "I see a red and white mug and a black mug. Which one did you mean?");
}

TEST(QuestionTest, AmbiguousAttributeFallsBackToPositionWhenAttributesTie) {
  std::vector<Candidate> c = {Cand("a red cup", 300), Cand("a red cup", 80),
                              Cand("a white cup", 500)};
  absl::StatusOr<AskResult> r = Ask(Input(State::kAA, "the cup", c), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->text,
            "I see a red cup on the right, a red cup on the left and a white cup. Which one did "
            "you mean?");
  EXPECT_EQ(r->question->expected_answer, AnswerKind::kChoice);
  EXPECT_THAT(r->question->options,
              ElementsAre(Field(&Option::label, "red cup on the right"),
                          Field(&Option::label, "red cup on the left"),
                          Field(&Option::label, "white cup")));
  EXPECT_THAT(r->question->options,
              ElementsAre(Field(&Option::candidate_index, 0), Field(&Option::candidate_index, 1),
                          Field(&Option::candidate_index, 2)));
}

TEST(QuestionTest, AmbiguousAttributeSummarisesBeyondTheListedLimit) {
  std::vector<Candidate> c = {Cand("a red cup", 10), Cand("a blue cup", 100),
                              Cand("a green cup", 200), Cand("a white cup", 300),
                              Cand("a black cup", 400), Cand("a pink cup", 500)};
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c)),
            "I see a red cup, a blue cup, a green cup and 3 others. Which one did you mean?");
  EXPECT_EQ(Text(Input(State::kAA, "the cup", c, 2)),
            "Do you mean the red cup, the blue cup, the green cup or one of the 3 others?");
}

TEST(QuestionTest, AmbiguousObjectStatesOnlyWhatTheRobotSees) {
  std::vector<Candidate> c = {Cand("a blue cup", 400), Cand("a blue cup", 60)};
  EXPECT_EQ(Text(Input(State::kAOA, "the red cup", c, 0)),
            "I see 2 blue cups. Which one did you mean?");
  EXPECT_EQ(Text(Input(State::kAOA, "the red cup", c, 1)),
            "There are 2 blue cups here. Which one do you want?");
  EXPECT_EQ(Text(Input(State::kAOA, "the red cup", c, 2)),
            "I can see 2 blue cups, one on the left and one on the right. Which one should it be?");
}

TEST(QuestionTest, AmbiguousObjectOffersPositionsLeftToRight) {
  std::vector<Candidate> c = {Cand("a glass", 400), Cand("a glass", 60), Cand("a glass", 230)};
  absl::StatusOr<AskResult> r = Ask(Input(State::kAOA, "the glass", c), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->text, "I see 3 glasses. Which one did you mean?");
  EXPECT_THAT(r->question->options,
              ElementsAre(Field(&Option::candidate_index, 1), Field(&Option::candidate_index, 2),
                          Field(&Option::candidate_index, 0)));
  EXPECT_THAT(r->question->options, ElementsAre(Field(&Option::label, "the one on the left"),
                                                Field(&Option::label, "the one in the middle"),
                                                Field(&Option::label, "the one on the right")));
}

TEST(QuestionTest, AmbiguousObjectPluralisesIrregularNouns) {
  EXPECT_EQ(Text(Input(State::kAOA, "the knife", {Cand("a knife", 1), Cand("a knife", 100)})),
            "I see 2 knives. Which one did you mean?");
  EXPECT_EQ(Text(Input(State::kAOA, "the box", {Cand("a box", 1), Cand("a box", 100)})),
            "I see 2 boxes. Which one did you mean?");
  EXPECT_EQ(Text(Input(State::kAOA, "the battery",
                       {Cand("a battery", 1), Cand("a battery", 100)})),
            "I see 2 batteries. Which one did you mean?");
}

TEST(QuestionTest, ImplicitAttributeNamesTheCandidate) {
  std::vector<Candidate> c = {Cand("a red plastic cup", 80)};
  EXPECT_EQ(Text(Input(State::kIMA, "the cup", c, 0)), "I see a red plastic cup. Should I continue?");
  EXPECT_EQ(Text(Input(State::kIMA, "the cup", c, 1)),
            "There is a red plastic cup here. Is that the one?");
  EXPECT_EQ(Text(Input(State::kIMA, "the cup", c, 2)),
            "I found a red plastic cup. Shall I go ahead with it?");
  EXPECT_EQ(Text(Input(State::kIMA, "the apple", {Cand("an orange apple", 80)})),
            "I see an orange apple. Should I continue?");
}

TEST(QuestionTest, AttributeMismatchSaysWhatItSees) {
  std::vector<Candidate> c = {Cand("a blue plastic cup", 80)};
  EXPECT_EQ(Text(Input(State::kAM, "the red cup", c, 0)),
            "I see a plastic cup, but it's blue. Should I continue?");
  EXPECT_EQ(Text(Input(State::kAM, "the red cup", c, 1)),
            "The only plastic cup I can see is blue. Is that OK?");
  EXPECT_EQ(Text(Input(State::kAM, "the red cup", c, 2)),
            "I found a plastic cup, but it's blue, not red. Should I go ahead?");
}

TEST(QuestionTest, AttributeNotFoundAsksAboutTheArgumentsAttribute) {
  std::vector<Candidate> c = {Cand("a plastic bottle", 80)};
  EXPECT_EQ(Text(Input(State::kANF, "the green bottle", c, 0)),
            "I see a plastic bottle, but I'm not sure if it's green. Should I continue?");
  EXPECT_EQ(Text(Input(State::kANF, "the green bottle", c, 1)),
            "There is a plastic bottle here, but I can't tell if it's green. Is that the one?");
  EXPECT_EQ(Text(Input(State::kANF, "the green bottle", c, 2)),
            "I found a plastic bottle; I can't see whether it's green. Should I go ahead?");
}

TEST(QuestionTest, AModifierWithAPossessiveKeepsItsApostrophe) {
  // The argument's only modifier is a possessive: the question writes it as a word.
  std::vector<Candidate> c = {Cand("a gold watch", 80)};
  EXPECT_EQ(Text(Input(State::kANF, "grandma's watch", c, 2)),
            "I found a gold watch; I can't see whether it's grandma's. Should I go ahead?");
  EXPECT_EQ(Text(Input(State::kANF, "grandma 's watch", c, 2)),  // The clitic typed apart.
            "I found a gold watch; I can't see whether it's grandma's. Should I go ahead?");
}

TEST(QuestionTest, NotFoundNamesTheArgument) {
  EXPECT_EQ(Text(Input(State::kNF, "the red cup", {}, 0)),
            "I can't find any red cup. What should I do?");
  EXPECT_EQ(Text(Input(State::kNF, "the red cup", {}, 1)),
            "I don't see any red cup here. What would you like me to do?");
  EXPECT_EQ(Text(Input(State::kNF, "the red cup", {}, 2)),
            "There is no red cup that I can see. What should I do instead?");
  absl::StatusOr<AskResult> r = Ask(Input(State::kNF, "the red cup", {}), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->expected_answer, AnswerKind::kDescription);
  EXPECT_TRUE(r->question->options.empty());
}

TEST(QuestionTest, YesNoQuestionsOfferTheirCandidate) {
  absl::StatusOr<AskResult> r = Ask(
      Input(State::kIMA, "the cup", {Cand("a mug", 0), Cand("a red cup", 100)}), AskOptions());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->question->expected_answer, AnswerKind::kYesNo);
  ASSERT_EQ(r->question->options.size(), 1u);
  EXPECT_EQ(r->question->options[0].candidate_index, 0);
  EXPECT_EQ(r->question->options[0].label, "mug");
}

TEST(QuestionTest, NoQuestionAcknowledgesByTaskType) {
  AskInput in = Input(State::kNQ, "the red cup", {Cand("a red cup", 10)});
  const std::vector<std::pair<TaskType, std::string>> cases = {
      {TaskType::kBringing, "OK, I'll bring the red cup."},
      {TaskType::kTaking, "OK, I'll take the red cup."},
      {TaskType::kPlacing, "OK, I'll place the red cup."},
      {TaskType::kSearching, "OK, I'll find the red cup."},
      {TaskType::kCheckState, "OK, I'll check the red cup."},
      {TaskType::kMotion, "OK, I'll go to the red cup."},
      {TaskType::kUnspecified, "OK, I'll go ahead with the red cup."}};
  for (const auto& [task, text] : cases) {
    in.task = task;
    absl::StatusOr<AskResult> r = Ask(in, AskOptions());
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->question.has_value());
    EXPECT_EQ(r->acknowledgement, text);
  }
}

TEST(QuestionTest, SwitchAcknowledgementKeepsTheParticle) {
  AskInput in = Input(State::kNQ, "the lamp", {Cand("a lamp", 10)});
  in.task = TaskType::kChangeState;
  in.task_text = "switch on the lamp";
  EXPECT_EQ(Text(in), "OK, I'll switch on the lamp.");
  in.task_text = "turn the lamp off";
  EXPECT_EQ(Text(in), "OK, I'll switch off the lamp.");
  in.attempt = 1;
  EXPECT_EQ(Text(in), "Sure, I'll switch off the lamp now.");
}

TEST(QuestionTest, SameSeedGivesTheSameText) {
  std::vector<Candidate> c = {Cand("a red cup", 80), Cand("a white cup", 300)};
  for (uint64_t seed : {1u, 7u, 12345u}) {
    EXPECT_EQ(Text(Input(State::kAA, "the cup", c, 0, seed)),
              Text(Input(State::kAA, "the cup", c, 0, seed)));
  }
}

TEST(QuestionTest, AskingAgainUsesOtherWords) {
  std::vector<Candidate> one = {Cand("a blue cup", 80)};
  std::vector<Candidate> two = {Cand("a red cup", 80), Cand("a white cup", 300)};
  for (uint64_t seed : {0u, 1u, 2u, 99u}) {
    for (State s : {State::kAA, State::kAOA, State::kIMA, State::kAM, State::kANF, State::kNF}) {
      const auto& c = (s == State::kAA || s == State::kAOA) ? two : one;
      std::string first = Text(Input(s, "the red cup", c, 0, seed));
      std::string again = Text(Input(s, "the red cup", c, 1, seed));
      EXPECT_NE(first, again) << StateName(s) << " seed " << seed;
    }
  }
}

TEST(QuestionTest, SeedsReachEveryPhrasing) {
  std::set<int> seen;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    seen.insert(Ask(Input(State::kNF, "the cup", {}, 0, seed), AskOptions())->question->phrasing);
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2}));
}

TEST(QuestionTest, RejectsUnspecifiedState) {
  absl::StatusOr<AskResult> r = Ask(Input(State::kUnspecified, "the cup", {}), AskOptions());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()), ::testing::HasSubstr("state"));
}

TEST(QuestionTest, RejectsStatesWithoutTheirCandidates) {
  EXPECT_EQ(Ask(Input(State::kAA, "the cup", {Cand("a cup", 1)}), AskOptions()).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Ask(Input(State::kIMA, "the cup", {}), AskOptions()).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(Ask(Input(State::kNF, "the cup", {}), AskOptions()).ok());
}

TEST(QuestionTest, RejectsMoreCandidatesThanTheLimit) {
  AskOptions options;
  options.max_candidates = 2;
  std::vector<Candidate> c = {Cand("a cup", 1), Cand("a cup", 100)};
  EXPECT_TRUE(Ask(Input(State::kAOA, "the cup", c), options).ok());
  c.push_back(Cand("a cup", 200));
  absl::StatusOr<AskResult> r = Ask(Input(State::kAOA, "the cup", c), options);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(), "candidates: 3 exceeds the limit of 2");
}

TEST(QuestionTest, RejectsEmptyOrNonFiniteBoxes) {
  EXPECT_EQ(Ask(Input(State::kIMA, "the cup", {Cand("a cup", 1, 1, 0, 10)}), AskOptions())
                .status()
                .message(),
            "candidates[0].box: must be finite with w > 0 and h > 0");
  EXPECT_EQ(Ask(Input(State::kIMA, "the cup", {Cand("a cup", NAN)}), AskOptions()).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace dialogue
