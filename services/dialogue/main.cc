// ttr-dialogue: the dialogue service as its own process.
#include "common/server_flags.h"
#include "services/dialogue/service_factory.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "dialogue", "ttr-dialogue --address=HOST:PORT: questions and answers");
  auto service = dialogue::NewServiceFromFlags();
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.DialogueService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.DialogueService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
