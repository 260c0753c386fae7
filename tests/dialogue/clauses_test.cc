// Specification of clause reading: which clauses of a reply are statements
// about something else, and which of those give the reason for an answer
// already given (references skip them).
#include "services/dialogue/clauses.h"

#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

struct Marked {
  std::vector<std::string> tokens;
  ClauseMarks marks;
  // True when the token `word` is inside a statement (reason: inside a reason).
  bool Statement(const std::string& word) const { return Find(word, marks.statement); }
  bool Reason(const std::string& word) const { return Find(word, marks.reason); }
  bool Find(const std::string& word, const std::vector<bool>& flags) const {
    for (size_t i = 0; i < tokens.size(); ++i) {
      if (tokens[i] == word) return flags[i];
    }
    ADD_FAILURE() << word << " not in the reply";
    return false;
  }
};

Marked Mark(const std::string& reply, AnswerKind kind = AnswerKind::kChoice) {
  static const AnswerContext* choice = new AnswerContext(StageContext(
      "the pen", {StageCand("a black pen", 80), StageCand("a blue pen", 300)}, AnswerKind::kChoice));
  static const AnswerContext* yes_no = new AnswerContext(
      StageContext("the red umbrella", {StageCand("a blue umbrella", 200)}, AnswerKind::kYesNo));
  const AnswerContext& ctx = kind == AnswerKind::kChoice ? *choice : *yes_no;
  Marked m;
  m.tokens = Toks(reply);
  m.marks = MarkClauses(m.tokens, TagCues(m.tokens, ctx), ctx);
  return m;
}

TEST(ClausesTest, ASubjectWithAnotherVerbMakesAStatement) {
  EXPECT_TRUE(Mark("sorry, i was on the phone").Statement("phone"));
  EXPECT_TRUE(Mark("someone spilled juice everywhere").Statement("juice"));
  EXPECT_TRUE(Mark("we're out of milk").Statement("milk"));
}

TEST(ClausesTest, AnswerVerbsAndFetchVerbsDoNot) {
  EXPECT_FALSE(Mark("i want the blue one").Statement("blue"));
  EXPECT_FALSE(Mark("i think the black").Statement("black"));
  EXPECT_FALSE(Mark("i'll take the blue").Statement("blue"));
  EXPECT_FALSE(Mark("uh no i asked for a spoon").Statement("spoon"));
  EXPECT_FALSE(Mark("i don't want the blue one").Statement("blue"));
}

TEST(ClausesTest, ARelativeClauseIsNoStatement) {
  EXPECT_FALSE(Mark("the one i use for coffee").Statement("coffee"));
}

TEST(ClausesTest, AStatementAfterTheAnswerIsItsReason) {
  Marked m = Mark("the blue one, the black one's run out");
  EXPECT_FALSE(m.Statement("blue"));
  EXPECT_TRUE(m.Reason("black"));
  EXPECT_TRUE(Mark("the black one, it matches my notebook").Reason("notebook"));
  EXPECT_TRUE(Mark("the black one because i lost the other").Reason("lost"));
  EXPECT_TRUE(Mark("no, the knife'll cut into it", AnswerKind::kYesNo).Reason("knife"));
  EXPECT_TRUE(Mark("not that one, i'm still drinking it", AnswerKind::kYesNo).Reason("drinking"));
}

TEST(ClausesTest, ACueAloneAnswersOnlyAYesNoQuestion) {
  // "no, the green one is mine" answering "which one?": the no picks nothing,
  // so what follows is the answer, not its reason.
  EXPECT_FALSE(Mark("no, the blue one is mine").Reason("blue"));
  EXPECT_TRUE(Mark("ugh no, the blue one's broken", AnswerKind::kYesNo).Reason("broken"));
}

TEST(ClausesTest, ACopulaAfterAnAttributeNoOfferedCandidateHasDescribes) {
  // Offered: a blue umbrella. "the green one is glass" describes the one wanted.
  EXPECT_FALSE(Mark("no, the green one is folding", AnswerKind::kYesNo).Reason("green"));
  EXPECT_FALSE(Mark("no, mine is red", AnswerKind::kYesNo).Reason("red"));
}

TEST(ClausesTest, BeforeAnAnswerItIsTheAnswer) {
  EXPECT_FALSE(Mark("it's the one by the laptop").Statement("laptop"));
  EXPECT_FALSE(Mark("it's the blue one").Reason("blue"));
}

}  // namespace
}  // namespace dialogue
