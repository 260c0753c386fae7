#include "services/language/service_factory.h"

namespace language {

absl::StatusOr<std::unique_ptr<LanguageServiceImpl>> NewServiceFromFlags() {
  return std::make_unique<LanguageServiceImpl>();
}

}  // namespace language
