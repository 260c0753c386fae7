#include "services/session/session_store.h"

#include "absl/strings/str_cat.h"
#include "services/session/in_memory_session_store.h"
#include "services/session/redis_session_store.h"

namespace session {

absl::StatusOr<std::unique_ptr<SessionStore>> NewSessionStore(const SessionStoreOptions& options,
                                                              common::Clock* clock) {
  if (options.ttl <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("session_ttl: must be positive");
  }
  if (options.backend == "memory") return std::make_unique<InMemorySessionStore>(options, clock);
  if (options.backend == "redis") {
    auto store = RedisSessionStore::Create(options);
    if (!store.ok()) return store.status();
    return std::unique_ptr<SessionStore>(std::move(*store));
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "session_store: must be \"memory\" or \"redis\", got \"", options.backend, "\""));
}

}  // namespace session
