#include "services/session/session_ids.h"

#include <cstdio>
#include <random>

#include "absl/strings/str_cat.h"

namespace session {

SystemRandom::SystemRandom() {
  std::random_device device;
  state_ = (static_cast<uint64_t>(device()) << 32) ^ device();
}

uint64_t SystemRandom::Next() {
  absl::MutexLock lock(&mu_);
  // splitmix64: a full-period sequence with well-mixed outputs.
  uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

RandomSource* SystemRandom::Get() {
  static SystemRandom* random = new SystemRandom();
  return random;
}

uint64_t TurnSeed(const std::string& session_id, int64_t turn) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit.
  auto mix = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (char c : session_id) mix(static_cast<unsigned char>(c));
  for (int i = 0; i < 8; ++i) {
    mix(static_cast<unsigned char>((static_cast<uint64_t>(turn) >> (8 * i)) & 0xff));
  }
  return h;
}

std::string NewSessionId(const std::string& robot_id, RandomSource& random) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(random.Next()));
  return absl::StrCat(robot_id, "-", hex);
}

}  // namespace session
