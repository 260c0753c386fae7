// SessionStore in process memory: a map from robot id to session with an expiry
// time from the injected clock. Sessions are kept as immutable messages (a Get
// copies, never parses) and counted at their serialized size against max_bytes.
// Lost when the process exits. Thread-safe.
#ifndef TTR_SERVICES_SESSION_IN_MEMORY_SESSION_STORE_H_
#define TTR_SERVICES_SESSION_IN_MEMORY_SESSION_STORE_H_

#include <map>
#include <memory>

#include "absl/synchronization/mutex.h"
#include "services/session/session_store.h"

namespace session {

class InMemorySessionStore final : public SessionStore {
 public:
  // `clock` (not owned) must outlive the store.
  InMemorySessionStore(const SessionStoreOptions& options, common::Clock* clock);

  absl::StatusOr<std::optional<ttr::v1::StoredSession>> Get(const std::string& robot_id) override;
  absl::StatusOr<std::shared_ptr<const ttr::v1::StoredSession>> GetShared(
      const std::string& robot_id) override;
  absl::StatusOr<bool> CompareAndSet(const std::string& robot_id, int64_t expected_turn,
                                     ttr::v1::StoredSession session) override;
  absl::StatusOr<bool> Delete(const std::string& robot_id) override;
  absl::StatusOr<SessionPage> List(int page_size, const std::string& page_token) override;
  bool InProcess() const override { return true; }

 private:
  struct Entry {
    std::shared_ptr<const ttr::v1::StoredSession> session;
    int64_t bytes = 0;  // Its serialized size.
    int64_t turn = 0;
    absl::Time expires;
    bool finished = false;  // GROUNDED or ABORTED: its expiry ends no conversation.
  };
  // Erases `it`, counting an unfinished session as an expired conversation.
  std::map<std::string, Entry>::iterator EraseExpiredLocked(
      std::map<std::string, Entry>::iterator it) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // Drops expired entries; called with mu_ held, at most once per second.
  void SweepLocked(absl::Time now) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  // Erases `it`, keeping bytes_ right.
  std::map<std::string, Entry>::iterator EraseLocked(
      std::map<std::string, Entry>::iterator it) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const absl::Duration ttl_;
  const int max_sessions_;
  const int64_t max_bytes_;
  common::Clock* const clock_;
  common::MetricRegistry* const metrics_;
  absl::Mutex mu_;
  std::map<std::string, Entry> sessions_ ABSL_GUARDED_BY(mu_);  // Ordered for paging.
  int64_t bytes_ ABSL_GUARDED_BY(mu_) = 0;  // Sum of the entries' bytes.
  absl::Time last_sweep_ ABSL_GUARDED_BY(mu_) = absl::InfinitePast();
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_IN_MEMORY_SESSION_STORE_H_
