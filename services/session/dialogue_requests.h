// The requests the session sends the dialogue service, built from the stored
// session in one place: Ask (a question about the candidates, or the
// acknowledgement of a grounded object) and Interpret (an answer to the pending
// question). Pure functions; thread-safe.
#ifndef TTR_SERVICES_SESSION_DIALOGUE_REQUESTS_H_
#define TTR_SERVICES_SESSION_DIALOGUE_REQUESTS_H_

#include <cstdint>

#include "ttr/v1/dialogue.pb.h"
#include "ttr/v1/grounding.pb.h"
#include "ttr/v1/session.pb.h"

namespace session {

enum class AskFor {
  kQuestion,         // The question for session.state() about session.candidates().
  kAcknowledgement,  // NQ: "OK, I'll bring the white cup" for session.grounded_object().
};

// Fills `ask` for `what`; `seed` chooses the phrasing, `attempt` is 1 when
// asking again in other words. scene_regions: see FillSceneRegions.
void FillAskRequest(const ttr::v1::StoredSession& session, AskFor what, int attempt, uint64_t seed,
                    ttr::v1::GroundRequest* grounded, ttr::v1::AskRequest* ask);

// Fills `interpret` with the pending question, its candidates, the argument and
// the scene's regions (copied once); the answer and its annotation are the caller's.
void FillInterpretRequest(const ttr::v1::StoredSession& session,
                          ttr::v1::InterpretRequest* interpret);

// The scene's regions as grounding saw them (Candidate.region_indices index
// them). With `grounded` (this turn's GroundRequest, on the same arena as `to`
// and not needed again) they are moved out of it, no copy; otherwise copied
// once from the session.
void FillSceneRegions(const ttr::v1::StoredSession& session, ttr::v1::GroundRequest* grounded,
                      google::protobuf::RepeatedPtrField<ttr::v1::Region>* to);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_DIALOGUE_REQUESTS_H_
