// SWI class weights (lambda per semantic class) read from the shared params
// file written by the grounding tuner, data/params/grounding.json:
//   {"alpha": .., "beta": .., "weights": {"object": .., "attribute": ..,
//    "spatial_landmark": .., "other": ..}, ...}
// Pure functions; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_SWI_PARAMS_H_
#define TTR_SERVICES_LANGUAGE_SWI_PARAMS_H_

#include <string>

#include "absl/status/statusor.h"
#include "services/language/analyzer.h"

namespace language {

// Used when no params file exists: object 1.0, attribute 0.5,
// spatial_landmark 0.2, other 0.05 (the object word dominates, attributes
// count, context words barely).
ClassWeights DefaultClassWeights();

// Reads the "weights" object of `path`; classes it does not name keep their
// default. kNotFound when the file is missing; kInvalidArgument naming the key
// when the JSON is malformed or a weight is not a finite number >= 0.
absl::StatusOr<ClassWeights> ReadClassWeights(const std::string& path);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_SWI_PARAMS_H_
