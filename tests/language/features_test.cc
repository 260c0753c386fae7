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

}  // namespace
}  // namespace language
