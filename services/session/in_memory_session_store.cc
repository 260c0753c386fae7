#include "services/session/in_memory_session_store.h"

#include "absl/strings/str_cat.h"

namespace session {

InMemorySessionStore::InMemorySessionStore(const SessionStoreOptions& options, common::Clock* clock)
    : ttl_(options.ttl),
      max_sessions_(options.max_sessions),
      max_bytes_(options.max_bytes),
      clock_(clock),
      metrics_(options.metrics) {}

std::map<std::string, InMemorySessionStore::Entry>::iterator
InMemorySessionStore::EraseExpiredLocked(std::map<std::string, Entry>::iterator it) {
  if (!it->second.finished) common::CountConversationEnded(metrics_, "expired");
  return EraseLocked(it);
}

std::map<std::string, InMemorySessionStore::Entry>::iterator InMemorySessionStore::EraseLocked(
    std::map<std::string, Entry>::iterator it) {
  bytes_ -= it->second.bytes;
  return sessions_.erase(it);
}

void InMemorySessionStore::SweepLocked(absl::Time now) {
  if (now - last_sweep_ < absl::Seconds(1)) return;
  last_sweep_ = now;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    it = it->second.expires <= now ? EraseExpiredLocked(it) : std::next(it);
  }
}

absl::StatusOr<std::shared_ptr<const ttr::v1::StoredSession>> InMemorySessionStore::GetShared(
    const std::string& robot_id) {
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  auto it = sessions_.find(robot_id);
  if (it == sessions_.end()) return nullptr;
  if (it->second.expires <= now) {
    EraseExpiredLocked(it);
    return nullptr;
  }
  return it->second.session;
}

absl::StatusOr<std::optional<ttr::v1::StoredSession>> InMemorySessionStore::Get(
    const std::string& robot_id) {
  absl::StatusOr<std::shared_ptr<const ttr::v1::StoredSession>> stored = GetShared(robot_id);
  if (!stored.ok()) return stored.status();
  if (*stored == nullptr) return std::nullopt;
  return **stored;  // Copied outside the lock; the stored one is never changed.
}

absl::StatusOr<bool> InMemorySessionStore::CompareAndSet(const std::string& robot_id,
                                                         int64_t expected_turn,
                                                         ttr::v1::StoredSession session) {
  // Moved in, never changed again: a Get copies it out.
  auto stored = std::make_shared<const ttr::v1::StoredSession>(std::move(session));
  const int64_t bytes = static_cast<int64_t>(stored->ByteSizeLong());
  const absl::Time now = clock_->Now();
  std::shared_ptr<const ttr::v1::StoredSession> previous;  // Freed after the lock is released.
  absl::MutexLock lock(&mu_);
  SweepLocked(now);
  auto it = sessions_.find(robot_id);
  const bool live = it != sessions_.end() && it->second.expires > now;
  const int64_t current = live ? it->second.turn : 0;
  if (current != expected_turn) return false;
  if (it != sessions_.end() && !live) {
    EraseExpiredLocked(it);
    it = sessions_.end();
  }
  const bool finished = stored->session_state() == ttr::v1::SESSION_STATE_GROUNDED ||
                        stored->session_state() == ttr::v1::SESSION_STATE_ABORTED;
  const int64_t replaced = it != sessions_.end() ? it->second.bytes : 0;
  if (it == sessions_.end() && static_cast<int64_t>(sessions_.size()) >= max_sessions_) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "session store: ", sessions_.size(), " live sessions, the limit (--session_max_sessions); "
        "a new robot can start once others end (EndSession) or expire (--session_ttl)"));
  }
  if (bytes_ - replaced + bytes > max_bytes_) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "session store: this session (", bytes, " bytes) would take the live sessions past ",
        max_bytes_, " bytes, the limit (--session_max_store_bytes); send a smaller scene, or wait "
        "until other sessions end or expire"));
  }
  bytes_ += bytes - replaced;
  if (it != sessions_.end()) {
    previous = std::move(it->second.session);
    it->second = Entry{stored, bytes, stored->turn(), now + ttl_, finished};
  } else {
    sessions_.emplace(robot_id, Entry{stored, bytes, stored->turn(), now + ttl_, finished});
  }
  return true;
}

absl::StatusOr<bool> InMemorySessionStore::Delete(const std::string& robot_id) {
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  auto it = sessions_.find(robot_id);
  if (it == sessions_.end()) return false;
  const bool live = it->second.expires > now;
  EraseLocked(it);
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
    page.sessions.push_back(*it->second.session);
  }
  return page;
}

}  // namespace session
