#include "common/worker_pool.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace common {

WorkerPool::WorkerPool(int threads, int max_queued, int nice)
    : max_queued_(static_cast<size_t>(std::max(1, max_queued))) {
  for (int i = 0; i < std::max(1, threads); ++i) {
    threads_.emplace_back([this, nice] {
      if (nice > 0) {  // Best effort: a failure leaves the thread at its priority.
        const id_t tid = static_cast<id_t>(syscall(SYS_gettid));
        errno = 0;
        const int now = getpriority(PRIO_PROCESS, tid);
        if (errno == 0) setpriority(PRIO_PROCESS, tid, std::min(19, now + nice));
      }
      Run();
    });
  }
}

WorkerPool::~WorkerPool() {
  {
    absl::MutexLock lock(&mu_);
    stopping_ = true;
  }
  for (std::thread& t : threads_) t.join();
}

bool WorkerPool::Submit(std::function<void()> task) {
  absl::MutexLock lock(&mu_);
  if (queue_.size() >= max_queued_) return false;
  queue_.push_back(std::move(task));
  return true;
}

int WorkerPool::queued() {
  absl::MutexLock lock(&mu_);
  return static_cast<int>(queue_.size());
}

namespace {

// What the caller of RunShared and its helpers share; a helper may start after
// the caller returned, then it finds nothing left and only touches this.
struct SharedRun {
  std::atomic<int> next{0};
  int n = 0;
  const std::function<void(int)>* fn = nullptr;  // Valid while finished < n.
  absl::Mutex mu;
  int finished ABSL_GUARDED_BY(mu) = 0;

  void Work() {
    int ran = 0;
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      (*fn)(i);
      ++ran;
    }
    if (ran > 0) {
      absl::MutexLock lock(&mu);
      finished += ran;
    }
  }
};

}  // namespace

void RunShared(WorkerPool& pool, int n, int helpers, const std::function<void(int)>& fn) {
  if (n <= 0) return;
  auto run = std::make_shared<SharedRun>();
  run->n = n;
  run->fn = &fn;
  for (int h = 0; h < std::min(helpers, n - 1); ++h) {
    if (!pool.Submit([run] { run->Work(); })) break;
  }
  run->Work();
  absl::MutexLock lock(&run->mu);
  run->mu.Await(absl::Condition(
      +[](SharedRun* r) ABSL_NO_THREAD_SAFETY_ANALYSIS { return r->finished == r->n; },
      run.get()));
}

void WorkerPool::Run() {
  while (true) {
    std::function<void()> task;
    {
      absl::MutexLock lock(&mu_);
      mu_.Await(absl::Condition(
          +[](WorkerPool* p) ABSL_NO_THREAD_SAFETY_ANALYSIS { return p->stopping_ || !p->queue_.empty(); },
          this));
      if (queue_.empty()) return;  // Stopping and drained.
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task();
  }
}

}  // namespace common
