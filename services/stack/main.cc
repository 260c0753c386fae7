// ttr-stack: all five services in one process behind one port. The session
// service reaches the others through an in-process channel over the same
// contracts, exactly as it would over the network.
#include "common/server_flags.h"
#include "services/captioning/captioning_service.h"
#include "services/dialogue/dialogue_service.h"
#include "services/grounding/grounding_service.h"
#include "services/language/language_service.h"
#include "services/session/session_service.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "stack", "ttr-stack --address=HOST:PORT: the five ttr services in one process");
  options.serving_at_start = false;
  captioning::CaptioningServiceImpl captioning;
  language::LanguageServiceImpl language;
  grounding::GroundingServiceImpl grounding;
  dialogue::DialogueServiceImpl dialogue;
  session::SessionServiceImpl session;
  auto server = common::GrpcServer::Start(
      options, {&captioning, &language, &grounding, &dialogue, &session},
      {"ttr.v1.CaptioningService", "ttr.v1.LanguageService", "ttr.v1.GroundingService",
       "ttr.v1.DialogueService", "ttr.v1.SessionService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  session.Connect(session::BackendsOverChannel((*server)->InProcessChannel()));
  (*server)->SetServing(true);
  spdlog::info("ttr-stack listening on {} (5 services); stop with SIGTERM or Ctrl-C",
               (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
