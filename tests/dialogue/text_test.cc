// Specification of the dialogue text helpers: tokeniser convention, noun
// morphology, articles, attribute reading, edit distance and position phrases.
#include "services/dialogue/text.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/dialogue/geometry.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;

TEST(TextTest, TokenizesByTheTeamConvention) {
  EXPECT_THAT(Tokenize("No, don't! It's the T-shirt."),
              ElementsAre("no", ",", "do", "n't", "!", "it", "'s", "the", "t-shirt", "."));
  EXPECT_THAT(Tokenize("I'm sure; cant"), ElementsAre("i", "'m", "sure", ";", "ca", "n't"));
  EXPECT_THAT(Tokenize("\"the 2nd one\" (please)"),
              ElementsAre("the", "2nd", "one", "please"));
  EXPECT_THAT(Tokenize("it\xE2\x80\x99s"), ElementsAre("it", "'s"));
}

TEST(TextTest, PluralisesNouns) {
  EXPECT_EQ(Plural("cup"), "cups");
  EXPECT_EQ(Plural("glass"), "glasses");
  EXPECT_EQ(Plural("box"), "boxes");
  EXPECT_EQ(Plural("brush"), "brushes");
  EXPECT_EQ(Plural("battery"), "batteries");
  EXPECT_EQ(Plural("toy"), "toys");
  EXPECT_EQ(Plural("knife"), "knives");
  EXPECT_EQ(Plural("person"), "people");
  EXPECT_EQ(Plural("scissors"), "scissors");
  EXPECT_EQ(Plural("coffee mug"), "coffee mugs");
}

TEST(TextTest, SingularisesPlurals) {
  EXPECT_EQ(Singular("cups"), "cup");
  EXPECT_EQ(Singular("boxes"), "box");
  EXPECT_EQ(Singular("batteries"), "battery");
  EXPECT_EQ(Singular("knives"), "knife");
  EXPECT_EQ(Singular("glass"), "glass");
  EXPECT_EQ(Singular("bus"), "bus");
}

TEST(TextTest, ChoosesTheIndefiniteArticleBySound) {
  EXPECT_EQ(IndefiniteArticle("orange cup"), "an");
  EXPECT_EQ(IndefiniteArticle("red cup"), "a");
  EXPECT_EQ(IndefiniteArticle("umbrella"), "an");
  EXPECT_EQ(IndefiniteArticle("unicorn mug"), "a");
  EXPECT_EQ(IndefiniteArticle("hour glass"), "an");
  EXPECT_EQ(IndefiniteArticle("european plug"), "a");
}

TEST(TextTest, ReadsDescriptions) {
  Description d = ReadDescription("a red and white plastic mug on the table");
  EXPECT_EQ(d.object_head, "mug");
  EXPECT_EQ(d.landmark, "table");
  ASSERT_EQ(d.attributes.size(), 2u);
  EXPECT_EQ(d.attributes[0].text, "red and white");
  EXPECT_EQ(d.attributes[0].kind, common::AttributeKind::kColour);
  EXPECT_EQ(d.attributes[1].text, "plastic");
  EXPECT_EQ(d.attributes[1].kind, common::AttributeKind::kMaterial);
  EXPECT_EQ(ReadDescription("a glass").object_head, "glass");
  EXPECT_EQ(ReadDescription("two grey cups").attributes[0].text, "gray");
  EXPECT_EQ(ReadDescription("a dark blue bottle").attributes[0].text, "dark blue");
  EXPECT_EQ(ReadDescription("the cup in front of the tv").landmark, "tv");
}

