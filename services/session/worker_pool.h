// A fixed set of threads running queued tasks, so blocking turn work (downstream
// calls through in-process channels, Redis I/O) never runs on gRPC's callback
// threads. The queue is bounded: Submit refuses work when it is full, and the
// caller answers RESOURCE_EXHAUSTED. Thread-safe.
#ifndef TTR_SERVICES_SESSION_WORKER_POOL_H_
#define TTR_SERVICES_SESSION_WORKER_POOL_H_

#include <deque>
#include <functional>
#include <thread>
#include <vector>

#include "absl/synchronization/mutex.h"

namespace session {

class WorkerPool {
 public:
  // Starts `threads` (>= 1) workers; at most `max_queued` tasks wait.
  WorkerPool(int threads, int max_queued);
  // Runs the tasks already queued, then joins the workers.
  ~WorkerPool();

  // Queues `task`; false (task dropped) when the queue is full.
  bool Submit(std::function<void()> task);

 private:
  void Run();

  const size_t max_queued_;
  absl::Mutex mu_;
  std::deque<std::function<void()>> queue_ ABSL_GUARDED_BY(mu_);
  bool stopping_ ABSL_GUARDED_BY(mu_) = false;
  std::vector<std::thread> threads_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_WORKER_POOL_H_
