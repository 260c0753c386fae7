#include "services/session/annotation_cache.h"

namespace session {

AnnotationCache::AnnotationCache(const AnnotationCacheOptions& options, common::Clock* clock)
    : options_(options), clock_(clock) {}

std::shared_ptr<const ttr::v1::AnnotatedPhrase> AnnotationCache::Get(absl::string_view text) {
  if (options_.capacity == 0) return nullptr;
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  auto it = index_.find(text);
  if (it == index_.end()) return nullptr;
  Lru::iterator entry = it->second;
  if (now - entry->added > options_.ttl) {
    index_.erase(it);
    lru_.erase(entry);
    return nullptr;
  }
  lru_.splice(lru_.begin(), lru_, entry);
  return entry->phrase;
}

void AnnotationCache::Put(absl::string_view text, const ttr::v1::AnnotatedPhrase& phrase) {
  if (options_.capacity == 0) return;
  auto copy = std::make_shared<const ttr::v1::AnnotatedPhrase>(phrase);  // Off any arena.
  const absl::Time now = clock_->Now();
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> evicted;  // Freed after the lock.
  absl::MutexLock lock(&mu_);
  if (auto it = index_.find(text); it != index_.end()) {
    it->second->phrase.swap(copy);
    it->second->added = now;
    lru_.splice(lru_.begin(), lru_, it->second);
    evicted = std::move(copy);
    return;
  }
  lru_.push_front(Entry{std::string(text), std::move(copy), now});
  index_.emplace(lru_.front().text, lru_.begin());
  if (lru_.size() > options_.capacity) {
    index_.erase(lru_.back().text);
    evicted = std::move(lru_.back().phrase);
    lru_.pop_back();
  }
}

}  // namespace session
