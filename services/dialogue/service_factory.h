// Builds the dialogue service from its flags. Shared by ttr-dialogue and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_
#define TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/dialogue/dialogue_service.h"

namespace dialogue {

// Dialogue options from --dialogue_max_candidates, --dialogue_max_listed and
// --dialogue_correct_typos; INVALID_ARGUMENT naming the flag when out of range.
absl::StatusOr<DialogueOptions> DialogueOptionsFromFlags();

// Loads whatever the service needs (models, params) as the flags say. Fails with
// a message naming the flag when a file is missing or malformed.
absl::StatusOr<std::unique_ptr<DialogueServiceImpl>> NewServiceFromFlags();

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_
