// Specification of the description an answer gives for grounding again.
#include "services/dialogue/rewrite.h"

#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

std::string Rewrite(const std::string& reply) {
  const AnswerContext ctx = StageContext("the cup", {StageCand("a blue cup", 200)}, AnswerKind::kYesNo);
  std::vector<std::string> tokens = Toks(reply);
  CueTags tags = TagCues(tokens, ctx);
  return RewriteDescription(tokens, tags, FindReferences(tokens, tags, ctx), ctx);
}

TEST(RewriteTest, ReplacesOneWithTheArgumentsObject) {
  EXPECT_EQ(Rewrite("no, the green one instead"), "the green cup");
  EXPECT_EQ(Rewrite("nah, the big one please"), "the big cup");
}

TEST(RewriteTest, PutsTheObjectBeforeARelation) {
  EXPECT_EQ(Rewrite("the one next to the sink"), "the cup next to the sink");
  EXPECT_EQ(Rewrite("no, something on the shelf"), "the cup on the shelf");
}

TEST(RewriteTest, KeepsANamedObject) {
  EXPECT_EQ(Rewrite("no, the mug next to the laptop"), "the mug next to the laptop");
  EXPECT_EQ(Rewrite("uh, a bottle, thanks"), "a bottle");
}

}  // namespace
}  // namespace dialogue
