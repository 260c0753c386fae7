#include "services/language/features.h"

#include <algorithm>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace language {
namespace {

class FeaturesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto wordnet = WordNet::Open();
    ASSERT_TRUE(wordnet.ok()) << wordnet.status();
    wordnet_ = *std::move(wordnet);
    auto fx = FeatureExtractor::Create(wordnet_.get(), /*use_link_grammar=*/false);
    ASSERT_TRUE(fx.ok()) << fx.status();
    fx_ = *std::move(fx);
  }
  std::unique_ptr<WordNet> wordnet_;
  std::unique_ptr<FeatureExtractor> fx_;
};

TEST_F(FeaturesTest, VocativeAndPolitenessOpenAVerbSlot) {
  const auto info = fx_->Analyze({"robot", "take", "the", "cup"});
  EXPECT_EQ(info[1].pos, "v");
  const auto mind = fx_->Analyze({"would", "you", "mind", "turning", "off", "the", "tv"});
  EXPECT_EQ(mind[3].pos, "v");
}

TEST_F(FeaturesTest, CountsVerbsBeforeEachTokenForClausePosition) {
  // "take the mug and put it in the sink": the first clause follows one verb,
  // the second two.
  const FeatureSequence f = fx_->TokenFeatures(
      fx_->Analyze({"take", "the", "mug", "and", "put", "it", "in", "the", "sink"}));
  auto has = [&](int i, const std::string& feature) {
    return std::find(f[i].begin(), f[i].end(), feature) != f[i].end();
  };
  EXPECT_TRUE(has(0, "nv=0"));
  EXPECT_TRUE(has(0, "dv=none"));
  EXPECT_TRUE(has(2, "nv=1"));
  EXPECT_TRUE(has(2, "dv=2"));
  EXPECT_TRUE(has(2, "lv=take"));
  EXPECT_TRUE(has(5, "nv=2"));
  EXPECT_TRUE(has(5, "dv=1"));
  EXPECT_TRUE(has(5, "lv=put"));
}

TEST_F(FeaturesTest, ClassFeaturesCarryTheLinkingWordAndNounGroupsBefore) {
  // "a man wearing a red shirt on the street": "shirt" follows the verb form
  // "wearing" and one noun group; "street" follows "on" and two.
  const FeatureSequence f = fx_->ClassFeatures(fx_->Analyze(
      {"a", "man", "wearing", "a", "red", "shirt", "on", "the", "street"}));
  auto has = [&](int i, const std::string& feature) {
    return std::find(f[i].begin(), f[i].end(), feature) != f[i].end();
  };
  EXPECT_TRUE(has(1, "rw=^"));
  EXPECT_TRUE(has(1, "ng=0"));
  EXPECT_TRUE(has(1, "hc=person"));
  EXPECT_TRUE(has(5, "ng=1"));
  EXPECT_TRUE(has(5, "hc=garment"));
  EXPECT_FALSE(has(5, "rw=^"));
  EXPECT_TRUE(has(8, "rw=on"));
  EXPECT_TRUE(has(8, "ng=2"));
  EXPECT_TRUE(has(6, "sw"));  // "on" is a spatial word of the lexicon.
}

TEST_F(FeaturesTest, ClassFeaturesExtendTokenFeaturesOnly) {
  const std::vector<TokenInfo> info = fx_->Analyze({"a", "blue", "cup"});
  const FeatureSequence base = fx_->TokenFeatures(info);
  const FeatureSequence with_class = fx_->ClassFeatures(info);
  ASSERT_EQ(base.size(), with_class.size());
  for (size_t i = 0; i < base.size(); ++i) {
    ASSERT_GT(with_class[i].size(), base[i].size());
    EXPECT_TRUE(std::equal(base[i].begin(), base[i].end(), with_class[i].begin()));
  }
}

TEST_F(FeaturesTest, ClassFeaturesSeeTheHeadBeforeTheLinkAndSkipNumbers) {
  // "the roof of the house": "house" is linked by "of" to the head "roof" (not
  // a group word); "a pair of shoes": to the group word "pair".
  const FeatureSequence roof =
      fx_->ClassFeatures(fx_->Analyze({"the", "roof", "of", "the", "house"}));
  auto has = [](const FeatureSequence& f, int i, const std::string& feature) {
    return std::find(f[i].begin(), f[i].end(), feature) != f[i].end();
  };
  EXPECT_TRUE(has(roof, 4, "rw=of"));
  EXPECT_TRUE(has(roof, 4, "phg=n|of|n"));
  EXPECT_TRUE(has(roof, 4, "endw=house"));
  EXPECT_FALSE(has(roof, 1, "endw=roof"));
  const FeatureSequence pair = fx_->ClassFeatures(fx_->Analyze({"a", "pair", "of", "shoes"}));
  EXPECT_TRUE(has(pair, 3, "phg=g|of|n"));
  // An unknown word (a typo) does not replace the linking word: "shirt" is
  // still after "with"; the final "." is not the last word.
  const FeatureSequence man = fx_->ClassFeatures(
      fx_->Analyze({"a", "man", "with", "a", "whute", "shirt", "."}));
  EXPECT_TRUE(has(man, 5, "rw=with"));
  EXPECT_TRUE(has(man, 5, "endw=shirt"));
  // After "and", the link before it: a second landmark ("on a desk and chair").
  const FeatureSequence desk = fx_->ClassFeatures(
      fx_->Analyze({"computer", "on", "a", "desk", "and", "chair"}));
  EXPECT_TRUE(has(desk, 5, "rw=and"));
  EXPECT_TRUE(has(desk, 5, "co=on"));
}

TEST_F(FeaturesTest, UnknownWordsGetAnUnknownWordFeature) {
  const FeatureSequence f = fx_->ClassFeatures(fx_->Analyze({"a", "whute", "cup"}));
  EXPECT_NE(std::find(f[1].begin(), f[1].end(), "oov"), f[1].end());
  EXPECT_EQ(std::find(f[2].begin(), f[2].end(), "oov"), f[2].end());
}

}  // namespace
}  // namespace language
