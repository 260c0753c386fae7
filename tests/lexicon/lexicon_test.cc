#include "lexicon/lexicon.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace lexicon {
namespace {

using common::AttributeKind;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

const Lexicon& Lex() { return Lexicon::Get(); }

TEST(LexiconTest, KnowsTheSevenKinds) {
  EXPECT_EQ(Lex().KindOf("red"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("plastic"), AttributeKind::kMaterial);
  EXPECT_EQ(Lex().KindOf("small"), AttributeKind::kSize);
  EXPECT_EQ(Lex().KindOf("striped"), AttributeKind::kPattern);
  EXPECT_EQ(Lex().KindOf("round"), AttributeKind::kShape);
  EXPECT_EQ(Lex().KindOf("empty"), AttributeKind::kState);
  EXPECT_EQ(Lex().KindOf("electric"), AttributeKind::kType);
  EXPECT_EQ(Lex().KindOf("table"), AttributeKind::kUnspecified);
  EXPECT_EQ(Lex().KindOf("Copper"), AttributeKind::kMaterial);
}

TEST(LexiconTest, AHueMakesAMultiWordAttributeAColour) {
  EXPECT_EQ(Lex().KindOf("red and white"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("light blue"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("black-and-white"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("dark"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("deep"), AttributeKind::kSize);
  EXPECT_EQ(Lex().KindOf("deep blue"), AttributeKind::kColour);
  EXPECT_EQ(Lex().KindOf("off-white"), AttributeKind::kColour);
}

TEST(LexiconTest, OneCanonicalSpelling) {
  EXPECT_EQ(Lex().Canonical("grey"), "gray");
  EXPECT_EQ(Lex().Canonical("Gray"), "gray");
  EXPECT_EQ(Lex().Canonical("golden"), "gold");
  EXPECT_EQ(Lex().Canonical("wood"), "wooden");
  EXPECT_EQ(Lex().Canonical("shiny"), "shiny");
  EXPECT_EQ(Lex().CanonicalAttribute("grey/white"), "gray and white");
  EXPECT_EQ(Lex().CanonicalAttribute("Dark-Grey"), "dark gray");
}

TEST(LexiconTest, ColoursOfDropsShades) {
  EXPECT_THAT(Lex().ColoursOf("red and white"), ElementsAre("red", "white"));
  EXPECT_THAT(Lex().ColoursOf("dark grey"), ElementsAre("gray"));
  EXPECT_THAT(Lex().ColoursOf("plastic"), IsEmpty());
  EXPECT_THAT(Lex().AttributeWords("Dark-Blue and white"), ElementsAre("dark", "blue", "white"));
}

TEST(LexiconTest, EitherColourOfATwoColourAttributeMatches) {
  EXPECT_TRUE(Lex().AttributeMatches("red", "red and white"));
  EXPECT_TRUE(Lex().AttributeMatches("white", "red and white"));
  EXPECT_FALSE(Lex().AttributeMatches("blue", "red and white"));
  EXPECT_TRUE(Lex().AttributeMatches("grey", "gray"));
}

TEST(LexiconTest, ShadesDoNotMakeDifferentHuesMatch) {
  EXPECT_FALSE(Lex().AttributeMatches("dark blue", "dark red"));
  EXPECT_FALSE(Lex().AttributeMatches("light blue", "dark blue"));
  EXPECT_TRUE(Lex().AttributeMatches("dark blue", "blue"));
  EXPECT_TRUE(Lex().AttributeMatches("blue", "light blue"));
  EXPECT_TRUE(Lex().AttributeMatches("dark", "dark"));
  EXPECT_FALSE(Lex().AttributeMatches("dark", "dark red"));  // A shade and a colour.
  EXPECT_FALSE(Lex().AttributeMatches("dark", "red"));
  EXPECT_FALSE(Lex().AttributeMatches("dark", "light"));
}

TEST(LexiconTest, BroaderWordsMatchBothWays) {
  EXPECT_TRUE(Lex().AttributeMatches("blue", "navy"));
  EXPECT_TRUE(Lex().AttributeMatches("navy", "blue"));
  EXPECT_FALSE(Lex().AttributeMatches("navy", "teal"));
  EXPECT_TRUE(Lex().AttributeMatches("big", "large"));
  EXPECT_TRUE(Lex().AttributeMatches("metal", "stainless steel"));
  EXPECT_FALSE(Lex().AttributeMatches("plastic", "wooden"));
  EXPECT_TRUE(Lex().AttributeMatches("wood", "wooden"));
  EXPECT_FALSE(Lex().AttributeMatches("half full", "empty"));
}

TEST(LexiconTest, EveryWantedWordMustBeSeen) {
  EXPECT_FALSE(Lex().AttributeMatches("red and white", "red"));
  EXPECT_TRUE(Lex().AttributeMatches("white and red", "red and white"));
  EXPECT_FALSE(Lex().AttributeMatches("half full", "full"));
  EXPECT_TRUE(Lex().AttributeMatches("full", "half full"));
  // One-word attributes match both ways or neither way.
  const std::vector<std::string> words = Lex().AttributeWordList();
  for (const char* a : {"red", "navy", "big", "wooden", "dark"}) {
    for (const std::string& b : words) {
      EXPECT_EQ(Lex().AttributeMatches(a, b), Lex().AttributeMatches(b, a)) << a << " / " << b;
    }
  }
}

TEST(LexiconTest, AttributeSetKeyIsOrderFree) {
  EXPECT_EQ(Lex().AttributeSetKey({{"red", AttributeKind::kColour}, {"plastic", AttributeKind::kMaterial}}),
            Lex().AttributeSetKey({{"plastic", AttributeKind::kMaterial}, {"red", AttributeKind::kColour}}));
  EXPECT_EQ(Lex().AttributeSetKey({{"grey", AttributeKind::kColour}}), "gray");
}

TEST(LexiconTest, SingularAndPlural) {
  EXPECT_EQ(Lex().Singular("cups"), "cup");
  EXPECT_EQ(Lex().Singular("glasses"), "glass");
  EXPECT_EQ(Lex().Singular("shoes"), "shoe");
  EXPECT_EQ(Lex().Singular("knives"), "knife");
  EXPECT_EQ(Lex().Singular("gloves"), "glove");
  EXPECT_EQ(Lex().Singular("batteries"), "battery");
  EXPECT_EQ(Lex().Singular("cookies"), "cookie");
  EXPECT_EQ(Lex().Singular("boxes"), "box");
  EXPECT_EQ(Lex().Singular("people"), "person");
  EXPECT_EQ(Lex().Singular("bus"), "bus");
  EXPECT_EQ(Lex().Singular("glass"), "glass");
  EXPECT_EQ(Lex().Singular("scissors"), "scissors");
  EXPECT_EQ(Lex().Singular("coffee cups"), "coffee cup");
  EXPECT_EQ(Lex().Singular("coffee_cups"), "coffee_cup");
  EXPECT_EQ(Lex().Plural("cup"), "cups");
  EXPECT_EQ(Lex().Plural("glass"), "glasses");
  EXPECT_EQ(Lex().Plural("knife"), "knives");
  EXPECT_EQ(Lex().Plural("battery"), "batteries");
  EXPECT_EQ(Lex().Plural("toy"), "toys");
  EXPECT_EQ(Lex().Plural("person"), "people");
  EXPECT_EQ(Lex().Plural("coffee mug"), "coffee mugs");
}

TEST(LexiconTest, PluralOnlyNounsNameOneThing) {
  EXPECT_EQ(Lex().CountWordOf("pants"), "pair");
  EXPECT_EQ(Lex().CountWordOf("pant"), "pair");  // WordNet's lemma.
  EXPECT_EQ(Lex().CountWordOf("grey sunglasses"), "pair");
  EXPECT_EQ(Lex().CountWordOf("sheep"), "");  // Its own plural, but several.
  EXPECT_EQ(Lex().CountWordOf("shoes"), "");
  EXPECT_EQ(Lex().OneThingForm("pant"), "pants");
  EXPECT_EQ(Lex().OneThingForm("sunglass"), "sunglasses");
  EXPECT_EQ(Lex().OneThingForm("scissors"), "scissors");
  EXPECT_EQ(Lex().OneThingForm("shoe"), "shoe");
  EXPECT_EQ(Lex().OneThingForm("glass"), "glass");
}

TEST(LexiconTest, CloseColoursAreColoursOneThingIsGiven) {
  EXPECT_TRUE(Lex().ColoursClose("grey", "silver"));
  EXPECT_TRUE(Lex().ColoursClose("silver", "dark gray"));
  EXPECT_TRUE(Lex().ColoursClose("orange", "red"));
  EXPECT_TRUE(Lex().ColoursClose("navy", "blue"));      // A broader word.
  EXPECT_TRUE(Lex().ColoursClose("colorful", "green"));  // "*"
  EXPECT_TRUE(Lex().ColoursClose("red and white", "orange"));
  EXPECT_FALSE(Lex().ColoursClose("red", "blue"));
  EXPECT_FALSE(Lex().ColoursClose("grey", "red"));
  EXPECT_FALSE(Lex().ColoursClose("dark", "black"));  // No base colour on one side.
  EXPECT_FALSE(Lex().ColoursClose("wooden", "metal"));
  LexiconSources s;
  s.attributes = "red\tcolour\nwooden\tmaterial\n";
  s.close_colours = "red\twooden\n";
  EXPECT_THAT(Lexicon::Parse(s).status().message(), HasSubstr("close_colours.tsv:1"));
}

TEST(LexiconTest, SameObjectThroughSynonymsAndHypernyms) {
  EXPECT_TRUE(Lex().SameObject("mug", "cup"));
  EXPECT_TRUE(Lex().SameObject("Mugs", "cup"));
  EXPECT_TRUE(Lex().SameObject("tv", "television set"));
  EXPECT_TRUE(Lex().SameObject("laptop", "computer"));
  EXPECT_TRUE(Lex().SameObject("computer", "notebook computer"));
  EXPECT_TRUE(Lex().SameObject("shoe", "sneakers"));
  EXPECT_FALSE(Lex().SameObject("cup", "plate"));
  EXPECT_FALSE(Lex().SameObject("box", "bottle"));  // Both containers, not one another.
  EXPECT_FALSE(Lex().SameObject("", "cup"));
  EXPECT_TRUE(Lex().KnowsCompound("coffee mug"));
  EXPECT_FALSE(Lex().KnowsCompound("mug"));
}

TEST(LexiconTest, ClosedClassesAndContractions) {
  EXPECT_TRUE(Lex().IsFunctionWord("the"));
  EXPECT_FALSE(Lex().IsFunctionWord("cup"));
  EXPECT_TRUE(Lex().IsSpatialWord("behind"));
  EXPECT_TRUE(Lex().IsGroupWord("several"));
  EXPECT_TRUE(Lex().IsPositionWord("left"));
  EXPECT_TRUE(Lex().IsPositionWord("rear"));
  EXPECT_FALSE(Lex().IsPositionWord("top"));  // "top hat" is a kind
  EXPECT_FALSE(Lex().IsPositionWord("steak"));
  EXPECT_TRUE(Lex().IsGroupWord("5"));
  EXPECT_FALSE(Lex().IsGroupWord("1"));
  EXPECT_FALSE(Lex().IsGroupWord("cup"));
  ASSERT_NE(Lex().BareContraction("dont"), nullptr);
  EXPECT_THAT(*Lex().BareContraction("dont"), ElementsAre("do", "n't"));
  EXPECT_EQ(Lex().BareContraction("cup"), nullptr);
}

TEST(LexiconTest, ParseReportsTheListAndLine) {
  LexiconSources s;
  s.attributes = "# comment\nred\tcolour\nblue\thue\n";
  auto bad = Lexicon::Parse(s);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("attributes.tsv:3"));
  s.attributes = "red\tcolour\nred\tcolour\n";
  EXPECT_THAT(Lexicon::Parse(s).status().message(), HasSubstr("duplicate word red"));
  s.attributes = "";
  s.synonyms = "cup mug\nmug beaker\n";
  EXPECT_THAT(Lexicon::Parse(s).status().message(), HasSubstr("synonyms.txt:2"));
}

TEST(LexiconTest, TheBuiltinListsParse) {
  auto lex = Lexicon::Parse(BuiltinSources());
  ASSERT_TRUE(lex.ok()) << lex.status();
  EXPECT_GT((*lex)->AttributeWordList().size(), 200u);
}

}  // namespace
}  // namespace lexicon
