#include "services/session/conversation.h"

#include "absl/strings/str_cat.h"

namespace session {
namespace {

Step GroundTo(int candidate) {
  Step s;
  s.kind = StepKind::kGroundTo;
  s.candidate = candidate;
  return s;
}

Step Abort(AbortCause cause) {
  Step s;
  s.kind = StepKind::kAbort;
  s.cause = cause;
  return s;
}

Step Of(StepKind kind) {
  Step s;
  s.kind = kind;
  return s;
}

Step AfterAffirm(const PendingQuestion& p) {
  if (p.description_request) return AfterUnclear(p);
  if (p.single_option >= 0 && p.single_option < p.candidates) return GroundTo(p.single_option);
  if (p.yes_no && p.candidates > 0) return GroundTo(p.asked_about >= 0 ? p.asked_about : 0);
  return AfterUnclear(p);
}

Step AfterDeny(const PendingQuestion& p) {
  Step next = p.not_found || p.description_request || p.denials >= 1
                  ? Abort(AbortCause::kDeclined)
                  : Of(StepKind::kAskForDescription);
  next.counts_denial = true;
  return next;
}

}  // namespace

Step AfterUnclear(const PendingQuestion& p) {
  if (p.unclear_answers >= 1) return Abort(AbortCause::kStillUnclear);
  return Of(p.description_request ? StepKind::kAskForDescriptionAgain
                                  : StepKind::kAskQuestionAgain);
}

Step AfterAnswer(const PendingQuestion& p, const AnswerMeaning& m) {
  const bool valid_choice = m.choice >= 0 && m.choice < p.candidates;
  switch (m.act) {
    case AnswerAct::kAffirm: return AfterAffirm(p);
    case AnswerAct::kSelect: return valid_choice ? GroundTo(m.choice) : AfterUnclear(p);
    case AnswerAct::kAny:
      if (p.asked_about >= 0) return GroundTo(p.asked_about);
      if (p.candidates > 0 && !p.not_found) return GroundTo(0);
      return AfterUnclear(p);
    case AnswerAct::kDeny: return AfterDeny(p);
    case AnswerAct::kRephrase:
      if (valid_choice) return GroundTo(m.choice);
      if (!m.has_new_description) return AfterUnclear(p);
      return Of(StepKind::kGroundDescription);
    case AnswerAct::kAbort: return Abort(AbortCause::kStopped);
    case AnswerAct::kUnclear: break;
  }
  return AfterUnclear(p);
}

bool MayAskAnother(int asked, int limit) { return asked < limit; }

std::string AbortReason(AbortCause cause, const std::string& detail) {
  switch (cause) {
    case AbortCause::kNotUnderstood: return "the instruction could not be parsed into a task";
    case AbortCause::kCannotPlan: return detail;
    case AbortCause::kTooManyQuestions:
      return absl::StrCat("no object agreed on after ", detail, " questions");
    case AbortCause::kDeclined: return "the person declined the objects the robot found";
    case AbortCause::kStopped: return "the person asked to stop";
    case AbortCause::kStillUnclear: return "the answers could not be understood";
    case AbortCause::kCancelled:
      return detail.empty() ? "cancelled" : absl::StrCat("cancelled: ", detail);
  }
  return "aborted";
}

}  // namespace session
