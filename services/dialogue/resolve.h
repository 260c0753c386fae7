// Stage 4 of answer reading: applies the references to the offered candidates,
// in order: attributes (the candidates matching most of them), object words,
// landmarks (a relation the boxes show with a scene region of that object, else
// the landmark word in the caption), then positions, sizes and ordinals among
// what is left. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_RESOLVE_H_
#define TTR_SERVICES_DIALOGUE_RESOLVE_H_

#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/references.h"
#include "services/dialogue/relations.h"

namespace dialogue {

struct Resolution {
  std::vector<int> remaining;   // Candidate indices left, in option order.
  bool applied = false;         // Some reference narrowed or addressed the set.
  bool landmark_in_scene = false;  // Every landmark is a scene region whose relation narrowed the set.
  bool landmark_resolved = false;  // A landmark relation narrowed the set.
  std::vector<int> excluded;       // Offered candidates a negated reference names.
};

Resolution Resolve(const References& refs, const AnswerContext& ctx,
                   const RelationOptions& options);

// The candidates among `set` that stand in `ref`'s relation to a scene region
// whose head noun is the landmark's (lexicon SameObject); next to falls back
// to near when no candidate is next to one. Sets *in_scene when such a region
// exists. `heads` are RegionHeads(ctx.scene).
std::vector<int> ByLandmark(const std::vector<int>& set, const LandmarkRef& ref,
                            const AnswerContext& ctx, const std::vector<std::string>& heads,
                            const RelationOptions& options, bool* in_scene);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_RESOLVE_H_
