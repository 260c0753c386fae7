#include "services/session/store_health.h"

#include <string>
#include <utility>

#include "spdlog/spdlog.h"

namespace session {

StoreHealthWatch::StoreHealthWatch(std::function<absl::Status()> probe,
                                   std::function<void(bool)> set_serving, absl::Duration interval)
    : probe_(std::move(probe)), set_serving_(std::move(set_serving)), interval_(interval) {
  thread_ = std::thread([this] { Run(); });
}

StoreHealthWatch::~StoreHealthWatch() {
  stop_.Notify();
  thread_.join();
}

void StoreHealthWatch::Run() {
  int last = -1;  // Unknown until the first probe.
  do {
    const absl::Status status = probe_();
    const int now = status.ok() ? 1 : 0;
    if (now != last) {
      if (!status.ok()) spdlog::warn("health: NOT_SERVING: {}", std::string(status.message()));
      if (status.ok() && last == 0) spdlog::info("health: the session store answers again: SERVING");
      set_serving_(status.ok());
      last = now;
    }
  } while (!stop_.WaitForNotificationWithTimeout(interval_));
}

std::unique_ptr<StoreHealthWatch> WatchStoreHealth(std::function<absl::Status()> probe,
                                                   std::function<void(bool)> set_serving,
                                                   absl::Duration interval) {
  return std::make_unique<StoreHealthWatch>(std::move(probe), std::move(set_serving), interval);
}

}  // namespace session
