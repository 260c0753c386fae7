// Specification of criteria after a don't-care word (criteria.h). Replies are
// written for these tests.
#include "services/dialogue/criteria.h"

#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

Criterion Of(const std::string& reply) {
  const AnswerContext ctx = StageContext(
      "the cup", {StageCand("a red cup", 80), StageCand("a white cup", 300)}, AnswerKind::kChoice);
  const std::vector<std::string> tokens = Toks(reply);
  return DontCareCriterion(tokens, TagCues(tokens, ctx));
}

TEST(CriteriaTest, APropertyOfTheObject) {
  for (const char* r : {"whichever is full", "whatever one has tea in it", "whichever's cleaner",
                        "whichever one isn't chipped", "whichever my son used",
                        "whichevers warmer"}) {
    EXPECT_EQ(Of(r), Criterion::kProperty) << r;
  }
}

TEST(CriteriaTest, TheRobotsConvenience) {
  for (const char* r : {"whichever you can reach", "whichever is easier", "whatever's handiest",
                        "whichever is clean, they're all clean"}) {
    EXPECT_EQ(Of(r), Criterion::kConvenience) << r;
  }
}

TEST(CriteriaTest, NoCriterion) {
  for (const char* r : {"whichever", "whichever, they both work", "whichever ones, i need one",
                        "whatever works", "the red one"}) {
    EXPECT_EQ(Of(r), Criterion::kNone) << r;
  }
}

}  // namespace
}  // namespace dialogue
