// Specification of the word-form relations (compound parts, comparatives).
#include "lexicon/word_forms.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace lexicon {
namespace {

using ::testing::Contains;
using ::testing::IsEmpty;
using ::testing::Not;

TEST(WordFormsTest, APartOfAClosedCompound) {
  EXPECT_TRUE(IsCompoundPart("flat", "flathead"));
  EXPECT_TRUE(IsCompoundPart("bench", "workbench"));
  EXPECT_TRUE(IsCompoundPart("paper", "paperback"));
  EXPECT_FALSE(IsCompoundPart("cup", "cupboard"));    // Three letters: too short to be sure.
  EXPECT_FALSE(IsCompoundPart("glass", "glasses"));   // A plural, not a compound.
  EXPECT_FALSE(IsCompoundPart("bench", "bench"));
  EXPECT_FALSE(IsCompoundPart("head", "overheads"));  // Neither end.
}

TEST(WordFormsTest, ComparativeAndSuperlativeBases) {
  EXPECT_THAT(ComparativeBases("newer"), Contains("new"));
  EXPECT_THAT(ComparativeBases("biggest"), Contains("big"));
  EXPECT_THAT(ComparativeBases("nicer"), Contains("nice"));
  EXPECT_THAT(ComparativeBases("happiest"), Contains("happy"));
  EXPECT_THAT(ComparativeBases("older"), Contains("old"));
  EXPECT_THAT(ComparativeBases("red"), IsEmpty());
  EXPECT_THAT(ComparativeBases("er"), IsEmpty());
  EXPECT_THAT(ComparativeBases("newer"), Not(Contains("newer")));
}

}  // namespace
}  // namespace lexicon
