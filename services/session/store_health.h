// Health that follows the session store: a thread asks `probe` every
// `interval` and calls `set_serving` when the answer changes (and once at the
// start), so a load balancer stops sending turns while Redis is down and
// sends them again when it is back. Thread-safe; stops on destruction.
//   auto watch = session::WatchStoreHealth(
//       [&] { return service->StoreHealth(); },
//       [&](bool ok) { server->SetServing("ttr.v1.SessionService", ok); }, absl::Seconds(1));
#ifndef TTR_SERVICES_SESSION_STORE_HEALTH_H_
#define TTR_SERVICES_SESSION_STORE_HEALTH_H_

#include <functional>
#include <memory>
#include <thread>

#include "absl/status/status.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"

namespace session {

class StoreHealthWatch {
 public:
  StoreHealthWatch(std::function<absl::Status()> probe, std::function<void(bool)> set_serving,
                   absl::Duration interval);
  ~StoreHealthWatch();
  StoreHealthWatch(const StoreHealthWatch&) = delete;
  StoreHealthWatch& operator=(const StoreHealthWatch&) = delete;

 private:
  void Run();

  std::function<absl::Status()> probe_;
  std::function<void(bool)> set_serving_;
  absl::Duration interval_;
  absl::Notification stop_;
  std::thread thread_;
};

std::unique_ptr<StoreHealthWatch> WatchStoreHealth(std::function<absl::Status()> probe,
                                                   std::function<void(bool)> set_serving,
                                                   absl::Duration interval);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_STORE_HEALTH_H_
