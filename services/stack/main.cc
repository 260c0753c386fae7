// ttr-stack: all five services in one process behind one port, each also
// served over gRPC as by its own binary. The session service calls the other
// four directly (local_backends.h: their handlers, with the same request and
// response messages, deadlines, cancellation and statuses, but no serialising
// and no thread hop); grounding shares the language service's word vectors.
// Takes every service's flags.
#include "common/server_flags.h"
#include "services/captioning/service_factory.h"
#include "services/dialogue/service_factory.h"
#include "services/grounding/service_factory.h"
#include "services/language/service_factory.h"
#include "services/session/console/console_flags.h"
#include "services/session/service_factory.h"
#include "services/session/store_health.h"
#include "services/stack/local_backends.h"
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
  // The language service's vectors, not a second copy (it outlives grounding here).
  std::shared_ptr<const language::Embeddings> vectors;
  if (language->analyzer().has_embeddings()) {
    vectors = std::shared_ptr<const language::Embeddings>(std::shared_ptr<void>(),
                                                          &language->analyzer().embeddings());
  }
  auto grounding = OrExit(grounding::NewServiceFromFlags(&metrics, vectors));
  // Dialogue reads answer words by meaning with the same vectors (soft_match.h).
  auto dialogue = OrExit(dialogue::NewServiceFromFlags(vectors.get()));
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
  session->Connect(
      stack::LocalBackends(captioning.get(), language.get(), grounding.get(), dialogue.get(),
                           &metrics));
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
