#include "services/grounding/service_factory.h"

namespace grounding {

absl::StatusOr<std::unique_ptr<GroundingServiceImpl>> NewServiceFromFlags() {
  return std::make_unique<GroundingServiceImpl>();
}

}  // namespace grounding
