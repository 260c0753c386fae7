// Specification of reference finding: attributes, objects, positions, sizes,
// ordinals, relations to landmarks and new objects, with negation scope.
#include "services/dialogue/references.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

References Find(const std::string& reply, AnswerKind kind = AnswerKind::kChoice) {
  static const AnswerContext* choice = new AnswerContext(StageContext(
      "the cup", {StageCand("a red cup", 80), StageCand("a white cup", 300)}, AnswerKind::kChoice));
  static const AnswerContext* yes_no = new AnswerContext(
      StageContext("the cup", {StageCand("a blue cup", 200)}, AnswerKind::kYesNo));
  const AnswerContext& ctx = kind == AnswerKind::kChoice ? *choice : *yes_no;
  std::vector<std::string> tokens = Toks(reply);
  return FindReferences(tokens, TagCues(tokens, ctx), ctx);
}

TEST(ReferencesTest, AttributesAndObjects) {
  EXPECT_THAT(Find("the white one").attributes, ElementsAre("white"));
  EXPECT_THAT(Find("definitely the red cup").objects, ElementsAre("cup"));
  EXPECT_THAT(Find("the mauve one").attributes, ElementsAre("mauve"));  // Unknown word before "one".
}

TEST(ReferencesTest, PositionsSizesAndOrdinals) {
  References r = Find("the one on the far right");
  ASSERT_EQ(r.positional.size(), 1u);
  EXPECT_EQ(r.positional[0].position, Position::kRight);
  r = Find("second from the left");
  ASSERT_EQ(r.positional.size(), 1u);
  EXPECT_EQ(r.positional[0].kind, RefKind::kOrdinal);
  EXPECT_TRUE(r.positional[0].from_side);
  EXPECT_FALSE(r.positional[0].from_right);
  r = Find("number 2");
  ASSERT_EQ(r.positional.size(), 1u);
  EXPECT_EQ(r.positional[0].ordinal, 1);
  r = Find("the bigger one");
  ASSERT_EQ(r.positional.size(), 1u);
  EXPECT_EQ(r.positional[0].kind, RefKind::kSize);
  EXPECT_THAT(Find("either one").positional, IsEmpty());  // "one" is no number.
}

TEST(ReferencesTest, RelationsToLandmarks) {
  References r = Find("the one next to the silver laptop");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kNextTo);
  EXPECT_THAT(r.landmarks[0].words, ElementsAre("silver", "laptop"));
  r = Find("the cup on the left of the plate");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kLeftOf);
  r = Find("the one on top of the books");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kOn);
  EXPECT_THAT(r.landmarks[0].words, ElementsAre("book"));
  r = Find("the one in front of the tv");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kInFrontOf);
  r = Find("the one between the plate and the bowl");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kBetween);
  EXPECT_THAT(r.landmarks[0].words, ElementsAre("plate", "bowl"));
  r = Find("the one under the table");
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].relation, Relation::kUnder);
}

TEST(ReferencesTest, PositionsAreNotRelations) {
  EXPECT_THAT(Find("the one on the left").landmarks, IsEmpty());
  EXPECT_THAT(Find("the near one").landmarks, IsEmpty());
  EXPECT_THAT(Find("the one in front").landmarks, IsEmpty());
  EXPECT_THAT(Find("the top one").landmarks, IsEmpty());
}

TEST(ReferencesTest, NegationScopeEndsAtPunctuationOrBut) {
  References r = Find("the white one, not the red one");
  EXPECT_THAT(r.attributes, ElementsAre("white"));
  EXPECT_THAT(r.negated_attributes, ElementsAre("red"));
  r = Find("not the red one but the white one");
  EXPECT_THAT(r.attributes, ElementsAre("white"));
  EXPECT_THAT(r.negated_attributes, ElementsAre("red"));
  r = Find("not the one on the left");
  EXPECT_THAT(r.positional, IsEmpty());
  EXPECT_EQ(r.negated_positional.size(), 1u);
}

TEST(ReferencesTest, NewObjectsNeedANounTheListsKnowOrAnAttribute) {
  EXPECT_THAT(Find("no, the mug", AnswerKind::kYesNo).objects, ElementsAre("mug"));  // ~ cup
  EXPECT_THAT(Find("the bottle instead", AnswerKind::kYesNo).novel_objects, ElementsAre("bottle"));
  EXPECT_THAT(Find("a green gizmo", AnswerKind::kYesNo).novel_objects, ElementsAre("gizmo"));
  EXPECT_THAT(Find("the weather is nice", AnswerKind::kYesNo).novel_objects, IsEmpty());
  EXPECT_THAT(Find("red obviously").novel_objects, IsEmpty());  // An intensifier is no noun.
}

TEST(ReferencesTest, ClausesThatDescribeAndClausesThatPointBack) {
  EXPECT_TRUE(Find("the one i use for coffee").clause);
  EXPECT_TRUE(Find("the one that has a lid").clause);
  EXPECT_FALSE(Find("the one i meant").clause);
  EXPECT_FALSE(Find("the one you said").clause);
}

}  // namespace
}  // namespace dialogue
