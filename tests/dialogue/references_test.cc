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


// The deployed path: the language annotation of the reply supplements the lists.
References FindAnnotated(const std::string& reply, const std::string& head,
                         std::vector<std::string> attributes, AnswerKind kind = AnswerKind::kYesNo) {
  AnswerContext ctx = kind == AnswerKind::kChoice
                          ? StageContext("the cup", {StageCand("a red cup", 80),
                                                     StageCand("a white cup", 300)}, kind)
                          : StageContext("the cup", {StageCand("a blue cup", 200)}, kind);
  common::AnnotatedPhrase a;
  a.text = reply;
  a.object_head = head;
  for (const std::string& w : attributes) {
    common::Attribute attr;
    attr.text = w;
    a.attributes.push_back(attr);
  }
  ctx.annotated = a;
  std::vector<std::string> tokens = Toks(reply);
  return FindReferences(tokens, TagCues(tokens, ctx), ctx);
}

// A word no resource knows ("tbh", "ugh", a brand) is a new object only where a
// determiner or possessive marks it as a noun.
TEST(ReferencesTest, AnUnknownWordNeedsADeterminerToBeANewObject) {
  EXPECT_THAT(FindAnnotated("not sure tbh", "tbh", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("ugh no", "ugh", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("bring my airpodz instead", "airpodz", {}).novel_objects,
              ElementsAre("airpodz"));
}

TEST(ReferencesTest, WordsThatNameNoThingAreNoNewObject) {
  // WordNet knows these words and no sense of them is a physical thing.
  EXPECT_THAT(Find("hmm good question", AnswerKind::kYesNo).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("hmm good question", "question", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("the blue one, cheers", "cheers", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("what are my options", "option", {}).novel_objects, IsEmpty());
  // A real thing the annotation found stays a new object.
  EXPECT_THAT(FindAnnotated("bring the sandals instead", "sandal", {}).novel_objects,
              ElementsAre("sandal"));
  // The analyzer's head must be able to name a concrete thing: not a generic
  // word ("thing"), a verb from the everyday list ("keep") or an attribute kind.
  EXPECT_THAT(FindAnnotated("the thing", "thing", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("keep looking", "keep", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("who knows", "know", {}).novel_objects, IsEmpty());
  EXPECT_THAT(FindAnnotated("colour doesn't matter", "colour", {}).novel_objects, IsEmpty());
  // A word right after a subject pronoun is a verb.
  EXPECT_THAT(FindAnnotated("no, i only drink from the red one", "drink", {}).novel_objects,
              IsEmpty());
}

TEST(ReferencesTest, AnnotatedAttributesMustModifySomething) {
  EXPECT_THAT(FindAnnotated("ugh no", "", {"ugh"}).attributes, IsEmpty());
  EXPECT_THAT(FindAnnotated("nope, wrong one honestly", "", {"honestly"}).attributes, IsEmpty());
  EXPECT_THAT(FindAnnotated("the mauve one", "", {"mauve"}, AnswerKind::kChoice).attributes,
              ElementsAre("mauve"));
  EXPECT_THAT(FindAnnotated("mauve", "", {"mauve"}, AnswerKind::kChoice).attributes,
              ElementsAre("mauve"));
}

TEST(ReferencesTest, LandmarksMustNameAThing) {
  EXPECT_THAT(Find("hang on a sec").landmarks, IsEmpty());
  EXPECT_THAT(Find("in a minute").landmarks, IsEmpty());
  EXPECT_EQ(Find("the one next to the laptop").landmarks.size(), 1u);
}

TEST(ReferencesTest, LookForSaysWhatToFind) {
  const References r = Find("look for a pink cup instead", AnswerKind::kYesNo);
  EXPECT_THAT(r.attributes, ElementsAre("pink"));
  EXPECT_THAT(r.objects, ElementsAre("cup"));
}

}  // namespace
}  // namespace dialogue
