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

#include <functional>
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

  // A Stop that never stops, for callers without a deadline.
  static const Stop& Never() {
    static const Stop* never = new Stop();
    return *never;
  }

 private:
  std::function<absl::Status()> check_;
};

}  // namespace common

#endif  // TTR_COMMON_STOP_H_
