// ttr-captioning: the captioning service as its own process.
#include "common/server_flags.h"
#include "services/captioning/service_factory.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "captioning", "ttr-captioning --address=HOST:PORT: dense regions from images");
  auto service = captioning::NewServiceFromFlags();
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.CaptioningService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.CaptioningService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