TEST(TextTest, ReadsCaptionsOnceWithTheSameAnswer) {
  for (const char* caption : {"two grey cups on the shelves", "a red and white plastic mug",
                              "Boxes next to the TV", ""}) {
    const Description d = ReadDescription(caption);
    std::shared_ptr<const CaptionReading> r = ReadCaption(caption);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->description.tokens, d.tokens) << caption;
    EXPECT_EQ(r->description.object_head, d.object_head) << caption;
    EXPECT_EQ(r->description.landmark, d.landmark) << caption;
    ASSERT_EQ(r->description.attributes.size(), d.attributes.size()) << caption;
    for (size_t i = 0; i < d.attributes.size(); ++i) {
      EXPECT_EQ(r->description.attributes[i].text, d.attributes[i].text) << caption;
      EXPECT_EQ(r->description.attributes[i].kind, d.attributes[i].kind) << caption;
    }
    ASSERT_EQ(r->singular_tokens.size(), d.tokens.size()) << caption;
    for (size_t i = 0; i < d.tokens.size(); ++i) {
      EXPECT_EQ(r->singular_tokens[i], Singular(d.tokens[i])) << caption;
    }
    EXPECT_EQ(ReadCaption(caption), r) << "read again instead of remembered: " << caption;
  }
  EXPECT_EQ(ReadCaption("two grey cups on the shelves")->singular_tokens[2], "cup");
}

TEST(TextTest, MatchesAttributes) {
  EXPECT_TRUE(AttributeMatches("red", "red and white"));
  EXPECT_TRUE(AttributeMatches("grey", "gray"));
  EXPECT_FALSE(AttributeMatches("red and white", "red"));
  EXPECT_FALSE(AttributeMatches("blue", "light red"));
  EXPECT_FALSE(AttributeMatches("dark blue", "dark red"));
  EXPECT_TRUE(SameObject("mug", "cup"));
  EXPECT_TRUE(SameObject("coffee mug", "mug"));
  EXPECT_FALSE(SameObject("mug", "plate"));
}

TEST(TextTest, JoinsAttributesInEnglishOrder) {
  using common::AttributeKind;
  EXPECT_EQ(JoinAttributes({{"plastic", AttributeKind::kMaterial},
                            {"red", AttributeKind::kColour},
                            {"big", AttributeKind::kSize}}),
            "big red plastic");
  EXPECT_EQ(JoinAttributes({{"red", AttributeKind::kColour}, {"white", AttributeKind::kColour}}),
            "red and white");
}

TEST(TextTest, CountsEditsWithTranspositions) {
  EXPECT_EQ(EditDistance("white", "white"), 0);
  EXPECT_EQ(EditDistance("whte", "white"), 1);
  EXPECT_EQ(EditDistance("teh", "the"), 1);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(AllowedEdits(3), 0);
  EXPECT_EQ(AllowedEdits(4), 1);
  EXPECT_EQ(AllowedEdits(7), 1);
  EXPECT_EQ(AllowedEdits(8), 2);
}

TEST(GeometryTest, NamesPositionsLeftToRight) {
  std::vector<Box> two = {{300, 0, 10, 10}, {10, 0, 10, 10}};
  EXPECT_THAT(PositionPhrases(two), ElementsAre("on the right", "on the left"));
  std::vector<Box> four = {{0, 0, 10, 10}, {100, 0, 10, 10}, {200, 0, 10, 10}, {300, 0, 10, 10}};
  EXPECT_THAT(PositionPhrases(four), ElementsAre("on the far left", "second from the left",
                                                 "second from the right", "on the far right"));
}

TEST(GeometryTest, PicksByPositionAndRejectsTies) {
  std::vector<Box> boxes = {{0, 100, 50, 50}, {200, 300, 80, 80}, {400, 100, 20, 20}};
  EXPECT_EQ(PickByPosition(boxes, Position::kLeft, 0), 0);
  EXPECT_EQ(PickByPosition(boxes, Position::kRight, 0), 2);
  EXPECT_EQ(PickByPosition(boxes, Position::kMiddle, 0), 1);
  EXPECT_EQ(PickByPosition(boxes, Position::kClosest, 0), 1);
  EXPECT_EQ(PickByPosition(boxes, Position::kBiggest, 0), 1);
  EXPECT_EQ(PickByPosition(boxes, Position::kSmallest, 0), 2);
  std::vector<Box> tied = {{0, 100, 50, 50}, {200, 100, 50, 50}};
  EXPECT_EQ(PickByPosition(tied, Position::kBiggest, 0), -1);
  EXPECT_EQ(PickByPosition({}, Position::kLeft, 0), -1);
  EXPECT_EQ(PickNthFrom(boxes, 1, /*from_right=*/true), 1);
  EXPECT_EQ(PickNthFrom(boxes, 3, /*from_right=*/false), -1);
}

}  // namespace
}  // namespace dialogue
