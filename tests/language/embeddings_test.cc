#include "services/language/embeddings.h"

#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace language {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(EmbeddingsTest, LoadsAnyDimensionAndSkipsAWord2vecHeader) {
  auto e = Embeddings::Load(Write("v3.txt", "2 3\ncup 1 0 0\ntrash_can 0 0.5 -0.5\n"));
  ASSERT_TRUE(e.ok()) << e.status();
  EXPECT_EQ((*e)->dimension(), 3);
  EXPECT_EQ((*e)->size(), 2u);
  ASSERT_NE((*e)->Find("cup"), nullptr);
  EXPECT_FLOAT_EQ((*e)->Find("cup")[0], 1.0f);
  ASSERT_NE((*e)->Find("trash can"), nullptr);  // Spaces are looked up as underscores.
  EXPECT_FLOAT_EQ((*e)->Find("trash can")[2], -0.5f);
}

TEST(EmbeddingsTest, LooksUpSurfaceThenLemmaAndOovIsNull) {
  auto e = Embeddings::FromRows(2, {{"cup", {1, 0}}, {"cups", {0, 1}}, {"mug", {1, 1}}});
  ASSERT_TRUE(e.ok());
  EXPECT_FLOAT_EQ((*e)->Lookup("cups", "cup")[1], 1.0f);   // Surface wins.
  EXPECT_FLOAT_EQ((*e)->Lookup("mugs", "mug")[0], 1.0f);   // Lemma fallback.
  EXPECT_EQ((*e)->Lookup("zzz", "zzz"), nullptr);
  EXPECT_EQ((*e)->Find(""), nullptr);
}

TEST(EmbeddingsTest, RejectsMismatchedDimensionsNamingTheLine) {
  auto e = Embeddings::Load(Write("bad_dim.txt", "cup 1 0 0\nmug 1 0\n"));
  EXPECT_EQ(e.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(e.status().message()), ::testing::HasSubstr(":2:"));
}

TEST(EmbeddingsTest, RejectsNonFiniteAndMissingValues) {
  EXPECT_EQ(Embeddings::Load(Write("nan.txt", "cup 1 nan\n")).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Embeddings::Load(Write("novalues.txt", "cup\n")).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Embeddings::Load(Write("empty.txt", "")).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Embeddings::Load("/nonexistent/vectors.txt").status().code(),
            absl::StatusCode::kNotFound);
}

TEST(EmbeddingsTest, CosineOfZeroVectorIsZero) {
  auto e = Embeddings::FromRows(2, {{"a", {1, 0}}, {"b", {0, 0}}, {"c", {2, 0}}});
  ASSERT_TRUE(e.ok());
  EXPECT_FLOAT_EQ((*e)->Cosine((*e)->Find("a"), (*e)->Find("b")), 0.0f);
  EXPECT_FLOAT_EQ((*e)->Cosine((*e)->Find("a"), (*e)->Find("c")), 1.0f);
}

TEST(LoadServiceVectorsTest, NoneIsNoVectorsAPathLoadsAndAMissingFileNamesTheFlag) {
  auto none = LoadServiceVectors("none", "dialogue_vectors");
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_EQ(*none, nullptr);

  auto loaded = LoadServiceVectors(Write("svc.txt", "cup 1 0\nmug 1 0.1\n"), "dialogue_vectors");
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_NE(*loaded, nullptr);
  EXPECT_EQ((*loaded)->size(), 2u);

  auto missing = LoadServiceVectors(::testing::TempDir() + "/no-such-vectors.txt", "grounding_vectors");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.status().message()),
              ::testing::AllOf(::testing::HasSubstr("--grounding_vectors: "),
                               ::testing::HasSubstr("\"none\" to go without")));
}

}  // namespace
}  // namespace language
