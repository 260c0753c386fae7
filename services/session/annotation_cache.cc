#include "services/session/annotation_cache.h"

#include "absl/hash/hash.h"

namespace session {

AnnotationCache::AnnotationCache(const AnnotationCacheOptions& options, common::Clock* clock)
    : options_(options), clock_(clock), entries_(options.capacity) {}

std::shared_ptr<const ttr::v1::AnnotatedPhrase> AnnotationCache::Get(absl::string_view text) {
  if (options_.capacity == 0) return nullptr;
  std::optional<Entry> entry = entries_.Get(text);
  if (!entry) return nullptr;
  if (clock_->Now() - entry->added > options_.ttl) {
    entries_.Erase(text);
    return nullptr;
  }
  return std::move(entry->phrase);
}

void AnnotationCache::Put(absl::string_view text, const ttr::v1::AnnotatedPhrase& phrase) {
  if (options_.capacity == 0) return;
  {
    const size_t hash = absl::HashOf(text);
    absl::MutexLock lock(&doorkeeper_mu_);
    if (seen_once_.insert(hash).second) {  // First sighting: remember it, keep nothing.
      if (seen_once_.size() > 4 * options_.capacity) seen_once_.clear();
      return;
    }
  }
  // A copy off the turn's arena, shared by the turns that hit it.
  entries_.Put(text, Entry{std::make_shared<const ttr::v1::AnnotatedPhrase>(phrase), clock_->Now()});
}

}  // namespace session
