// session::TurnSeed and NewSessionId with an injected RandomSource.
#include "services/session/session_ids.h"

#include "gtest/gtest.h"

namespace session {
namespace {

class FixedRandom final : public RandomSource {
 public:
  uint64_t Next() override { return next_++; }

 private:
  uint64_t next_ = 0xabcdef;
};

TEST(SessionIdsTest, SessionIdsComeFromTheInjectedSource) {
  FixedRandom random;
  EXPECT_EQ(NewSessionId("r1", random), "r1-0000000000abcdef");
  EXPECT_EQ(NewSessionId("r1", random), "r1-0000000000abcdf0");
}

TEST(SessionIdsTest, TurnSeedIsStableAndDependsOnSessionAndTurn) {
  EXPECT_EQ(TurnSeed("s", 1), TurnSeed("s", 1));
  EXPECT_NE(TurnSeed("s", 1), TurnSeed("s", 2));
  EXPECT_NE(TurnSeed("s", 1), TurnSeed("t", 1));
  EXPECT_EQ(TurnSeed("", 0), 0x47fe0d7eaf8e51e3ull);  // FNV-1a of eight zero bytes.
}

TEST(SessionIdsTest, SystemRandomDrawsDifferentNumbers) {
  SystemRandom random;
  EXPECT_NE(random.Next(), random.Next());
}

}  // namespace
}  // namespace session
