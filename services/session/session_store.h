// Where sessions live between turns. Two implementations: InMemorySessionStore
// (the embedded default, TTL by an injected clock) and RedisSessionStore (shared
// by session replicas, survives a session-server restart). Sessions are kept as
// serialized ttr.v1.StoredSession bytes. Writes are compare-and-set on the turn
// number, so two servers never both apply the same turn. Implementations are
// thread-safe.
//
//   auto store = NewSessionStore(options, common::RealClock::Get());
//   auto session = (*store)->Get("r1");        // nullopt when none or expired
//   (*store)->CompareAndSet("r1", /*expected_turn=*/3, updated);  // false: lost a race
#ifndef TTR_SERVICES_SESSION_SESSION_STORE_H_
#define TTR_SERVICES_SESSION_SESSION_STORE_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "common/metrics.h"
#include "ttr/v1/session.pb.h"

namespace session {

struct SessionStoreOptions {
  // "memory" (default) or "redis".
  std::string backend = "memory";
  // HOST:PORT of the Redis server (backend "redis"). Default 127.0.0.1:6379.
  std::string redis_address = "127.0.0.1:6379";
  // Time a Redis command may take before the store reports UNAVAILABLE. Default 1 s.
  absl::Duration redis_timeout = absl::Seconds(1);
  // Prefix of the Redis keys; one key per robot. Default "ttr:session:".
  std::string redis_key_prefix = "ttr:session:";
  // Pooled Redis connections (each turn borrows one). Default 8.
  int redis_connections = 8;
  // A session untouched this long is forgotten. Default 30 minutes.
  absl::Duration ttl = absl::Minutes(30);
  // Counts ttr_conversations_total{outcome="expired"} when the memory store drops
  // an unfinished session at its TTL (Redis expires keys itself: not counted).
  // Not owned; nullptr (default) counts nothing.
  common::MetricRegistry* metrics = nullptr;
  // Memory store: live sessions kept at most; a new robot's first turn past it
  // gets RESOURCE_EXHAUSTED (live sessions are never evicted to make room).
  // Default 10000. (Redis: bounded by its maxmemory with noeviction.)
  int max_sessions = 10000;
  // Memory store: serialized bytes of all live sessions at most; a write that
  // would pass it gets RESOURCE_EXHAUSTED. Default 2 GiB.
  int64_t max_bytes = int64_t{2} << 30;
};

struct SessionPage {
  std::vector<ttr::v1::StoredSession> sessions;
  std::string next_page_token;  // Empty on the last page.
};

class SessionStore {
 public:
  virtual ~SessionStore() = default;

  // The robot's live session; nullopt when there is none or it expired.
  // UNAVAILABLE when the backend cannot be reached.
  virtual absl::StatusOr<std::optional<ttr::v1::StoredSession>> Get(const std::string& robot_id) = 0;

  // The same, shared and never changed (nullptr when there is none): the
  // memory store hands out the message it holds, without a copy; others read
  // one as Get does.
  virtual absl::StatusOr<std::shared_ptr<const ttr::v1::StoredSession>> GetShared(
      const std::string& robot_id) {
    absl::StatusOr<std::optional<ttr::v1::StoredSession>> got = Get(robot_id);
    if (!got.ok()) return got.status();
    if (!got->has_value()) return nullptr;
    return std::make_shared<const ttr::v1::StoredSession>(std::move(**got));
  }

  // Stores `session` (keyed by session.robot_id(), expiring after the TTL) if the
  // stored session's turn is `expected_turn` (0: no live session). Returns false,
  // without writing, when another writer got there first; RESOURCE_EXHAUSTED when
  // the store is full (max_sessions, max_bytes).
  virtual absl::StatusOr<bool> CompareAndSet(const std::string& robot_id, int64_t expected_turn,
                                             ttr::v1::StoredSession session) = 0;

  // Forgets the robot's session; returns whether one existed.
  virtual absl::StatusOr<bool> Delete(const std::string& robot_id) = 0;

  // Up to `page_size` live sessions, continuing after `page_token` ("" = start).
  // INVALID_ARGUMENT for a token this store did not hand out.
  virtual absl::StatusOr<SessionPage> List(int page_size, const std::string& page_token) = 0;

  // OK when the backend answers; UNAVAILABLE naming the store (never its
  // address) when it does not. The memory store is always reachable.
  virtual absl::Status Ping() { return absl::OkStatus(); }
  // True when no call waits on the network (the memory store).
  virtual bool InProcess() const { return false; }
};

// Builds the store that options.backend names. INVALID_ARGUMENT for an unknown
// backend or a non-positive TTL. A Redis store connects lazily, so a Redis that
// is down at start-up only makes turns fail with UNAVAILABLE until it is up.
// `clock` (not owned) must outlive the store.
absl::StatusOr<std::unique_ptr<SessionStore>> NewSessionStore(const SessionStoreOptions& options,
                                                              common::Clock* clock);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SESSION_STORE_H_
