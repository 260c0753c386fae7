// Specification of cue tagging: which cue each reply carries, longest phrase
// first, and the scope of negation over the whole reply.
#include "services/dialogue/cue_tagger.h"

#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

const AnswerContext& YesNoContext() {
  static const AnswerContext* ctx = new AnswerContext(
      StageContext("the cup", {StageCand("a blue cup", 200)}, AnswerKind::kYesNo));
  return *ctx;
}

CueTags Tag(const std::string& reply, const AnswerContext& ctx = YesNoContext()) {
  return TagCues(Toks(reply), ctx);
}

TEST(CueTaggerTest, LastYesOrNoDecides) {
  struct Case { const char* reply; Cue cue; };
  for (const Case& c : std::vector<Case>{
           {"yeah sure", Cue::kYes},          {"no wait, yes", Cue::kYes},
           {"yes... actually no", Cue::kNo},  {"sure thing", Cue::kYes},
           {"nah", Cue::kNo},                 {"naw, not that", Cue::kNo},
           {"you bet", Cue::kYes},            {"spot on", Cue::kYes},
           {"that's the one", Cue::kYes},     {"that's the wrong one", Cue::kNo},
           {"of course not", Cue::kNo},       {"yes please", Cue::kYes}}) {
    EXPECT_EQ(Tag(c.reply).LastYesNo(), c.cue) << c.reply;
  }
}

TEST(CueTaggerTest, NegationTurnsAYesInItsScopeIntoANo) {
  for (const char* reply : {"not good", "that isn't fine", "not really ok", "it's not right",
                            "not so great", "don't do it", "don't take it",
                            "i don't want that one"}) {
    EXPECT_EQ(Tag(reply).LastYesNo(), Cue::kNo) << reply;
  }
}

TEST(CueTaggerTest, NegationOutOfReachLeavesTheYes) {
  // Content words between end the scope: "not" here is about the red one.
  EXPECT_EQ(Tag("no problem at all, go ahead").LastYesNo(), Cue::kYes);
}

TEST(CueTaggerTest, NotBeforeAReferenceNegatesTheReference) {
  CueTags tags = Tag("not the blue one");
  EXPECT_TRUE(tags.negated_reference);
  EXPECT_EQ(tags.negations, (std::vector<size_t>{0}));
  EXPECT_TRUE(Tag("no, not the one on the left").negated_reference);
  EXPECT_FALSE(Tag("not that").negated_reference);
  EXPECT_FALSE(Tag("not right").negated_reference);  // Agreement, not a side.
}

// A phrase may open with another pronoun for the offered object and use the
// full or contracted auxiliary; a hedge may sit inside it. Inside a phrase a
// pronoun is not swapped ("leave that one" is no "leave it").
TEST(CueTaggerTest, PronounAndAuxiliaryFormsOfAPhrase) {
  for (const char* reply : {"it'll do", "this'll do", "that will do", "thats probably it",
                            "it'll have to do"}) {
    EXPECT_EQ(Tag(reply).LastYesNo(), Cue::kYes) << reply;
  }
  EXPECT_FALSE(Tag("leave that one").Has(Cue::kAbort));
  EXPECT_TRUE(Tag("leave it").Has(Cue::kAbort));
  EXPECT_EQ(Tag("it's freezing out there").LastYesNo(), Cue::kNone);
}

TEST(CueTaggerTest, AbortAnyAndUnsure) {
  EXPECT_TRUE(Tag("forget it").Has(Cue::kAbort));
  EXPECT_TRUE(Tag("never mind, thanks").Has(Cue::kAbort));
  EXPECT_TRUE(Tag("don't bring anything").Has(Cue::kAbort));  // "not anything" stops.
  EXPECT_TRUE(Tag("i changed my mind").Has(Cue::kAbort));
  EXPECT_TRUE(Tag("whichever").Has(Cue::kAny));
  EXPECT_TRUE(Tag("up to you").Has(Cue::kAny));
  EXPECT_TRUE(Tag("i dunno").Has(Cue::kUnsure));
}

TEST(CueTaggerTest, TheOtherOneIsMarked) {
  EXPECT_TRUE(Tag("no, the other one").other_one);
  EXPECT_TRUE(Tag("the other").other_one);
  EXPECT_FALSE(Tag("no").other_one);
}

TEST(CueTaggerTest, RightIsASideWhenAnsweringWhichOne) {
  const AnswerContext choice = StageContext(
      "the cup", {StageCand("a cup", 10), StageCand("a cup", 300)}, AnswerKind::kChoice);
  EXPECT_FALSE(Tag("right", choice).Has(Cue::kYes));
  EXPECT_TRUE(Tag("that's right", choice).Has(Cue::kYes));
  EXPECT_TRUE(Tag("right", YesNoContext()).Has(Cue::kYes));
}

TEST(CueTaggerTest, HedgedAgreementIsAYesAndItsNegationANo) {
  for (const char* reply : {"i believe so", "i reckon so", "looks like it", "seems so",
                            "i hope so"}) {
    EXPECT_EQ(Tag(reply).LastYesNo(), Cue::kYes) << reply;
  }
  for (const char* reply : {"i don't believe so", "i'm afraid not", "uh-uh",
                            "doesn't look like it"}) {
    EXPECT_EQ(Tag(reply).LastYesNo(), Cue::kNo) << reply;
  }
}

TEST(CueTaggerTest, IntensifiersMaySitInsideACuePhrase) {
  EXPECT_TRUE(Tag("i don't really care").Has(Cue::kAny));
  EXPECT_TRUE(Tag("it doesn't actually matter").Has(Cue::kAny));
  EXPECT_TRUE(Tag("either way").Has(Cue::kAny));
  EXPECT_TRUE(Tag("i'm easy").Has(Cue::kAny));
}

TEST(CueTaggerTest, PlacingItIsNotStopping) {
  EXPECT_FALSE(Tag("leave it by the door").Has(Cue::kAbort));
  EXPECT_FALSE(Tag("leave it there").Has(Cue::kAbort));
  EXPECT_TRUE(Tag("leave it").Has(Cue::kAbort));
}


TEST(CueTaggerTest, ThatOneAsTheSubjectOfACommentIsNoYes) {
  EXPECT_EQ(Tag("nah that one's dirty").LastYesNo(), Cue::kNo);
  EXPECT_EQ(Tag("that one is broken").LastYesNo(), Cue::kNone);
  EXPECT_EQ(Tag("that one").LastYesNo(), Cue::kYes);
  EXPECT_EQ(Tag("yes, that one please").LastYesNo(), Cue::kYes);
}

}  // namespace
}  // namespace dialogue
