// The conversation's rules as a state machine over plain structs: given what the
// stored session says about the pending question and what the person's answer
// means, the next step of the turn (ground to a candidate, ground a new
// description, ask again, ask for a description, or abort, and why). No protos,
// no calls; pure functions, thread-safe. The session's turn runner
// (turn_runner.h) carries the steps out.
//
//   Step next = AfterAnswer(pending, {AnswerAct::kDeny});
//   // next.kind == StepKind::kAskForDescription the first time, kAbort the second.
#ifndef TTR_SERVICES_SESSION_CONVERSATION_H_
#define TTR_SERVICES_SESSION_CONVERSATION_H_

#include <string>

namespace session {

// What an answer means (dialogue's Interpret, as the session sees it).
enum class AnswerAct { kUnclear, kAffirm, kDeny, kSelect, kAny, kRephrase, kAbort };

struct AnswerMeaning {
  AnswerAct act = AnswerAct::kUnclear;
  int choice = -1;                  // The candidate picked (SELECT, REPHRASE); -1 none.
  bool has_new_description = false;  // REPHRASE gave a description to ground again.
};

// The pending question and the conversation so far.
struct PendingQuestion {
  int candidates = 0;                // Candidates of the latest grounding.
  int asked_about = -1;              // The first candidate naming the argument's object; -1 none.
  int single_option = -1;            // The question's only option's candidate; -1 otherwise.
  bool yes_no = false;               // The question expects yes or no.
  bool description_request = false;  // The question asks for a new description.
  bool not_found = false;            // The latest grounding found nothing (NF).
  int denials = 0;                   // "No" answers before this one.
  int unclear_answers = 0;           // Unreadable answers to this question so far.
};

// Why a conversation stops.
enum class AbortCause {
  kNotUnderstood,     // The instruction is no task.
  kCannotPlan,        // The planner found no plan.
  kTooManyQuestions,  // max_questions asked without agreeing on an object.
  kDeclined,          // The person said no to what the robot found.
  kStopped,           // The person asked to stop.
  kStillUnclear,      // Two unreadable answers in a row.
  kCancelled,         // The robot cancelled the turn.
};

enum class StepKind {
  kGroundTo,                // Ground to Step::candidate and re-plan.
  kGroundDescription,       // Ground the answer's new description on the scene.
  kAskForDescription,       // Ask for a description (attempt 0).
  kAskQuestionAgain,        // Ask the pending question again in other words (attempt 1).
  kAskForDescriptionAgain,  // Ask for a description again (attempt 1).
  kAbort,                   // Stop, for Step::cause.
};

struct Step {
  StepKind kind = StepKind::kAbort;
  int candidate = -1;                          // For kGroundTo.
  AbortCause cause = AbortCause::kStillUnclear;  // For kAbort.
  bool counts_denial = false;                  // The answer was a "no": count it.
};

// The step after an answer. REQUIRES: a question is pending.
Step AfterAnswer(const PendingQuestion& pending, const AnswerMeaning& meaning);

// The step after an answer nobody could read: ask once more, then abort.
Step AfterUnclear(const PendingQuestion& pending);

// Whether another question may be asked after `asked` (max_questions `limit`).
bool MayAskAnother(int asked, int limit);

// AbortReason(kStopped, "") == "the person asked to stop": the abort_reason
// recorded for operators (not said to the person). `detail`: the planner's error
// for kCannotPlan, questions asked for kTooManyQuestions, the reason for kCancelled.
std::string AbortReason(AbortCause cause, const std::string& detail);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_CONVERSATION_H_
