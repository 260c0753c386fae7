// StoreHealthWatch: health follows the store's answers, once per change.
#include "services/session/store_health.h"

#include <vector>

#include "absl/synchronization/mutex.h"
#include "gtest/gtest.h"

namespace session {
namespace {

// A store probe scripted by the test, and the serving states the watch set.
class Script {
 public:
  absl::Status Probe() {
    absl::MutexLock lock(&mu_);
    ++probes_;
    return up_ ? absl::OkStatus() : absl::UnavailableError("session store: redis: down");
  }
  void Set(bool serving) {
    absl::MutexLock lock(&mu_);
    states_.push_back(serving);
  }
  void SetUp(bool up) {
    absl::MutexLock lock(&mu_);
    up_ = up;
  }
  // Waits until `n` states were set (at most 5 s) and returns them.
  std::vector<bool> AwaitStates(size_t n) {
    const absl::Time deadline = absl::Now() + absl::Seconds(5);
    while (absl::Now() < deadline) {
      {
        absl::MutexLock lock(&mu_);
        if (states_.size() >= n) return states_;
      }
      absl::SleepFor(absl::Milliseconds(5));
    }
    absl::MutexLock lock(&mu_);
    return states_;
  }

 private:
  absl::Mutex mu_;
  bool up_ = true;
  int probes_ = 0;
  std::vector<bool> states_;
};

TEST(StoreHealthTest, ServingFollowsTheStoreDownAndBackOncePerChange) {
  Script script;
  {
    auto watch = WatchStoreHealth([&] { return script.Probe(); },
                                  [&](bool ok) { script.Set(ok); }, absl::Milliseconds(10));
    EXPECT_EQ(script.AwaitStates(1), std::vector<bool>({true}));
    script.SetUp(false);
    EXPECT_EQ(script.AwaitStates(2), std::vector<bool>({true, false}));
    absl::SleepFor(absl::Milliseconds(60));  // Several probes, still down: no repeat.
    script.SetUp(true);
    EXPECT_EQ(script.AwaitStates(3), std::vector<bool>({true, false, true}));
  }  // The watch stops and joins.
}

}  // namespace
}  // namespace session
