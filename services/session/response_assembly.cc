#include "services/session/response_assembly.h"

#include "common/metrics.h"

namespace session {

const char* KindName(const ttr::v1::ResolveRequest& r) {
  switch (r.kind_case()) {
    case ttr::v1::ResolveRequest::kInstruct: return "instruct";
    case ttr::v1::ResolveRequest::kObserve: return "observe";
    case ttr::v1::ResolveRequest::kAnswer: return "answer";
    case ttr::v1::ResolveRequest::kCancel: return "cancel";
    default: return "?";
  }
}

bool Finished(const ttr::v1::StoredSession& s) {
  return s.session_state() == ttr::v1::SESSION_STATE_GROUNDED ||
         s.session_state() == ttr::v1::SESSION_STATE_ABORTED;
}

void RecordTurn(const ttr::v1::ResolveRequest& request, const std::string& say,
                const TurnRecord& record, ttr::v1::StoredSession* s) {
  s->set_robot_id(request.robot_id());
  s->set_turn(record.turn);
  s->set_updated_unix_ms(absl::ToUnixMillis(record.now));
  s->set_expires_unix_ms(absl::ToUnixMillis(record.now + record.ttl));
  ttr::v1::HistoryEntry* h = s->add_history();
  h->set_turn(record.turn);
  h->set_kind(KindName(request));
  h->set_text(request.has_instruct() ? request.instruct().instruction()
              : request.has_answer() ? request.answer().text()
              : request.has_cancel() ? request.cancel().reason()
                                     : "");
  h->set_response(say);
  h->set_state(s->state());
  h->set_session_state(s->session_state());
  if (s->history_size() > record.max_history) {
    s->mutable_history()->DeleteSubrange(0, s->history_size() - record.max_history);
  }
}

ttr::v1::ResolveResponse BuildResponse(const ttr::v1::StoredSession& s, const std::string& say) {
  ttr::v1::ResolveResponse response;
  response.set_session_id(s.session_id());
  response.set_turn(s.turn());
  response.set_session_state(s.session_state());
  response.set_state(s.state());
  *response.mutable_candidates() = s.candidates();
  switch (s.session_state()) {
    case ttr::v1::SESSION_STATE_ABORTED: response.set_abort_reason(s.abort_reason()); break;
    case ttr::v1::SESSION_STATE_AWAITING_ANSWER:
      *response.mutable_question() = s.pending_question();
      break;
    default: *response.mutable_plan() = s.plan(); break;
  }
  response.set_say(say);
  *response.mutable_task() = s.task();
  return response;
}

ttr::v1::SessionInfo ToSessionInfo(const ttr::v1::StoredSession& s, bool with_history) {
  ttr::v1::SessionInfo info;
  info.set_robot_id(s.robot_id());
  info.set_session_id(s.session_id());
  info.set_turn(s.turn());
  info.set_session_state(s.session_state());
  *info.mutable_task() = s.task();
  *info.mutable_plan() = s.plan();
  *info.mutable_candidates() = s.candidates();
  if (s.session_state() == ttr::v1::SESSION_STATE_AWAITING_ANSWER) {
    *info.mutable_pending_question() = s.pending_question();
  }
  if (with_history) {
    *info.mutable_history() = s.history();
    info.set_state(s.state());
    info.set_instruction(s.instruction());
    *info.mutable_scene_regions() = s.scene_regions();
    *info.mutable_image_size() = s.image_size();
    *info.mutable_grounding_trace() = s.grounding_trace();
    if (s.has_grounded_object()) *info.mutable_grounded_object() = s.grounded_object();
    if (s.has_abort_reason()) info.set_abort_reason(s.abort_reason());
  }
  info.set_updated_unix_ms(s.updated_unix_ms());
  info.set_expires_unix_ms(s.expires_unix_ms());
  return info;
}

void CountAppliedTurn(const ttr::v1::ResolveRequest& request,
                      const ttr::v1::ResolveResponse& response, common::MetricRegistry* metrics) {
  const std::string state =
      ttr::v1::AmbiguityState_Name(response.state()).substr(sizeof("AMBIGUITY_STATE_") - 1);
  if (response.has_question()) common::CountQuestionAsked(metrics, state);
  if (response.session_state() == ttr::v1::SESSION_STATE_GROUNDED && response.has_plan()) {
    common::CountConversationEnded(metrics, "grounded");
  } else if (response.session_state() == ttr::v1::SESSION_STATE_ABORTED) {
    common::CountConversationEnded(metrics, request.has_cancel() ? "cancelled" : "aborted");
  }
}

}  // namespace session
