// Ids and hashes of sessions: the phrasing seed of a turn, the shard of a
// robot's in-process lock, and new session ids drawn from an injected source of
// randomness (so tests can fix them). Thread-safe.
//
//   SystemRandom random;
//   std::string id = NewSessionId("r1", random);  // "r1-" + 16 hex digits
#ifndef TTR_SERVICES_SESSION_SESSION_IDS_H_
#define TTR_SERVICES_SESSION_SESSION_IDS_H_

#include <cstdint>
#include <string>

#include "absl/synchronization/mutex.h"

namespace session {

// Random 64-bit numbers. Implementations must be thread-safe.
class RandomSource {
 public:
  virtual ~RandomSource() = default;
  virtual uint64_t Next() = 0;
};

// Seeded once from std::random_device; thread-safe.
class SystemRandom final : public RandomSource {
 public:
  SystemRandom();
  uint64_t Next() override;
  // A process-wide instance; never destroyed.
  static RandomSource* Get();

 private:
  absl::Mutex mu_;
  uint64_t state_ ABSL_GUARDED_BY(mu_);
};

// The phrasing seed of a turn: a stable hash (FNV-1a) of the session id and the
// turn number, so every server renders the same question for the same turn.
uint64_t TurnSeed(const std::string& session_id, int64_t turn);

// "<robot_id>-<16 hex digits>" from one draw of `random`.
std::string NewSessionId(const std::string& robot_id, RandomSource& random);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SESSION_IDS_H_
