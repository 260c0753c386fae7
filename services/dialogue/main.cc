// ttr-dialogue: the dialogue service as its own process.
#include "common/server_flags.h"
#include "services/dialogue/dialogue_service.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "dialogue", "ttr-dialogue --address=HOST:PORT: questions and answers");
  dialogue::DialogueServiceImpl service;
  auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.DialogueService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.DialogueService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
