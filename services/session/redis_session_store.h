// SessionStore in Redis through hiredis: one hash per robot
// ("<prefix><robot_id>" -> {turn, data}) with a PEXPIRE TTL. CompareAndSet is a
// Lua script, so the turn check and the write are atomic across every session
// server sharing the Redis. Connections are pooled and re-opened after an error;
// an unreachable Redis gives UNAVAILABLE naming the address. Thread-safe.
#ifndef TTR_SERVICES_SESSION_REDIS_SESSION_STORE_H_
#define TTR_SERVICES_SESSION_REDIS_SESSION_STORE_H_

#include <memory>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "services/session/session_store.h"

struct redisContext;

namespace session {

class RedisSessionStore final : public SessionStore {
 public:
  // INVALID_ARGUMENT when options.redis_address is not HOST:PORT. Does not connect.
  static absl::StatusOr<std::unique_ptr<RedisSessionStore>> Create(const SessionStoreOptions& options);
  ~RedisSessionStore() override;

  absl::StatusOr<std::optional<ttr::v1::StoredSession>> Get(const std::string& robot_id) override;
  absl::StatusOr<bool> CompareAndSet(const std::string& robot_id, int64_t expected_turn,
                                     ttr::v1::StoredSession session) override;
  absl::StatusOr<bool> Delete(const std::string& robot_id) override;
  absl::StatusOr<SessionPage> List(int page_size, const std::string& page_token) override;
  absl::Status Ping() override;

 private:
  class Connection;  // A borrowed redisContext, returned to the pool on destruction.
  RedisSessionStore(const SessionStoreOptions& options, std::string host, int port);
  absl::StatusOr<Connection> Borrow();
  void Return(redisContext* context);

  const SessionStoreOptions options_;
  const std::string host_;
  const int port_;
  absl::Mutex mu_;
  std::vector<redisContext*> idle_ ABSL_GUARDED_BY(mu_);
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_REDIS_SESSION_STORE_H_
