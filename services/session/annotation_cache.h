// Annotations (tokens, classes, heads; no class vectors: grounding computes
// them) that the language service returned, kept by text so a robot that sees
// the same scene again does not ship its captions to
// the language service and back on every turn. Bounded (least recently used
// out first, one at a time, so a full cache never stalls a turn) and aged out
// after a TTL, so a redeployed language model is picked up within it. A text is
// kept the second time it is put, not the first (a "doorkeeper" of hashes of
// texts seen once), so captions seen only once cost no copy.
// Thread-safe.
//
//   AnnotationCache cache({.capacity = 8192, .ttl = absl::Minutes(10)}, clock);
//   if (auto hit = cache.Get("a red cup")) ...;   // shared, immutable
//   cache.Put("a red cup", annotated_phrase);
#ifndef TTR_SERVICES_SESSION_ANNOTATION_CACHE_H_
#define TTR_SERVICES_SESSION_ANNOTATION_CACHE_H_

#include <memory>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "common/lru_cache.h"
#include "ttr/v1/common.pb.h"

namespace session {

struct AnnotationCacheOptions {
  size_t capacity = 8192;                 // Phrases kept; 0 turns the cache off.
  absl::Duration ttl = absl::Minutes(10);  // Age after which an entry is a miss.
};

class AnnotationCache {
 public:
  // `clock` (not owned) must outlive the cache.
  AnnotationCache(const AnnotationCacheOptions& options, common::Clock* clock);

  // The annotation of `text`, or nullptr when absent, expired or the cache is off.
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> Get(absl::string_view text);
  // Keeps a copy of `phrase` as the annotation of `text` if `text` was put before
  // (since the doorkeeper last filled up).
  void Put(absl::string_view text, const ttr::v1::AnnotatedPhrase& phrase);

 private:
  struct Entry {
    std::shared_ptr<const ttr::v1::AnnotatedPhrase> phrase;
    absl::Time added;
  };
  const AnnotationCacheOptions options_;
  common::Clock* const clock_;
  common::LruCache<Entry> entries_;
  absl::Mutex doorkeeper_mu_;
  absl::flat_hash_set<size_t> seen_once_ ABSL_GUARDED_BY(doorkeeper_mu_);  // Hashes of texts.
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_ANNOTATION_CACHE_H_
