#include "services/session/annotation_cache.h"

namespace session {

AnnotationCache::AnnotationCache(const AnnotationCacheOptions& options, common::Clock* clock)
    : options_(options), clock_(clock) {}

std::shared_ptr<const ttr::v1::AnnotatedPhrase> AnnotationCache::Get(absl::string_view text) {
  if (options_.capacity == 0) return nullptr;
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  auto it = entries_.find(text);
  if (it == entries_.end()) return nullptr;
  if (now - it->second.added > options_.ttl) {
    entries_.erase(it);
    return nullptr;
  }
  return it->second.phrase;
}

void AnnotationCache::Put(absl::string_view text, const ttr::v1::AnnotatedPhrase& phrase) {
  if (options_.capacity == 0) return;
  auto copy = std::make_shared<const ttr::v1::AnnotatedPhrase>(phrase);  // Off any arena.
  const absl::Time now = clock_->Now();
  absl::MutexLock lock(&mu_);
  if (entries_.size() >= options_.capacity && !entries_.contains(text)) entries_.clear();
  entries_[std::string(text)] = Entry{std::move(copy), now};
}

}  // namespace session
