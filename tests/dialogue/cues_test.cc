// Specification of the cue lists' loader: the compiled-in lists parse, phrases
// are tokenised as replies are, and a bad line is reported with file:line.
#include "services/dialogue/cues.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace dialogue {
namespace {

using ::testing::HasSubstr;

TEST(CuesTest, BuiltinListsParse) {
  const CueLexicon& cues = CueLexicon::Get();
  EXPECT_GT(cues.phrases().size(), 200u);
  EXPECT_TRUE(cues.IsFiller("um"));
  EXPECT_EQ(cues.OrdinalOf("2nd"), 1);
  EXPECT_EQ(cues.OrdinalOf("last"), -2);
  EXPECT_EQ(cues.NumberOf("3"), 2);
  EXPECT_EQ(cues.NumberOf("one"), -1);
  Position p;
  ASSERT_TRUE(cues.PositionOf("leftmost", &p));
  EXPECT_EQ(p, Position::kLeft);
  ASSERT_TRUE(cues.SizeOf("tiny", &p));
  EXPECT_EQ(p, Position::kSmallest);
  ASSERT_NE(cues.RelationOf("beside"), nullptr);
  EXPECT_EQ(cues.RelationOf("beside")->relation, Relation::kNextTo);
  ASSERT_NE(cues.RelationOf("left"), nullptr);
  EXPECT_TRUE(cues.RelationOf("left")->needs_of);
  EXPECT_FALSE(cues.RelationOf("in")->relation.has_value());
}

TEST(CuesTest, PhrasesAreTokenisedLikeReplies) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::vector<int>* starting = cues.PhrasesStartingWith("do");
  ASSERT_NE(starting, nullptr);
  bool found = false;
  for (int i : *starting) {
    found |= cues.phrases()[i].words == std::vector<std::string>{"do", "n't", "bother"};
  }
  EXPECT_TRUE(found);
}

TEST(CuesTest, ABadLineNamesTheFileAndLine) {
  auto parsed = CueLexicon::Parse({{"ordinals.tsv", "# comment\nfirst\t0\nsecond\tx\n"}});
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(parsed.status().message(), HasSubstr("ordinals.tsv:3"));
  parsed = CueLexicon::Parse({{"relations.tsv", "next\tsideways\n"}});
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(parsed.status().message(), HasSubstr("relations.tsv:1: unknown relation"));
  parsed = CueLexicon::Parse({{"mystery.tsv", "a\tb\n"}});
  EXPECT_FALSE(parsed.ok());
}

}  // namespace
}  // namespace dialogue
