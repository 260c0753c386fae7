// Builds the grounding service from its flags. Shared by ttr-grounding and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_GROUNDING_SERVICE_FACTORY_H_
#define TTR_SERVICES_GROUNDING_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/grounding/grounding_service.h"

namespace grounding {

// Loads whatever the service needs (models, params, word vectors) as the flags
// say. Fails with a message naming the flag when a file is missing or malformed.
// `metrics` (not owned, may be null) receives the service's cache counters.
// `vectors`, when given (ttr-stack: the language service's table), is used
// instead of reading --grounding_vectors.
absl::StatusOr<std::unique_ptr<GroundingServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics = nullptr,
    std::shared_ptr<const language::Embeddings> vectors = nullptr);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_SERVICE_FACTORY_H_
