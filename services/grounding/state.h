// The ambiguity state of DESIGN.md section 3 from the candidates that name the
// argument's object, and the attribute rules it rests on: matching, conflicts
// of one kind, telling candidates apart, merging the attributes of one object
// described several times. Pure functions; thread-safe.
#ifndef TTR_SERVICES_GROUNDING_STATE_H_
#define TTR_SERVICES_GROUNDING_STATE_H_

#include <string>
#include <vector>

#include "common/phrase.h"
#include "services/grounding/matching.h"
#include "services/grounding/types.h"

namespace grounding {

// Decides the state from the candidates that name the argument's object
// (`matching` holds indices into `candidates`; an index may appear twice for a
// group candidate, "two chairs", which stands for several identical objects).
// Returns the state and, for NQ, the grounded candidate index (else -1);
// `reason` gets a readable explanation.
AmbiguityState DecideState(const std::vector<common::Attribute>& argument_attributes,
                           const std::vector<Candidate>& candidates,
                           const std::vector<int>& matching, int* grounded_index,
                           std::string* reason);

// True when two descriptions of one object can be the same physical object:
// no colour, material or pattern of one contradicts one of the same kind of the
// other ("blue car" vs "red car" are two cars; "red and white chair" and
// "white chair" can be one, and so can colours people give one thing: "grey
// car" and "silver car", "colorful" and "red", the shared lexicon's
// close_colours.tsv). Size, shape and state words are relative or
// change, and people name one object's type differently ("potted plant",
// "house plant"), so those never split an object.
bool AttributesCompatible(const std::vector<common::Attribute>& a,
                          const std::vector<common::Attribute>& b);

// Adds `from` to `into` without repeats or contradictions of one object: an
// attribute already covered by a more specific one is dropped ("white" next to
// "red and white"), a more specific one replaces the one it covers.
void MergeAttributes(const std::vector<common::Attribute>& from,
                     std::vector<common::Attribute>* into);

// "red and white plastic chair": the attributes in English order (size, state,
// shape, colour, pattern, material, type) and the object's name.
std::string CandidateCaption(const std::vector<common::Attribute>& attributes,
                             const ObjectTerm& object);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_STATE_H_
