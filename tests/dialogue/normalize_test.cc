// Specification of normalisation: letter runs, glued "one", typo correction
// toward the words in play and away from real words.
#include "services/dialogue/normalize.h"

#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

std::string Norm(const std::string& reply, bool typos = true) {
  const AnswerContext ctx =
      StageContext("the mug", {StageCand("a blue mug", 40), StageCand("a green mug", 420)},
                   AnswerKind::kChoice);
  NormalizedAnswer n = Normalize(Toks(reply), ctx, typos);
  std::string out;
  for (const std::string& t : n.tokens) out += (out.empty() ? "" : " ") + t;
  return out;
}

TEST(NormalizeTest, CollapsesLetterRuns) {
  EXPECT_EQ(CollapseRuns("nooooo"), "no");
  EXPECT_EQ(CollapseRuns("yesss"), "yes");
  EXPECT_EQ(CollapseRuns("green"), "green");  // Two letters stay.
}

TEST(NormalizeTest, SplitsAWordGluedToOne) {
  EXPECT_EQ(Norm("the greenone"), "the green one");
  EXPECT_EQ(Norm("leftone please"), "left one please");
}

TEST(NormalizeTest, CorrectsTowardTheScene) {
  EXPECT_EQ(Norm("gren"), "green");
  EXPECT_EQ(Norm("the bleu one"), "the blue one");
  EXPECT_EQ(Norm("yse"), "yse");  // Listed as a yes spelling: left alone.
  EXPECT_EQ(Norm("ys"), "yes");
  EXPECT_EQ(Norm("absolutly"), "absolutely");
  EXPECT_EQ(Norm("nevr mind"), "never mind");
}

TEST(NormalizeTest, LeavesRealWordsAndTheFirstLetterAlone) {
  EXPECT_EQ(Norm("the weather"), "the weather");  // Not "leather".
  EXPECT_EQ(Norm("my tv"), "my tv");
  EXPECT_EQ(Norm("gren", /*typos=*/false), "gren");
}

TEST(NormalizeTest, CountsCorrections) {
  const AnswerContext ctx = StageContext("the mug", {StageCand("a green mug", 40)}, AnswerKind::kYesNo);
  EXPECT_EQ(Normalize(Toks("yess gren"), ctx, true).corrections, 1);  // "yess" is listed.
}

TEST(NormalizeTest, KeepsWhatFollowsASelfCorrection) {
  EXPECT_EQ(Norm("the blue one, no wait, the green one"), "the green one");
  EXPECT_EQ(Norm("blue, i mean green"), "green");
  EXPECT_EQ(Norm("no wait, yes"), "no wait , yes");           // Nothing taken back.
  EXPECT_EQ(Norm("no, i mean the green one"), "no , i mean the green one");
  EXPECT_EQ(Norm("the green one i mean"), "the green one i mean");  // Nothing follows.
}

TEST(NormalizeTest, CueWordsAreNoTypos) {
  EXPECT_EQ(Norm("god no"), "god no");  // Not "gold".
}

TEST(NormalizeTest, OneRealThingIsNoSlipForAnotherOutsideTheScene) {
  EXPECT_EQ(Norm("ask my wife"), "ask my wife");  // Not "wine".
  EXPECT_EQ(Norm("the gren mug"), "the green mug");
}

TEST(NormalizeTest, CommonWordsAreNoSlips) {
  EXPECT_EQ(Norm("thanks a bunch"), "thanks a bunch");  // Not "bench".
  EXPECT_EQ(Norm("it's getting cold"), "it 's getting cold");  // Not "could".
}

}  // namespace
}  // namespace dialogue
