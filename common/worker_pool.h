// A fixed set of threads running queued tasks, so blocking or heavy work (the
// session's turns with their downstream calls and Redis I/O, language's large
// Annotate batches) never runs on gRPC's callback threads. The queue is bounded:
// Submit refuses work when it is full, and the caller answers RESOURCE_EXHAUSTED.
// Thread-safe.
#ifndef TTR_COMMON_WORKER_POOL_H_
#define TTR_COMMON_WORKER_POOL_H_

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "absl/synchronization/mutex.h"
#include "common/stop.h"

namespace common {

class WorkerPool {
 public:
  // Starts `threads` (>= 1) workers; at most `max_queued` tasks wait. `nice` > 0
  // lowers the workers' scheduling priority by that much (Linux per-thread nice),
  // for pools of large work that must not crowd out small calls.
  WorkerPool(int threads, int max_queued, int nice = 0);
  // Runs the tasks already queued, then joins the workers.
  ~WorkerPool();

  // Queues `task`; false (task dropped) when the queue is full.
  bool Submit(std::function<void()> task);
  // Tasks waiting for a thread now.
  int queued();

 private:
  void Run();

  const size_t max_queued_;
  absl::Mutex mu_;
  std::deque<std::function<void()>> queue_ ABSL_GUARDED_BY(mu_);
  bool stopping_ ABSL_GUARDED_BY(mu_) = false;
  std::vector<std::thread> threads_;
};

// At most `limit` holders at once; TryAcquire never blocks (the caller answers
// RESOURCE_EXHAUSTED instead of queueing). Thread-safe.
class ConcurrencyLimit {
 public:
  explicit ConcurrencyLimit(int limit) : limit_(limit < 1 ? 1 : limit) {}
  // True (and one slot taken) when fewer than limit() are held.
  bool TryAcquire() {
    int used = in_use_.load();
    while (used < limit_) {
      if (in_use_.compare_exchange_weak(used, used + 1)) return true;
    }
    return false;
  }
  // REQUIRES: a slot taken by TryAcquire.
  void Release() { in_use_.fetch_sub(1); }
  int limit() const { return limit_; }
  int in_use() const { return in_use_.load(); }

 private:
  const int limit_;
  std::atomic<int> in_use_{0};
};

}  // namespace common

namespace common {

// Runs fn(0) ... fn(n - 1), each once, and returns when all have run: the
// calling thread and whichever of `pool`'s workers are free take the next index
// until none is left (up to `helpers` workers are asked). Never waits for a
// queued helper: if the pool is busy, the caller runs every index itself. fn
// must be safe to call from several threads at once.
void RunShared(WorkerPool& pool, int n, int helpers, const std::function<void(int)>& fn);

// A handler's large work: runs `work` on `pool` and ends the call with its
// status through `done`; when the queue is full, ends it at once with
// `busy()` (RESOURCE_EXHAUSTED naming the limit).
inline void RunOnPool(WorkerPool& pool, std::function<absl::Status()> work, UnaryDone done,
                      const std::function<absl::Status()>& busy) {
  // Shared so that `done` survives a refused Submit (the task is dropped then).
  auto shared_done = std::make_shared<UnaryDone>(std::move(done));
  if (!pool.Submit([work = std::move(work), shared_done] { (*shared_done)(work()); })) {
    (*shared_done)(busy());
  }
}

}  // namespace common

#endif  // TTR_COMMON_WORKER_POOL_H_
