#include "services/session/service_factory.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, captioning_address, "127.0.0.1:50052",
          "ttr-session: ttr.v1.CaptioningService HOST:PORT. Env: TTR_CAPTIONING_ADDRESS");
ABSL_FLAG(std::string, language_address, "127.0.0.1:50053",
          "ttr-session: ttr.v1.LanguageService HOST:PORT. Env: TTR_LANGUAGE_ADDRESS");
ABSL_FLAG(std::string, grounding_address, "127.0.0.1:50054",
          "ttr-session: ttr.v1.GroundingService HOST:PORT. Env: TTR_GROUNDING_ADDRESS");
ABSL_FLAG(std::string, dialogue_address, "127.0.0.1:50055",
          "ttr-session: ttr.v1.DialogueService HOST:PORT. Env: TTR_DIALOGUE_ADDRESS");

namespace session {

absl::StatusOr<std::unique_ptr<SessionServiceImpl>> NewServiceFromFlags() {
  return std::make_unique<SessionServiceImpl>();
}

BackendAddresses BackendAddressesFromFlags(int max_message_bytes) {
  return BackendAddresses{absl::GetFlag(FLAGS_captioning_address),
                          absl::GetFlag(FLAGS_language_address),
                          absl::GetFlag(FLAGS_grounding_address),
                          absl::GetFlag(FLAGS_dialogue_address), max_message_bytes};
}

}  // namespace session
