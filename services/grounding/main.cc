// ttr-grounding: the grounding service as its own process.
#include "common/server_flags.h"
#include "services/grounding/service_factory.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "grounding", "ttr-grounding --address=HOST:PORT: SWI ranking and ambiguity states");
  common::MetricRegistry metrics;  // Served at --metrics_address with the RPC counts.
  options.metrics_registry = &metrics;
  auto service = grounding::NewServiceFromFlags(&metrics);
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.GroundingService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.GroundingService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
