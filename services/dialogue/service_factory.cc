#include "services/dialogue/service_factory.h"

namespace dialogue {

absl::StatusOr<std::unique_ptr<DialogueServiceImpl>> NewServiceFromFlags() {
  return std::make_unique<DialogueServiceImpl>();
}

}  // namespace dialogue
