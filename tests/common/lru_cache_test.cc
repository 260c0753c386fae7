// common::LruCache: hits, least-recently-used eviction one entry at a time,
// replacement in place, erase, capacity 0.
#include "common/lru_cache.h"

#include <string>

#include <gtest/gtest.h>

namespace {

TEST(LruCacheTest, EvictsTheLeastRecentlyUsedEntry) {
  common::LruCache<int> cache(2);
  EXPECT_FALSE(cache.Get("a").has_value());
  cache.Put("a", 1);
  cache.Put("b", 2);
  EXPECT_EQ(cache.Get("a"), 1);  // "a" is now the most recently used.
  cache.Put("c", 3);             // Drops "b".
  EXPECT_FALSE(cache.Get("b").has_value());
  EXPECT_EQ(cache.Get("a"), 1);
  EXPECT_EQ(cache.Get("c"), 3);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(LruCacheTest, PutReplacesAndEraseForgets) {
  common::LruCache<std::string> cache(4);
  cache.Put("cup", "tasse");
  cache.Put("cup", "Tasse");
  EXPECT_EQ(cache.Get("cup"), "Tasse");
  EXPECT_EQ(cache.size(), 1u);
  cache.Erase("cup");
  cache.Erase("never there");
  EXPECT_FALSE(cache.Get("cup").has_value());
}

TEST(LruCacheTest, CapacityZeroKeepsNothing) {
  common::LruCache<int> cache(0);
  cache.Put("a", 1);
  EXPECT_FALSE(cache.Get("a").has_value());
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
