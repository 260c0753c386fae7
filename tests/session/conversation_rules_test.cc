// session::AfterAnswer and friends: the conversation's rules as pure functions
// (services/session/conversation.h), one test per answer act and limit.
#include "services/session/conversation.h"

#include "gtest/gtest.h"

namespace session {
namespace {

PendingQuestion YesNoAbout(int candidate, int candidates = 1) {
  PendingQuestion p;
  p.candidates = candidates;
  p.asked_about = candidate;
  p.yes_no = true;
  return p;
}

AnswerMeaning Act(AnswerAct act, int choice = -1) {
  AnswerMeaning m;
  m.act = act;
  m.choice = choice;
  return m;
}

TEST(ConversationRulesTest, AffirmGroundsTheCandidateAskedAbout) {
  Step s = AfterAnswer(YesNoAbout(1, 2), Act(AnswerAct::kAffirm));
  EXPECT_EQ(s.kind, StepKind::kGroundTo);
  EXPECT_EQ(s.candidate, 1);
}

TEST(ConversationRulesTest, AffirmToAOneOptionQuestionGroundsThatOption) {
  PendingQuestion p;
  p.candidates = 3;
  p.single_option = 2;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kAffirm)).candidate, 2);
  p.single_option = 3;  // Outside the candidates, and no yes/no question: unclear.
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kAffirm)).kind, StepKind::kAskQuestionAgain);
}

TEST(ConversationRulesTest, AffirmToADescriptionRequestIsUnclear) {
  PendingQuestion p = YesNoAbout(0);
  p.description_request = true;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kAffirm)).kind, StepKind::kAskForDescriptionAgain);
}

TEST(ConversationRulesTest, SelectInsideTheCandidatesGroundsItOutsideIsUnclear) {
  PendingQuestion p;
  p.candidates = 2;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kSelect, 1)).kind, StepKind::kGroundTo);
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kSelect, 2)).kind, StepKind::kAskQuestionAgain);
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kSelect, -1)).kind, StepKind::kAskQuestionAgain);
}

TEST(ConversationRulesTest, AnyTakesTheFirstNamingCandidateButNotOnNf) {
  PendingQuestion p;
  p.candidates = 2;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kAny)).candidate, 0);
  p.not_found = true;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kAny)).kind, StepKind::kAskQuestionAgain);
}

TEST(ConversationRulesTest, TheFirstNoAsksForADescriptionTheSecondAborts) {
  PendingQuestion p = YesNoAbout(0);
  Step first = AfterAnswer(p, Act(AnswerAct::kDeny));
  EXPECT_EQ(first.kind, StepKind::kAskForDescription);
  EXPECT_TRUE(first.counts_denial);
  p.denials = 1;
  Step second = AfterAnswer(p, Act(AnswerAct::kDeny));
  EXPECT_EQ(second.kind, StepKind::kAbort);
  EXPECT_EQ(second.cause, AbortCause::kDeclined);
  EXPECT_TRUE(second.counts_denial);
}

TEST(ConversationRulesTest, RephraseGroundsAChoiceOrTheNewDescription) {
  PendingQuestion p;
  p.candidates = 2;
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kRephrase, 1)).candidate, 1);
  AnswerMeaning m = Act(AnswerAct::kRephrase);
  EXPECT_EQ(AfterAnswer(p, m).kind, StepKind::kAskQuestionAgain);
  m.has_new_description = true;
  EXPECT_EQ(AfterAnswer(p, m).kind, StepKind::kGroundDescription);
}

TEST(ConversationRulesTest, UnclearAsksAgainOnceThenAborts) {
  PendingQuestion p = YesNoAbout(0);
  EXPECT_EQ(AfterAnswer(p, Act(AnswerAct::kUnclear)).kind, StepKind::kAskQuestionAgain);
  p.unclear_answers = 1;
  Step s = AfterAnswer(p, Act(AnswerAct::kUnclear));
  EXPECT_EQ(s.kind, StepKind::kAbort);
  EXPECT_EQ(s.cause, AbortCause::kStillUnclear);
}

TEST(ConversationRulesTest, StopAborts) {
  Step s = AfterAnswer(YesNoAbout(0), Act(AnswerAct::kAbort));
  EXPECT_EQ(s.kind, StepKind::kAbort);
  EXPECT_EQ(s.cause, AbortCause::kStopped);
}

TEST(ConversationRulesTest, QuestionLimitIsExclusive) {
  EXPECT_TRUE(MayAskAnother(3, 4));
  EXPECT_FALSE(MayAskAnother(4, 4));
}

TEST(ConversationRulesTest, AbortReasonsForOperators) {
  EXPECT_EQ(AbortReason(AbortCause::kStopped, ""), "the person asked to stop");
  EXPECT_EQ(AbortReason(AbortCause::kCancelled, ""), "cancelled");
  EXPECT_EQ(AbortReason(AbortCause::kCancelled, "battery low"), "cancelled: battery low");
  EXPECT_EQ(AbortReason(AbortCause::kTooManyQuestions, "4"), "no object agreed on after 4 questions");
}

}  // namespace
}  // namespace session
