// A bounded, thread-safe map from text to a value that drops the least recently
// used entry, one at a time, when full. Values are copied in and out, so keep
// them cheap to copy (or hold a shared_ptr). Capacity 0 keeps nothing.
//
//   common::LruCache<ParsedInstruction> cache(4096);
//   if (std::optional<ParsedInstruction> hit = cache.Get(text)) return *hit;
//   cache.Put(text, parsed);
#ifndef TTR_COMMON_LRU_CACHE_H_
#define TTR_COMMON_LRU_CACHE_H_

#include <cstddef>
#include <list>
#include <optional>
#include <string>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"

namespace common {

template <typename Value>
class LruCache {
 public:
  explicit LruCache(size_t capacity) : capacity_(capacity) {}
  LruCache(const LruCache&) = delete;
  LruCache& operator=(const LruCache&) = delete;

  // A copy of the value of `key` (now the most recently used), or nullopt.
  std::optional<Value> Get(absl::string_view key) {
    absl::MutexLock lock(&mu_);
    auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    lru_.splice(lru_.begin(), lru_, it->second);
    return it->second->second;
  }

  // Sets the value of `key`, dropping the least recently used entry when full.
  void Put(absl::string_view key, Value value) {
    if (capacity_ == 0) return;
    std::optional<Value> dropped;  // Destroyed after the lock is released.
    absl::MutexLock lock(&mu_);
    if (auto it = index_.find(key); it != index_.end()) {
      dropped = std::exchange(it->second->second, std::move(value));
      lru_.splice(lru_.begin(), lru_, it->second);
      return;
    }
    lru_.emplace_front(std::string(key), std::move(value));
    index_.emplace(lru_.front().first, lru_.begin());
    if (lru_.size() > capacity_) {
      index_.erase(lru_.back().first);
      dropped = std::move(lru_.back().second);
      lru_.pop_back();
    }
  }

  // Forgets `key`; no-op when absent.
  void Erase(absl::string_view key) {
    absl::MutexLock lock(&mu_);
    auto it = index_.find(key);
    if (it == index_.end()) return;
    auto entry = it->second;
    index_.erase(it);
    lru_.erase(entry);
  }

  size_t size() {
    absl::MutexLock lock(&mu_);
    return lru_.size();
  }

 private:
  using Entries = std::list<std::pair<std::string, Value>>;  // Most recently used first.
  const size_t capacity_;
  absl::Mutex mu_;
  Entries lru_ ABSL_GUARDED_BY(mu_);
  // Keys view the strings in lru_ (list nodes do not move).
  absl::flat_hash_map<absl::string_view, typename Entries::iterator> index_ ABSL_GUARDED_BY(mu_);
};

}  // namespace common

#endif  // TTR_COMMON_LRU_CACHE_H_
