// ttr-session: the session service as its own process, reaching the other four
// services by address.
#include "absl/flags/flag.h"
#include "common/server_flags.h"
#include "services/session/session_service.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, captioning_address, "127.0.0.1:50052",
          "ttr.v1.CaptioningService HOST:PORT. Env: TTR_CAPTIONING_ADDRESS");
ABSL_FLAG(std::string, language_address, "127.0.0.1:50053",
          "ttr.v1.LanguageService HOST:PORT. Env: TTR_LANGUAGE_ADDRESS");
ABSL_FLAG(std::string, grounding_address, "127.0.0.1:50054",
          "ttr.v1.GroundingService HOST:PORT. Env: TTR_GROUNDING_ADDRESS");
ABSL_FLAG(std::string, dialogue_address, "127.0.0.1:50055",
          "ttr.v1.DialogueService HOST:PORT. Env: TTR_DIALOGUE_ADDRESS");

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "session", "ttr-session --address=HOST:PORT: per-robot Resolve conversations");
  session::BackendAddresses addresses{
      absl::GetFlag(FLAGS_captioning_address), absl::GetFlag(FLAGS_language_address),
      absl::GetFlag(FLAGS_grounding_address), absl::GetFlag(FLAGS_dialogue_address),
      options.max_message_bytes};
  session::SessionServiceImpl service;
  service.Connect(session::BackendsAt(addresses));
  auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.SessionService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.SessionService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
