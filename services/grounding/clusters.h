// Object identity, first step: the relevant captions of a scene grouped into
// clusters, one per physical object (see identity.h for the rule). Captions are
// taken best first and join the cluster of an object they name whose boxes they
// overlap, attributes compatible; a second pass joins clusters that one order
// of captions left apart although their own boxes say they are one object. Pure.
#ifndef TTR_SERVICES_GROUNDING_CLUSTERS_H_
#define TTR_SERVICES_GROUNDING_CLUSTERS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/stop.h"
#include "services/grounding/describe.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/types.h"

namespace grounding {

struct Cluster {
  std::vector<int> members;  // Region indices, best first.
  // Other object heads captions on the same box gave it (a captioner unsure of the name).
  std::vector<std::string> other_heads;
  Box box;                   // Union of the members' boxes.
  std::vector<Box> boxes;    // The members' boxes.
  ObjectDescription description;
  float best_score = 0;      // Highest captioner score among the members.
};

// IoU with a box already described as the object at which a description is the
// same object whatever its colour or material words say.
inline constexpr float kSamePlace = 0.7f;

// `order`: the relevant region indices, best f(A, c) first; `described[i]` and
// `sim[i]` by region. Appends "pruned" (names no object) and "merged" entries to
// `trace`; returns the status of `stop` when it says stop.
absl::StatusOr<std::vector<Cluster>> BuildClusters(
    absl::Span<const Region> regions, absl::Span<const int> order,
    absl::Span<const ObjectDescription> described, absl::Span<const float> sim,
    const GroundingParams& p, const Lexicon& lexicon, const common::Stop& stop,
    std::vector<TraceEntry>* trace);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_CLUSTERS_H_
