// common/worker_pool: RunShared runs every index exactly once and returns only
// when all have run, whether the pool's threads help, are all busy, or refuse
// (full queue); it never waits for a helper that has not started.
#include "common/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "absl/synchronization/notification.h"

namespace {

std::vector<int> RunCounts(common::WorkerPool& pool, int n, int helpers) {
  std::vector<std::atomic<int>> ran(static_cast<size_t>(n));
  common::RunShared(pool, n, helpers, [&](int i) { ran[static_cast<size_t>(i)].fetch_add(1); });
  std::vector<int> out;
  for (auto& r : ran) out.push_back(r.load());
  return out;
}

TEST(RunSharedTest, RunsEveryIndexOnceWithFreeHelpers) {
  common::WorkerPool pool(3, 16);
  for (int n : {0, 1, 2, 7, 100}) {
    EXPECT_EQ(RunCounts(pool, n, 3), std::vector<int>(static_cast<size_t>(n), 1)) << n;
  }
}

TEST(RunSharedTest, RunsEverythingItselfWhenThePoolIsBusyOrFull) {
  common::WorkerPool pool(1, 1);
  absl::Notification release;
  absl::Notification started;
  ASSERT_TRUE(pool.Submit([&] {
    started.Notify();
    release.WaitForNotification();
  }));
  started.WaitForNotification();
  // The only thread is blocked: one helper queues (and will find nothing), the
  // next is refused; the caller does all 50 and returns without waiting.
  EXPECT_EQ(RunCounts(pool, 50, 2), std::vector<int>(50, 1));
  release.Notify();
}

TEST(RunSharedTest, HelpersShareTheWork) {
  common::WorkerPool pool(2, 16);
  const auto caller = std::this_thread::get_id();
  absl::Notification helped;
  std::atomic<bool> notified{false};
  std::atomic<int> done{0};
  common::RunShared(pool, 64, 2, [&](int) {
    if (std::this_thread::get_id() != caller) {
      if (!notified.exchange(true)) helped.Notify();
    } else {
      // The caller waits for a helper to take an index (bounded, so a pool that
      // never helps fails the expectation below instead of hanging).
      helped.WaitForNotificationWithTimeout(absl::Seconds(10));
    }
    done.fetch_add(1);
  });
  EXPECT_EQ(done.load(), 64);
  EXPECT_TRUE(helped.HasBeenNotified());
}

}  // namespace
