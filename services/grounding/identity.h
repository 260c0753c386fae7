// Object identity (the ttr variant): the relevant captions of a scene become one
// candidate per physical object. People and dense captioners describe one
// object several times with boxes that overlap little; two descriptions are one
// object when they name the same object (head noun, synonym or close hypernym),
// their attributes do not contradict (AttributesCompatible) and their boxes
// overlap: one mostly inside a box already described as the object
// (intersection over the smaller box > containment) or IoU with the object's
// box > beta. Captions on the same box (to the pixel) that name different objects
// are one detection the captioner could not name for sure ("a white horse", "a
// white cow"): one object, its other names kept in Candidate::other_heads. The
// closest name wins: a purse is not "the bag" when a bag is in
// view. Captions about several objects ("two chairs") are
// evidence that there are several, not candidates of their own, unless they are
// all the scene says. Pure; thread-safe when the Lexicon is.
#ifndef TTR_SERVICES_GROUNDING_IDENTITY_H_
#define TTR_SERVICES_GROUNDING_IDENTITY_H_

#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/stop.h"
#include "services/grounding/describe.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/types.h"

namespace grounding {

struct ObjectsResult {
  std::vector<Candidate> candidates;  // Best similarity first.
  // Indices of the candidates that name the argument's object, for DecideState;
  // a group candidate standing for several identical objects appears twice.
  std::vector<int> matching;
};

// `order`: the relevant region indices, best f(A, c) first; `described[i]` and
// `sim[i]` are indexed by region. Appends "kept", "merged", "group" (a group
// candidate, or a group caption's attribute given to an object inside it) and
// "pruned" entries to `trace`. Returns the status of `stop` (checked every few
// hundred regions) when it says stop.
absl::StatusOr<ObjectsResult> IdentifyObjects(absl::Span<const Region> regions,
                                              absl::Span<const int> order,
                                              absl::Span<const ObjectDescription> described,
                                              absl::Span<const float> sim,
                                              const ObjectTerm& arg_object,
                                              const GroundingParams& params,
                                              const Lexicon& lexicon,
                                              std::vector<TraceEntry>* trace,
                                              const common::Stop& stop = common::Stop::Never());

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_IDENTITY_H_
