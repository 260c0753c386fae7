// WordNet-backed object matching (needs the Debian WordNet database).
#include "services/grounding/wordnet_lexicon.h"

#include "gtest/gtest.h"

namespace grounding {
namespace {

class WordNetLexiconTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto wn = lexicon::WordNet::Open();
    ASSERT_TRUE(wn.ok()) << wn.status();
    lexicon_ = new WordNetLexicon(*std::move(wn));
  }
  static WordNetLexicon* lexicon_;
};
WordNetLexicon* WordNetLexiconTest::lexicon_ = nullptr;

TEST_F(WordNetLexiconTest, SynonymsNameTheSameObject) {
  EXPECT_TRUE(lexicon_->SameObject("couch", "sofa"));
  EXPECT_TRUE(lexicon_->SameObject("tv", "television"));
  EXPECT_TRUE(lexicon_->SameObject("refrigerator", "fridge"));
  EXPECT_TRUE(lexicon_->SameObject("washer", "washing_machine"));
}

TEST_F(WordNetLexiconTest, CloseHypernymsNameTheSameObject) {
  EXPECT_TRUE(lexicon_->SameObject("chair", "armchair"));
  EXPECT_TRUE(lexicon_->SameObject("teacup", "cup"));
  EXPECT_TRUE(lexicon_->SameObject("bookshelf", "shelf"));
  EXPECT_TRUE(lexicon_->SameObject("shoe", "sneakers"));  // Plural through the lemma.
}

TEST_F(WordNetLexiconTest, OnlyTheFirstSenseMakesTwoWordsOneName) {
  EXPECT_TRUE(lexicon_->SameName("suv", "sport_utility_vehicle"));
  EXPECT_TRUE(lexicon_->SameName("sofa", "couch"));
  EXPECT_TRUE(lexicon_->SameName("cups", "cup"));
  EXPECT_TRUE(lexicon_->SameName("mug", "cup"));  // The shared lexicon's group.
  // Related, not the same name: a purse is in bag's fourth sense, a car is a vehicle.
  EXPECT_FALSE(lexicon_->SameName("bag", "purse"));
  EXPECT_FALSE(lexicon_->SameName("vehicle", "car"));
  EXPECT_FALSE(lexicon_->SameName("chair", "armchair"));
}

TEST_F(WordNetLexiconTest, DifferentObjectsDoNotMatch) {
  EXPECT_FALSE(lexicon_->SameObject("cup", "bottle"));
  EXPECT_FALSE(lexicon_->SameObject("lamp", "table"));
  EXPECT_FALSE(lexicon_->SameObject("chair", "sofa"));
  EXPECT_FALSE(lexicon_->SameObject("", "sofa"));
  // WordNet hypernymy and rare senses that no person would accept.
  EXPECT_FALSE(lexicon_->SameObject("lamp", "candle"));   // candle IS-A lamp in WordNet.
  EXPECT_FALSE(lexicon_->SameObject("jacket", "cap"));    // Through a dental sense of both.
  EXPECT_FALSE(lexicon_->SameObject("table", "desk"));
  // A synset must be among the first three senses of both words: a bicycle is the
  // seventh sense of "wheel", a behind the fourth of "can".
  EXPECT_FALSE(lexicon_->SameObject("bicycle", "wheel"));
  EXPECT_FALSE(lexicon_->SameObject("can", "behind"));
}

TEST_F(WordNetLexiconTest, KnowsCompoundsAndStems) {
  EXPECT_TRUE(lexicon_->KnowsCompound("coffee_table"));
  EXPECT_TRUE(lexicon_->KnowsCompound("mobile_phone"));
  EXPECT_FALSE(lexicon_->KnowsCompound("red_cup"));
  EXPECT_EQ(lexicon_->Stem("cups"), "cup");
  EXPECT_TRUE(lexicon_->Synonyms("big", "large"));
}

}  // namespace
}  // namespace grounding
