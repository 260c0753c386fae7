// The in-memory session store: compare-and-set on the turn number, TTL by an
// injected clock, paging; and the store factory.
#include "services/session/in_memory_session_store.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/fake_clock.h"

namespace session {
namespace {

using ::testing::HasSubstr;

ttr::v1::StoredSession Session(const std::string& robot, int64_t turn) {
  ttr::v1::StoredSession s;
  s.set_robot_id(robot);
  s.set_session_id(robot + "-x");
  s.set_turn(turn);
  return s;
}

TEST(InMemorySessionStoreTest, CompareAndSetWritesOnlyOnTheExpectedTurn) {
  testing_util::FakeClock clock;
  InMemorySessionStore store(SessionStoreOptions{}, &clock);
  EXPECT_FALSE(*store.CompareAndSet("r1", 1, Session("r1", 2)));  // Nothing stored yet.
  EXPECT_TRUE(*store.CompareAndSet("r1", 0, Session("r1", 1)));
  EXPECT_FALSE(*store.CompareAndSet("r1", 0, Session("r1", 1)));  // Lost the race.
  EXPECT_TRUE(*store.CompareAndSet("r1", 1, Session("r1", 2)));
  auto got = store.Get("r1");
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_EQ((*got)->turn(), 2);
}

TEST(InMemorySessionStoreTest, ExpiresExactlyAtTheTtl) {
  testing_util::FakeClock clock;
  SessionStoreOptions options;
  options.ttl = absl::Seconds(10);
  InMemorySessionStore store(options, &clock);
  ASSERT_TRUE(*store.CompareAndSet("r1", 0, Session("r1", 1)));
  clock.Advance(absl::Seconds(10) - absl::Milliseconds(1));
  EXPECT_TRUE(store.Get("r1")->has_value());
  clock.Advance(absl::Milliseconds(1));
  EXPECT_FALSE(store.Get("r1")->has_value());
  // An expired session counts as absent for compare-and-set.
  EXPECT_TRUE(*store.CompareAndSet("r1", 0, Session("r1", 1)));
}

TEST(InMemorySessionStoreTest, EveryWriteRestartsTheTtl) {
  testing_util::FakeClock clock;
  SessionStoreOptions options;
  options.ttl = absl::Seconds(10);
  InMemorySessionStore store(options, &clock);
  ASSERT_TRUE(*store.CompareAndSet("r1", 0, Session("r1", 1)));
  clock.Advance(absl::Seconds(8));
  ASSERT_TRUE(*store.CompareAndSet("r1", 1, Session("r1", 2)));
  clock.Advance(absl::Seconds(8));
  EXPECT_TRUE(store.Get("r1")->has_value());
}

// GetShared hands out the stored message itself (no copy), which a later write
// replaces and never changes; absent and expired sessions are nullptr.
TEST(InMemorySessionStoreTest, GetSharedLendsTheStoredSessionUnchanged) {
  testing_util::FakeClock clock;
  SessionStoreOptions options;
  options.ttl = absl::Seconds(10);
  InMemorySessionStore store(options, &clock);
  EXPECT_EQ(*store.GetShared("r1"), nullptr);
  ASSERT_TRUE(*store.CompareAndSet("r1", 0, Session("r1", 1)));
  std::shared_ptr<const ttr::v1::StoredSession> first = *store.GetShared("r1");
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(*store.GetShared("r1"), first);  // The same message, not a copy.
  EXPECT_EQ(first->turn(), 1);
  ASSERT_TRUE(*store.CompareAndSet("r1", 1, Session("r1", 2)));
  EXPECT_EQ(first->turn(), 1);  // The lent one is unchanged by the write.
  EXPECT_EQ((*store.GetShared("r1"))->turn(), 2);
  clock.Advance(absl::Seconds(10));
  EXPECT_EQ(*store.GetShared("r1"), nullptr);
}

TEST(InMemorySessionStoreTest, DeleteAndListPages) {
  testing_util::FakeClock clock;
  InMemorySessionStore store(SessionStoreOptions{}, &clock);
  for (const char* r : {"c", "a", "b"}) ASSERT_TRUE(*store.CompareAndSet(r, 0, Session(r, 1)));
  auto page = store.List(2, "");
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->sessions.size(), 2u);
  EXPECT_EQ(page->sessions[0].robot_id(), "a");
  EXPECT_EQ(page->next_page_token, "b");
  auto last = store.List(2, page->next_page_token);
  ASSERT_EQ(last->sessions.size(), 1u);
  EXPECT_EQ(last->sessions[0].robot_id(), "c");
  EXPECT_EQ(last->next_page_token, "");
  EXPECT_TRUE(*store.Delete("a"));
  EXPECT_FALSE(*store.Delete("a"));
  EXPECT_EQ(store.List(10, "")->sessions.size(), 2u);
}

TEST(SessionStoreFactoryTest, RejectsUnknownBackendsAndBadOptions) {
  testing_util::FakeClock clock;
  SessionStoreOptions options;
  options.backend = "postgres";
  auto store = NewSessionStore(options, &clock);
  EXPECT_EQ(store.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(store.status().message(), HasSubstr("session_store"));
  options.backend = "redis";
  options.redis_address = "no-port";
  EXPECT_THAT(NewSessionStore(options, &clock).status().message(), HasSubstr("session_redis_address"));
  options.backend = "memory";
  options.ttl = absl::ZeroDuration();
  EXPECT_THAT(NewSessionStore(options, &clock).status().message(), HasSubstr("session_ttl"));
}

}  // namespace
}  // namespace session
