// session::AnnotationCache: admission on the second put, hits, least-recently-used
// eviction, TTL, off at 0.
#include "services/session/annotation_cache.h"

#include <gtest/gtest.h>

#include "tests/common/fake_clock.h"

namespace {

using testing_util::FakeClock;

ttr::v1::AnnotatedPhrase Phrase(const std::string& text) {
  ttr::v1::AnnotatedPhrase p;
  p.set_text(text);
  p.set_object_head(text.substr(text.rfind(' ') + 1));
  return p;
}

// A text is kept the second time it is put.
void Keep(session::AnnotationCache& cache, const std::string& text, const std::string& as) {
  cache.Put(text, Phrase(as));
  cache.Put(text, Phrase(as));
}

TEST(AnnotationCacheTest, AFirstPutIsOnlyRemembered) {
  FakeClock clock;
  session::AnnotationCache cache({/*capacity=*/8, absl::Minutes(10)}, &clock);
  cache.Put("a red cup", Phrase("a red cup"));
  EXPECT_EQ(cache.Get("a red cup"), nullptr);
  cache.Put("a red cup", Phrase("a red cup"));
  ASSERT_NE(cache.Get("a red cup"), nullptr);
}

TEST(AnnotationCacheTest, ReturnsWhatWasPutAndEvictsTheLeastRecentlyUsed) {
  FakeClock clock;
  session::AnnotationCache cache({/*capacity=*/2, absl::Minutes(10)}, &clock);
  EXPECT_EQ(cache.Get("a red cup"), nullptr);
  Keep(cache, "a red cup", "a red cup");
  Keep(cache, "a blue mug", "a blue mug");
  ASSERT_NE(cache.Get("a red cup"), nullptr);  // Now the most recently used.
  Keep(cache, "a lamp", "a lamp");             // Evicts "a blue mug".
  EXPECT_EQ(cache.Get("a blue mug"), nullptr);
  ASSERT_NE(cache.Get("a red cup"), nullptr);
  EXPECT_EQ(cache.Get("a red cup")->object_head(), "cup");
  EXPECT_EQ(cache.Get("a lamp")->object_head(), "lamp");
  cache.Put("a lamp", Phrase("a big lamp"));  // Kept already: replaced in place.
  EXPECT_EQ(cache.Get("a lamp")->text(), "a big lamp");
}

TEST(AnnotationCacheTest, EntriesExpireAfterTheTtl) {
  FakeClock clock;
  session::AnnotationCache cache({/*capacity=*/8, absl::Minutes(10)}, &clock);
  Keep(cache, "a red cup", "a red cup");
  clock.Advance(absl::Minutes(10));
  EXPECT_NE(cache.Get("a red cup"), nullptr);  // At the TTL: still fresh.
  clock.Advance(absl::Seconds(1));
  EXPECT_EQ(cache.Get("a red cup"), nullptr);
}

TEST(AnnotationCacheTest, CapacityZeroKeepsNothing) {
  FakeClock clock;
  session::AnnotationCache cache({/*capacity=*/0, absl::Minutes(10)}, &clock);
  Keep(cache, "a red cup", "a red cup");
  EXPECT_EQ(cache.Get("a red cup"), nullptr);
}

}  // namespace
