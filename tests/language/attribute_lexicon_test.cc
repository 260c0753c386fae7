#include "services/language/attribute_lexicon.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace language {
namespace {

using common::AttributeKind;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(AttributeLexiconTest, KnowsTheSixKinds) {
  EXPECT_EQ(AttributeKindOf("red"), AttributeKind::kColour);
  EXPECT_EQ(AttributeKindOf("plastic"), AttributeKind::kMaterial);
  EXPECT_EQ(AttributeKindOf("small"), AttributeKind::kSize);
  EXPECT_EQ(AttributeKindOf("striped"), AttributeKind::kPattern);
  EXPECT_EQ(AttributeKindOf("round"), AttributeKind::kShape);
  EXPECT_EQ(AttributeKindOf("empty"), AttributeKind::kState);
  EXPECT_EQ(AttributeKindOf("table"), AttributeKind::kUnspecified);
}

TEST(AttributeLexiconTest, MultiWordAttributesTakeTheColourKind) {
  EXPECT_EQ(AttributeKindOf("red and white"), AttributeKind::kColour);
  EXPECT_EQ(AttributeKindOf("light blue"), AttributeKind::kColour);
  EXPECT_EQ(AttributeKindOf("black-and-white"), AttributeKind::kColour);
}

TEST(AttributeLexiconTest, NormalisesColourSpellings) {
  EXPECT_EQ(NormalizeColour("grey"), "gray");
  EXPECT_EQ(NormalizeColour("gray"), "gray");
  EXPECT_EQ(NormalizeColour("golden"), "gold");
  EXPECT_EQ(NormalizeColour("plastic"), "plastic");
}

TEST(AttributeLexiconTest, SplitsTwoColourAttributes) {
  EXPECT_THAT(ColoursOf("red and white"), ElementsAre("red", "white"));
  EXPECT_THAT(ColoursOf("dark grey"), ElementsAre("gray"));
  EXPECT_THAT(ColoursOf("plastic"), IsEmpty());
}

TEST(AttributeLexiconTest, EitherColourOfATwoColourAttributeMatches) {
  EXPECT_TRUE(AttributeMatches("red", "red and white"));
  EXPECT_TRUE(AttributeMatches("white", "red and white"));
  EXPECT_FALSE(AttributeMatches("blue", "red and white"));
  EXPECT_TRUE(AttributeMatches("grey", "gray"));
  EXPECT_FALSE(AttributeMatches("plastic", "wooden"));
  EXPECT_TRUE(AttributeMatches("plastic", "plastic"));
}

}  // namespace
}  // namespace language
