// Object and attribute matching: synonyms, plurals, compounds, colours.
#include "services/grounding/matching.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/grounding/phrase_builder.h"

namespace grounding {
namespace {

using grounding_test::Phrase;

bool Names(const std::string& arg, const std::string& arg_classes, const std::string& cap,
           const std::string& cap_classes) {
  static const BuiltinLexicon lexicon;
  return NamesObject(ObjectOf(Phrase(arg, arg_classes)), ObjectOf(Phrase(cap, cap_classes)), lexicon);
}

TEST(MatchingTest, NamesHouseholdSynonyms) {
  EXPECT_TRUE(Names("the cup", "xo", "a white mug", "xao"));
  EXPECT_TRUE(Names("the couch", "xo", "a grey sofa", "xao"));
  EXPECT_TRUE(Names("the tv", "xo", "a black television", "xao"));
  EXPECT_FALSE(Names("the cup", "xo", "a white bottle", "xao"));
}

TEST(MatchingTest, NamesPluralAndSingular) {
  EXPECT_TRUE(Names("the cup", "xo", "two cups", "xo"));
  EXPECT_TRUE(Names("the shelves", "xo", "a shelf", "xo"));
  EXPECT_TRUE(Names("a glass", "xo", "glass", "o"));  // Not stripped to "glas".
}

// The modifiers of a compound are type attributes, compared by the state: a
// dining table is a table, and "the coffee table" in front of it is AM.
TEST(MatchingTest, CompoundNounsNameTheirHead) {
  EXPECT_TRUE(Names("the coffee table", "xoo", "a wooden table", "xao"));
  EXPECT_TRUE(Names("the table", "xo", "a coffee table", "xoo"));
  EXPECT_TRUE(Names("the coffee table", "xoo", "a dining table", "xoo"));
  EXPECT_TRUE(Names("the toilet paper", "xoo", "a toilet roll", "xoo"));
}

TEST(MatchingTest, NoObjectNamesNothing) {
  EXPECT_FALSE(Names("the red one", "xax", "a red cup", "xao"));
  EXPECT_TRUE(ObjectOf(Phrase("the red one", "xax")).empty());
}

TEST(MatchingTest, ObjectOfUsesTheObjectHeadAndItsModifier) {
  const ObjectTerm t = ObjectOf(Phrase("a red coffee mug on the table", "xaooxxl"));
  EXPECT_EQ(t.head, "mug");
  EXPECT_EQ(t.modifier, "coffee");
}

TEST(MatchingTest, TwoColourAttributeMatchesEitherColour) {
  const common::Attribute seen{"red and white", common::AttributeKind::kColour};
  EXPECT_TRUE(AttributeMatches({"red", common::AttributeKind::kColour}, seen));
  EXPECT_TRUE(AttributeMatches({"white", common::AttributeKind::kColour}, seen));
  EXPECT_FALSE(AttributeMatches({"blue", common::AttributeKind::kColour}, seen));
  EXPECT_TRUE(AttributeMatches({"red", common::AttributeKind::kColour},
                               {"red-and-white", common::AttributeKind::kColour}));
}

TEST(MatchingTest, ColourAndMaterialSynonymsMatch) {
  EXPECT_TRUE(AttributeMatches({"gray", common::AttributeKind::kColour},
                               {"grey", common::AttributeKind::kColour}));
  EXPECT_TRUE(AttributeMatches({"wood", common::AttributeKind::kMaterial},
                               {"wooden", common::AttributeKind::kMaterial}));
  EXPECT_FALSE(AttributeMatches({"red", common::AttributeKind::kColour},
                                {"orange", common::AttributeKind::kColour}));
}

TEST(MatchingTest, KindOfFallsBackToTheWordTable) {
  EXPECT_EQ(KindOf({"plastic", common::AttributeKind::kUnspecified}), common::AttributeKind::kMaterial);
  EXPECT_EQ(KindOf({"red and white", common::AttributeKind::kUnspecified}), common::AttributeKind::kColour);
  EXPECT_EQ(KindOf({"striped", common::AttributeKind::kUnspecified}), common::AttributeKind::kPattern);
  EXPECT_EQ(KindOf({"shiny", common::AttributeKind::kUnspecified}), common::AttributeKind::kUnspecified);
  EXPECT_EQ(KindOf({"shiny", common::AttributeKind::kState}), common::AttributeKind::kState);
}

TEST(MatchingTest, AttributeSetKeyIgnoresOrderAndSpelling) {
  EXPECT_EQ(AttributeSetKey({{"red", {}}, {"plastic", {}}}), AttributeSetKey({{"plastic", {}}, {"red", {}}}));
  EXPECT_EQ(AttributeSetKey({{"gray", {}}}), AttributeSetKey({{"grey", {}}}));
  EXPECT_NE(AttributeSetKey({{"red", {}}}), AttributeSetKey({{"blue", {}}}));
}

}  // namespace
}  // namespace grounding
