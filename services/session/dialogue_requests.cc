#include "services/session/dialogue_requests.h"

#include "absl/strings/str_cat.h"

namespace session {
namespace {

// The argument of an acknowledgement. Grounded by the instruction (NQ) it is
// the argument as said; grounded by an answer it names what was chosen ("OK,
// I'll bring the white cup"), not the words of the instruction ("the cup").
void AcknowledgedArgument(const ttr::v1::StoredSession& s, ttr::v1::AnnotatedPhrase* argument) {
  if (s.state() == ttr::v1::AMBIGUITY_STATE_NQ) {
    *argument = s.annotated_argument();
    return;
  }
  const ttr::v1::Candidate& chosen = s.grounded_object();
  argument->set_text(absl::StrCat("the ", chosen.caption()));
  argument->set_object_head(chosen.object_head());
  *argument->mutable_attributes() = chosen.attributes();
  argument->set_landmark(s.annotated_argument().landmark());
}

}  // namespace

void FillSceneRegions(const ttr::v1::StoredSession& s, ttr::v1::GroundRequest* grounded,
                      google::protobuf::RepeatedPtrField<ttr::v1::Region>* to) {
  const auto& regions = s.scene_regions().regions();
  if (grounded == nullptr || grounded->regions_size() != regions.size() ||
      grounded->GetArena() != to->GetArena()) {
    *to = regions;
    return;
  }
  to->Reserve(regions.size());
  for (ttr::v1::AnnotatedRegion& r : *grounded->mutable_regions()) {
    to->Add()->Swap(r.mutable_region());  // Same arena: a pointer swap.
  }
}

void FillAskRequest(const ttr::v1::StoredSession& s, AskFor what, int attempt, uint64_t seed,
                    ttr::v1::GroundRequest* grounded, ttr::v1::AskRequest* ask) {
  if (what == AskFor::kAcknowledgement) {
    ask->set_state(ttr::v1::AMBIGUITY_STATE_NQ);
    AcknowledgedArgument(s, ask->mutable_argument());
    *ask->add_candidates() = s.grounded_object();
  } else {
    ask->set_state(s.state());
    *ask->mutable_argument() = s.annotated_argument();
    *ask->mutable_candidates() = s.candidates();
  }
  ask->set_task(s.task().type());
  ask->set_seed(seed);
  ask->set_attempt(attempt);
  if (s.has_image_size()) *ask->mutable_image_size() = s.image_size();
  ask->set_task_text(s.instruction());
  FillSceneRegions(s, grounded, ask->mutable_scene_regions());
}

void FillInterpretRequest(const ttr::v1::StoredSession& s, ttr::v1::InterpretRequest* interpret) {
  *interpret->mutable_question() = s.pending_question();
  *interpret->mutable_candidates() = s.candidates();
  *interpret->mutable_argument() = s.annotated_argument();
  if (s.has_image_size()) *interpret->mutable_image_size() = s.image_size();
  FillSceneRegions(s, nullptr, interpret->mutable_scene_regions());
}

}  // namespace session
