#include "services/session/in_memory_session_store.h"

namespace session {

InMemorySessionStore::InMemorySessionStore(const SessionStoreOptions& options, common::Clock* clock)
    : ttl_(options.ttl), clock_(clock), metrics_(options.metrics) {}

std::map<std::string, InMemorySessionStore::Entry>::iterator
InMemorySessionStore::EraseExpiredLocked(std::map<std::string, Entry>::iterator it) {
  if (!it->second.finished) common::CountConversationEnded(metrics_, "expired");
  return sessions_.erase(it);
}

void InMemorySessionStore::SweepLocked(absl::Time now) {
  if (now - last_sweep_ < absl::Seconds(1)) return;
  last_sweep_ = now;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    it = it->second.expires <= now ? EraseExpiredLocked(it) : std::next(it);
  }
}

absl::StatusOr<std::optional<ttr::v1::StoredSession>> InMemorySessionStore::Get(
    const std::string& robot_id) {
  const absl::Time now = clock_->Now();
  std::string bytes;
  {
    absl::MutexLock lock(&mu_);
    auto it = sessions_.find(robot_id);
    if (it == sessions_.end()) return std::nullopt;
    if (it->second.expires <= now) {
      EraseExpiredLocked(it);
      return std::nullopt;
    }
    bytes = it->second.bytes;
  }
  ttr::v1::StoredSession session;
  if (!session.ParseFromString(bytes)) {
    return absl::DataLossError("session store: stored session of " + robot_id + " is corrupt");
  }
  return session;
}

absl::StatusOr<bool> InMemorySessionStore::CompareAndSet(const std::string& robot_id,
                                                         int64_t expected_turn,
                                                         const ttr::v1::StoredSession& session) {
  std::string bytes = session.SerializeAsString();
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  SweepLocked(now);
  auto it = sessions_.find(robot_id);
  const bool live = it != sessions_.end() && it->second.expires > now;
  const int64_t current = live ? it->second.turn : 0;
  if (current != expected_turn) return false;
  if (it != sessions_.end() && !live) EraseExpiredLocked(it);
  const bool finished = session.session_state() == ttr::v1::SESSION_STATE_GROUNDED ||
                        session.session_state() == ttr::v1::SESSION_STATE_ABORTED;
  sessions_[robot_id] = Entry{std::move(bytes), session.turn(), now + ttl_, finished};
  return true;
}

absl::StatusOr<bool> InMemorySessionStore::Delete(const std::string& robot_id) {
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  auto it = sessions_.find(robot_id);
  if (it == sessions_.end()) return false;
  const bool live = it->second.expires > now;
  sessions_.erase(it);
  return live;
}

absl::StatusOr<SessionPage> InMemorySessionStore::List(int page_size,
                                                       const std::string& page_token) {
  const absl::Time now = clock_->Now();
  SessionPage page;
  absl::MutexLock lock(&mu_);
  SweepLocked(now);
  // The token is the last robot id of the previous page.
  for (auto it = sessions_.upper_bound(page_token); it != sessions_.end(); ++it) {
    if (it->second.expires <= now) continue;
    if (static_cast<int>(page.sessions.size()) == page_size) {
      page.next_page_token = page.sessions.back().robot_id();
      break;
    }
    ttr::v1::StoredSession s;
    if (s.ParseFromString(it->second.bytes)) page.sessions.push_back(std::move(s));
  }
  return page;
}

}  // namespace session
