// Builds the language service from its flags. Shared by ttr-language and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_LANGUAGE_SERVICE_FACTORY_H_
#define TTR_SERVICES_LANGUAGE_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/language/language_service.h"

namespace language {

// Loads whatever the service needs (models, params) as the flags say. Fails with
// a message naming the flag when a file is missing or malformed.
// `metrics` (not owned, may be null) receives the service's cache counters.
absl::StatusOr<std::unique_ptr<LanguageServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics = nullptr);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_SERVICE_FACTORY_H_
