// SWI vectors, cosine and the METEOR baseline score.
#include "services/grounding/similarity.h"

#include <cmath>

#include "gtest/gtest.h"
#include "tests/grounding/phrase_builder.h"

namespace grounding {
namespace {

using grounding_test::Phrase;

TEST(SimilarityTest, CosineOfKnownVectors) {
  EXPECT_FLOAT_EQ(Cosine({1, 0}, {1, 0}), 1.0f);
  EXPECT_FLOAT_EQ(Cosine({1, 0}, {0, 1}), 0.0f);
  EXPECT_NEAR(Cosine({1, 1}, {1, 0}), 1 / std::sqrt(2.0f), 1e-6);
  EXPECT_FLOAT_EQ(Cosine({}, {1}), 0.0f);
  EXPECT_FLOAT_EQ(Cosine({0, 0}, {1, 0}), 0.0f);
  EXPECT_FLOAT_EQ(Cosine({1, 0, 0}, {1, 0}), 0.0f);
}

TEST(SimilarityTest, SwiWeighsClassVectors) {
  common::AnnotatedPhrase p;
  p.class_vectors[0] = {1, 0};  // object
  p.class_vectors[1] = {0, 1};  // attribute
  p.class_vectors[2] = {};      // no landmark
  p.class_vectors[3] = {2, 2};  // other
  const std::vector<float> v = SwiVector(p, {1.0f, 0.5f, 0.3f, 0.0f});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], 0.5f);
  EXPECT_TRUE(SwiVector(common::AnnotatedPhrase{}, {1, 1, 1, 1}).empty());
}

TEST(SimilarityTest, SwiPrefersTheObjectOverTheLandmark) {
  // "turn off the red lamp": "a lamp on the table" must beat "a red table".
  const auto arg = Phrase("the red lamp", "xao");
  const auto lamp = Phrase("a lamp on the table", "xoxxl");
  const auto table = Phrase("a red table", "xao");
  const std::array<float, 4> w = {1.0f, 0.5f, 0.1f, 0.0f};
  EXPECT_GT(Cosine(SwiVector(arg, w), SwiVector(lamp, w)), Cosine(SwiVector(arg, w), SwiVector(table, w)));
}

TEST(SimilarityTest, MeteorOfIdenticalPhrasesHasOnlyTheOneChunkPenalty) {
  const BuiltinLexicon lexicon;
  const auto p = Phrase("the red cup", "xao");
  // P = R = 1, one chunk over 3 matches: 1 - 0.5 (1/3)^3.
  EXPECT_NEAR(MeteorScore(p, p, lexicon), 1.0 - 0.5 / 27.0, 1e-6);
}

TEST(SimilarityTest, MeteorMatchesStemsAndSynonyms) {
  const BuiltinLexicon lexicon;
  const auto arg = Phrase("red cup", "ao");
  EXPECT_NEAR(MeteorScore(arg, Phrase("red cups", "ao"), lexicon), 1.0 - 0.5 / 8.0, 1e-6);
  EXPECT_NEAR(MeteorScore(arg, Phrase("red mug", "ao"), lexicon), 1.0 - 0.5 / 8.0, 1e-6);
  EXPECT_FLOAT_EQ(MeteorScore(arg, Phrase("blue bottle", "ao"), lexicon), 0.0f);
}

TEST(SimilarityTest, MeteorPenalisesFragmentation) {
  const BuiltinLexicon lexicon;
  // Two matches in two chunks: penalty 0.5 (2/2)^3 = 0.5; Fmean = 1.
  EXPECT_NEAR(MeteorScore(Phrase("red cup", "ao"), Phrase("cup red", "oa"), lexicon), 0.5, 1e-6);
  // Recall-weighted: one of two reference words in a 1-word caption.
  // P = 1, R = 0.5, Fmean = 10*0.5/(0.5+9) = 0.526316; penalty 0.5.
  EXPECT_NEAR(MeteorScore(Phrase("red cup", "ao"), Phrase("cup", "o"), lexicon), 0.5 * 5.0 / 9.5, 1e-6);
}

}  // namespace
}  // namespace grounding
