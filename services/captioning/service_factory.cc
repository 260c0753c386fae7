#include "services/captioning/service_factory.h"

namespace captioning {

absl::StatusOr<std::unique_ptr<CaptioningServiceImpl>> NewServiceFromFlags() {
  return std::make_unique<CaptioningServiceImpl>();
}

}  // namespace captioning
