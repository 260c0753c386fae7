// ttr-language: the language service as its own process.
#include "common/server_flags.h"
#include "services/language/service_factory.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "language", "ttr-language --address=HOST:PORT: tokens, CRFs, embeddings");
  common::MetricRegistry metrics;  // Served at --metrics_address with the RPC counts.
  options.metrics_registry = &metrics;
  auto service = language::NewServiceFromFlags(&metrics);
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.LanguageService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.LanguageService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
