// Stop: how a long loop in library code learns that its caller no longer wants
// the answer (the call's deadline passed, or it was cancelled). Library code
// takes a `const Stop&` and calls Check() every few hundred steps; the gRPC
// adapters build one from the call's context (StopOfCall, grpc_status.h).
// Library code never sees gRPC. Thread-safe when the check function is.
//
//   for (size_t i = 0; i < n; ++i) {
//     if (i % 256 == 0) TTR_RETURN_IF_ERROR(stop.Check());
//     ...
//   }
#ifndef TTR_COMMON_STOP_H_
#define TTR_COMMON_STOP_H_

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <utility>

#include "absl/status/status.h"

namespace common {

class Stop {
 public:
  // Never stops.
  Stop() = default;
  // `check` returns OK to go on, else the status to stop with (DEADLINE_EXCEEDED,
  // CANCELLED).
  explicit Stop(std::function<absl::Status()> check) : check_(std::move(check)) {}

  absl::Status Check() const { return check_ ? check_() : absl::OkStatus(); }

  // A Stop for a direct in-process call (ttr-stack): CANCELLED once *cancelled
  // (not owned, may be null; must outlive the Stop) is true, DEADLINE_EXCEEDED
  // once `deadline` passed, with StopOfCall's messages (grpc_status.h).
  static Stop Until(std::chrono::system_clock::time_point deadline,
                    const std::atomic<bool>* cancelled, std::string what) {
    return Stop([deadline, cancelled, what = std::move(what)]() -> absl::Status {
      if (cancelled != nullptr && cancelled->load(std::memory_order_relaxed)) {
        return absl::CancelledError(what + ": cancelled by the caller");
      }
      if (std::chrono::system_clock::now() > deadline) {
        return absl::DeadlineExceededError(what + ": the caller's deadline passed");
      }
      return absl::OkStatus();
    });
  }

  // A Stop that never stops, for callers without a deadline.
  static const Stop& Never() {
    static const Stop* never = new Stop();
    return *never;
  }

 private:
  std::function<absl::Status()> check_;
};

// How a service's handler ends a unary call, the same for an RPC and a direct
// in-process call: called once with the status the call ends with, on the
// calling thread when the handler ran inline, else on the thread that ran it.
using UnaryDone = std::function<void(absl::Status)>;

}  // namespace common

#endif  // TTR_COMMON_STOP_H_
