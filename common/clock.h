// Time source injected into anything that expires or timestamps state, so tests
// can advance time by hand (tests/common/fake_clock.h). Implementations must be
// thread-safe.
#ifndef TTR_COMMON_CLOCK_H_
#define TTR_COMMON_CLOCK_H_

#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace common {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual absl::Time Now() const = 0;
};

// Wall-clock time. Thread-safe.
class RealClock final : public Clock {
 public:
  absl::Time Now() const override { return absl::Now(); }
  // A process-wide instance; never destroyed.
  static Clock* Get() {
    static RealClock* clock = new RealClock();
    return clock;
  }
};

}  // namespace common

#endif  // TTR_COMMON_CLOCK_H_
