// Conversions between the dialogue domain types and ttr.v1 dialogue protos,
// plus the request validation of the adapter. Pure functions; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_PROTO_CONVERT_H_
#define TTR_SERVICES_DIALOGUE_PROTO_CONVERT_H_

#include "absl/status/statusor.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "ttr/v1/dialogue.pb.h"

namespace dialogue {

State FromProto(ttr::v1::AmbiguityState state);
ttr::v1::AmbiguityState ToProto(State state);
TaskType FromProto(ttr::v1::TaskType task);
AnswerKind FromProto(ttr::v1::AnswerKind kind);
ttr::v1::AnswerKind ToProto(AnswerKind kind);
ttr::v1::AnswerAct ToProto(Act act);
Candidate FromProto(const ttr::v1::Candidate& proto);
Question FromProto(const ttr::v1::Question& proto);
void ToProto(const Question& question, ttr::v1::Question* out);

// Validates and converts an AskRequest. INVALID_ARGUMENT naming the field for
// an unspecified or unknown state, non-UTF-8 or oversized text (argument.text,
// task_text, candidates[i].caption), too many candidates, more than 10000
// scene_regions, a bad scene region (box, caption), or a candidate's
// region_indices outside the scene_regions.
absl::StatusOr<AskInput> AskInputFromProto(const ttr::v1::AskRequest& request,
                                           const AskOptions& options);
void ToProto(const AskResult& result, ttr::v1::AskResponse* out);

// Validates and converts an InterpretRequest. INVALID_ARGUMENT naming the field
// for an empty, non-UTF-8 or oversized answer (2000 bytes), too many candidates,
// question.options[i].candidate_index outside the candidates, bad boxes, and the
// scene_regions checks of AskInputFromProto.
absl::StatusOr<InterpretInput> InterpretInputFromProto(const ttr::v1::InterpretRequest& request,
                                                       int max_candidates);
void ToProto(const Interpretation& result, ttr::v1::InterpretResponse* out);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_PROTO_CONVERT_H_
