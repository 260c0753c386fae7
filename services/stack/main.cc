// ttr-stack: all five services in one process behind one port. The session
// service reaches the others through an in-process channel over the same
// contracts, exactly as it would over the network. Takes every service's flags.
#include "common/server_flags.h"
#include "services/captioning/service_factory.h"
#include "services/dialogue/service_factory.h"
#include "services/grounding/service_factory.h"
#include "services/language/service_factory.h"
#include "services/session/console/console_flags.h"
#include "services/session/service_factory.h"
#include "services/session/store_health.h"
#include "spdlog/spdlog.h"

namespace {

template <typename T>
std::unique_ptr<T> OrExit(absl::StatusOr<std::unique_ptr<T>> service) {
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    std::exit(1);
  }
  return std::move(*service);
}

}  // namespace

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "stack", "ttr-stack --address=HOST:PORT: the five ttr services in one process");
  options.serving_at_start = false;
  common::MetricRegistry metrics;  // One registry for the five services and /metrics.
  options.metrics_registry = &metrics;
  auto captioning = OrExit(captioning::NewServiceFromFlags());
  auto language = OrExit(language::NewServiceFromFlags(&metrics));
  auto grounding = OrExit(grounding::NewServiceFromFlags(&metrics));
  auto dialogue = OrExit(dialogue::NewServiceFromFlags());
  auto session = OrExit(session::NewServiceFromFlags(&metrics));
  auto console = OrExit(session::NewConsoleFromFlags(session.get(), options));  // Or nullptr.
  auto server = common::GrpcServer::Start(
      options,
      {captioning.get(), language.get(), grounding.get(), dialogue.get(), session.get()},
      {"ttr.v1.CaptioningService", "ttr.v1.LanguageService", "ttr.v1.GroundingService",
       "ttr.v1.DialogueService", "ttr.v1.SessionService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  session->Connect(session::BackendsOverChannel((*server)->InProcessChannel()));
  if (console != nullptr) session::AttachConsole(console.get(), **server);
  (*server)->SetServing(true);
  // The session service's health follows its store (Redis down -> NOT_SERVING).
  auto watch = session::WatchStoreHealth(
      [&] { return session->StoreHealth(); },
      [&](bool ok) { (*server)->SetServing("ttr.v1.SessionService", ok); }, absl::Seconds(1));
  spdlog::info("ttr-stack listening on {} (5 services); stop with SIGTERM or Ctrl-C",
               (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
