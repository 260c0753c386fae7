#include "lexicon/wordnet.h"

#include <thread>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace lexicon {
namespace {

using ::testing::Contains;

class WordNetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto wn = WordNet::Open();
    ASSERT_TRUE(wn.ok()) << wn.status();
    wn_ = *std::move(wn);
  }
  std::unique_ptr<WordNet> wn_;
};

TEST_F(WordNetTest, LemmatisesInflectedForms) {
  EXPECT_EQ(wn_->Lemma("cups", 'n'), "cup");
  EXPECT_EQ(wn_->Lemma("knives", 'n'), "knife");
  EXPECT_EQ(wn_->Lemma("took", 'v'), "take");
  EXPECT_EQ(wn_->Lemma("cup", 'n'), "cup");
  EXPECT_EQ(wn_->Lemma("qwxz", 'n'), "");
  EXPECT_EQ(wn_->AnyLemma("qwxz"), "qwxz");
}

TEST_F(WordNetTest, PosMaskAndLexicographerFile) {
  EXPECT_TRUE(wn_->PosMask("cup") & kWnNoun);
  EXPECT_TRUE(wn_->PosMask("red") & kWnAdj);
  EXPECT_EQ(wn_->PosMask("qwxz"), 0);
  EXPECT_EQ(wn_->LexFile("cup", 'n'), "noun.artifact");
  EXPECT_EQ(wn_->LexFile("red", 'a'), "adj.all");
}

TEST_F(WordNetTest, SynonymsAndHypernyms) {
  EXPECT_THAT(wn_->Synonyms("sofa", 'n'), Contains("couch"));
  EXPECT_THAT(wn_->Synonyms("grey", 'a'), Contains("gray"));
  EXPECT_THAT(wn_->Hypernyms("cup", 'n', 1), Contains("container"));
  EXPECT_TRUE(wn_->Hypernyms("cup", 'n', 0).empty());
  EXPECT_GT(wn_->SenseCount("cup", 'n'), 1);
  EXPECT_EQ(wn_->SenseCount("qwxz", 'n'), 0);
}

TEST_F(WordNetTest, ConcurrentLookupsAreSafe) {
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        if (wn_->Lemma(i % 2 ? "mugs" : "tables", 'n') != (i % 2 ? "mug" : "table")) ++wrong;
        if (i % 20 == 0 && wn_->Synonyms("couch", 'n').empty()) ++wrong;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(wrong.load(), 0);
}

}  // namespace
}  // namespace lexicon
