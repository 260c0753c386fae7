// ttr-session: the session service as its own process, reaching the other four
// services by address (--captioning_address and friends).
#include "common/server_flags.h"
#include "services/session/console/console_flags.h"
#include "services/session/service_factory.h"
#include "services/session/store_health.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "session", "ttr-session --address=HOST:PORT: per-robot Resolve conversations");
  common::MetricRegistry metrics;  // Served at --metrics_address with the RPC counts.
  options.metrics_registry = &metrics;
  auto service = session::NewServiceFromFlags(&metrics);
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto console = session::NewConsoleFromFlags(service->get(), options);  // nullptr when off.
  if (!console.ok()) {
    spdlog::critical("{}", console.status().ToString());
    return 1;
  }
  auto backends = session::BackendAddressesFromFlags(options.internal_max_message_bytes);
  if (!backends.ok()) {
    spdlog::critical("{}", backends.status().ToString());
    return 1;
  }
  (*service)->Connect(session::BackendsAt(*backends));
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.SessionService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  if (*console != nullptr) session::AttachConsole(console->get(), **server);
  // NOT_SERVING while the session store does not answer (Redis down), SERVING again after.
  auto watch = session::WatchStoreHealth(
      [&] { return (*service)->StoreHealth(); },
      [&](bool ok) {
        (*server)->SetServing("ttr.v1.SessionService", ok);
        (*server)->SetServing("", ok);
      },
      absl::Seconds(1));
  spdlog::info("ttr.v1.SessionService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
