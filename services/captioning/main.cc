// ttr-captioning: the captioning service as its own process.
#include "common/server_flags.h"
#include "services/captioning/captioning_service.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "captioning", "ttr-captioning --address=HOST:PORT: dense regions from images");
  captioning::CaptioningServiceImpl service;
  auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.CaptioningService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.CaptioningService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
