// Builds the captioning service from its flags. Shared by ttr-captioning and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_
#define TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/captioning/captioning_service.h"

namespace captioning {

// Loads whatever the service needs (models, params) as the flags say. Fails with
// a message naming the flag when a file is missing or malformed.
absl::StatusOr<std::unique_ptr<CaptioningServiceImpl>> NewServiceFromFlags();

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_
