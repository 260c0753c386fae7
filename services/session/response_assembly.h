// What a turn hands back: the session record finished for storing (turn number,
// times, history), the ResolveResponse built from it, SessionInfo as clients see
// a session, and the metrics of an applied turn. Pure functions except
// CountAppliedTurn (metrics); thread-safe.
#ifndef TTR_SERVICES_SESSION_RESPONSE_ASSEMBLY_H_
#define TTR_SERVICES_SESSION_RESPONSE_ASSEMBLY_H_

#include <string>

#include "absl/time/time.h"
#include "common/metrics.h"
#include "ttr/v1/session.pb.h"

namespace session {

// "instruct", "observe", "answer", "cancel" ("?" when no kind is set).
const char* KindName(const ttr::v1::ResolveRequest& request);

// Whether the conversation ended (GROUNDED or ABORTED).
bool Finished(const ttr::v1::StoredSession& session);

struct TurnRecord {
  int64_t turn = 0;          // The turn number the response gets.
  absl::Time now;            // When the turn is applied.
  absl::Duration ttl;        // The store's TTL (for expires_unix_ms).
  int max_history = 32;      // History entries kept (oldest dropped first).
};

// Stamps `session` with the robot, turn and times and appends the turn to its
// history (`say` is what the robot said).
void RecordTurn(const ttr::v1::ResolveRequest& request, const std::string& say,
                const TurnRecord& record, ttr::v1::StoredSession* session);

// The response to the turn that left `session` as it is.
ttr::v1::ResolveResponse BuildResponse(const ttr::v1::StoredSession& session,
                                       const std::string& say);

// SessionInfo as clients see it; without history when `with_history` is false.
ttr::v1::SessionInfo ToSessionInfo(const ttr::v1::StoredSession& session, bool with_history);

// Counts questions asked and conversations ended (ttr_questions_asked_total,
// ttr_conversations_total) in `metrics` (null: nowhere).
void CountAppliedTurn(const ttr::v1::ResolveRequest& request,
                      const ttr::v1::ResolveResponse& response, common::MetricRegistry* metrics);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_RESPONSE_ASSEMBLY_H_
