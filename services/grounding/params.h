// The tuned grounding parameters file (data/params/grounding.json):
//   {"alpha": a, "beta": b,
//    "weights": {"object": w, "attribute": w, "spatial_landmark": w, "other": w},
//    "variants": {"ttr": {...same keys...}, "swi": {...}, "avg": {...}, "meteor": {...}}}
// The top level holds the ttr parameters (the language service's Encode reads
// its "weights"); a variant missing from "variants" uses the top level. Pure
// functions; thread-safe.
#ifndef TTR_SERVICES_GROUNDING_PARAMS_H_
#define TTR_SERVICES_GROUNDING_PARAMS_H_

#include <string>

#include "absl/status/statusor.h"
#include "services/grounding/grounder.h"

namespace grounding {

// Parses the JSON text. INVALID_ARGUMENT naming the key when a value is missing,
// not a number, not finite, or a cutoff outside [-1, 1] (alpha) / [0, 1] (beta).
absl::StatusOr<ParamsByVariant> ParseParams(const std::string& json_text);
// Reads and parses `path`; NOT_FOUND when the file cannot be read.
absl::StatusOr<ParamsByVariant> LoadParams(const std::string& path);
// The JSON text of `params` in the layout above (ttr at the top level).
std::string ParamsToJson(const ParamsByVariant& params);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_PARAMS_H_
