#include "tools/eval/clauses.h"

#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace eval {
namespace {

using ::testing::ElementsAre;

std::vector<std::string> Words(const char* text) { return absl::StrSplit(text, ' '); }

std::vector<TokenRange> Split(const char* text, const char* tags) {
  return SplitClauses(Words(text), Words(tags));
}

TEST(SplitClausesTest, OneClauseWithoutABoundary) {
  EXPECT_THAT(Split("bring me the red cup", "O B-beneficiary B-object I-object I-object"),
              ElementsAre(TokenRange{0, 5}));
}

TEST(SplitClausesTest, ThenWithItsCommaAndAnd) {
  EXPECT_THAT(Split("go to the kitchen , and then grab a cup", "O B-goal I-goal I-goal O O O O O O"),
              ElementsAre(TokenRange{0, 4}, TokenRange{7, 10}));
  EXPECT_THAT(Split("move , then turn it off", "O O O O O O"),
              ElementsAre(TokenRange{0, 1}, TokenRange{3, 6}));
}

TEST(SplitClausesTest, AfterThatAndAfterwards) {
  EXPECT_THAT(Split("take the bowl and after that whisk the eggs", "O O O O O O O O O"),
              ElementsAre(TokenRange{0, 3}, TokenRange{6, 9}));
  EXPECT_THAT(Split("take the bowl , afterwards stir", "O O O O O O"),
              ElementsAre(TokenRange{0, 3}, TokenRange{5, 6}));
}

TEST(SplitClausesTest, AndBeforeAnImperativeVerbOpensANewTask) {
  EXPECT_THAT(Split("take the steak knife and cut the crust off the toast , then put it on a plate",
                    "O B-object I-object I-object O O O O O O O O O O O O O O"),
              ElementsAre(TokenRange{0, 4}, TokenRange{5, 11}, TokenRange{13, 18}));
  // "and" before a non-verb does not split ("the cup and the plate").
  EXPECT_THAT(Split("bring the cup and the plate", "O B-object I-object O O O"),
              ElementsAre(TokenRange{0, 6}));
}

TEST(SplitClausesTest, NeverSplitsInsideAGoldSpanOrBeforeTheFirstWord) {
  EXPECT_THAT(Split("put it on the cup and then the plate", "O B-object B-goal I-goal I-goal I-goal I-goal I-goal I-goal"),
              ElementsAre(TokenRange{0, 9}));
  EXPECT_THAT(Split("then grab the cup", "O O B-object I-object"), ElementsAre(TokenRange{0, 4}));
}

TEST(ScoreClausesTest, AClauseIsRightWhenItsSpansMatchExactly) {
  const std::vector<TokenRange> clauses = {{0, 4}, {7, 10}};
  const std::vector<ArgSpan> gold = {{"goal", 1, 4}, {"object", 8, 10}};
  ClauseScore s = ScoreClauses(clauses, gold, {{"goal", 1, 4}, {"object", 8, 10}});
  EXPECT_EQ(s.clauses, 2);
  EXPECT_EQ(s.correct, 2);
  s = ScoreClauses(clauses, gold, {{"goal", 1, 4}, {"object", 9, 10}});  // One token short.
  EXPECT_EQ(s.correct, 1);
  EXPECT_EQ(s.correct_with_args, 1);
  s = ScoreClauses(clauses, gold, {{"goal", 1, 4}, {"object", 8, 10}, {"source", 2, 3}});
  EXPECT_EQ(s.correct, 1);  // An extra span in clause 0 makes it wrong.
}

TEST(ScoreClausesTest, EmptyGoldClausesCountSeparately) {
  // Gold tags only the first task (as the corpora do): the second clause is right
  // when nothing is predicted there.
  const std::vector<TokenRange> clauses = {{0, 4}, {7, 10}};
  ClauseScore s = ScoreClauses(clauses, {{"goal", 1, 4}}, {{"goal", 1, 4}});
  EXPECT_EQ(s.correct, 2);
  EXPECT_EQ(s.clauses_with_args, 1);
  EXPECT_EQ(s.correct_with_args, 1);
  s = ScoreClauses(clauses, {{"goal", 1, 4}}, {{"goal", 1, 4}, {"object", 5, 6}});  // On "then".
  EXPECT_EQ(s.correct, 1);  // A span starting on a boundary word goes to the next clause.
}

}  // namespace
}  // namespace eval
