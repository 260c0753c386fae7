#include "services/language/corpus.h"

#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/language/swi_params.h"

namespace language {
namespace {

TEST(CorpusTest, ParsesPhrasesAndRejectsBadOnes) {
  auto ok = PhraseFromJson(nlohmann::json::parse(
      R"({"tokens": ["a", "cup"], "labels": ["other", "object"]})"));
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->labels[1], "object");
  EXPECT_EQ(PhraseFromJson(nlohmann::json::parse(R"({"tokens": ["a"], "labels": ["x"]})"))
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(PhraseFromJson(nlohmann::json::parse(R"({"tokens": ["a", "b"], "labels": ["other"]})"))
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(CorpusTest, ReadsTheOptionalSceneOfAPhrase) {
  auto with_scene = PhraseFromJson(nlohmann::json::parse(
      R"({"tokens": ["a", "cup"], "labels": ["other", "object"], "scene": 42})"));
  ASSERT_TRUE(with_scene.ok()) << with_scene.status();
  EXPECT_EQ(with_scene->scene, 42);
  auto zero = PhraseFromJson(nlohmann::json::parse(
      R"({"tokens": ["cup"], "labels": ["object"], "scene": 0})"));
  EXPECT_EQ(zero->scene, 0);
  EXPECT_EQ(PhraseFromJson(nlohmann::json::parse(R"({"tokens": ["cup"], "labels": ["object"]})"))
                ->scene,
            -1);
  for (const char* bad : {R"("7")", "-1", "1.5"}) {
    auto p = PhraseFromJson(nlohmann::json::parse(
        std::string(R"({"tokens": ["cup"], "labels": ["object"], "scene": )") + bad + "}"));
    EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_EQ(p.status().message(), "scene: not a non-negative integer") << bad;
  }
}

TEST(CorpusTest, ParsesInstructionsAndChecksTagsAndTask) {
  auto ok = InstructionFromJson(nlohmann::json::parse(
      R"({"tokens": ["go", "home"], "task": "motion", "tags": ["O", "B-goal"]})"));
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(InstructionFromJson(nlohmann::json::parse(
                R"({"tokens": ["go"], "task": "flying", "tags": ["O"]})"))
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(InstructionFromJson(nlohmann::json::parse(
                R"({"tokens": ["go"], "task": "motion", "tags": ["B-nowhere"]})"))
                .status()
                .code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(CorpusTest, ReadReportsMalformedLinesWithNumbers) {
  const std::string path = ::testing::TempDir() + "/phrases.jsonl";
  std::ofstream(path) << R"({"tokens": ["cup"], "labels": ["object"]})" << "\n"
                      << "not json\n\n"
                      << R"({"tokens": ["cup"], "labels": []})" << "\n";
  std::vector<std::string> warnings;
  auto items = ReadPhrases(path, &warnings);
  ASSERT_TRUE(items.ok());
  EXPECT_EQ(items->size(), 1u);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], ::testing::HasSubstr(":2:"));
  EXPECT_THAT(warnings[1], ::testing::HasSubstr(":4:"));
}

TEST(CorpusTest, SpansFromTags) {
  const std::vector<Span> s =
      SpansFromTags({"O", "B-object", "I-object", "B-goal", "I-goal", "I-source", "O"});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (Span{"object", 1, 3}));
  EXPECT_EQ(s[1], (Span{"goal", 3, 5}));
  EXPECT_EQ(s[2], (Span{"source", 5, 6}));  // A stray I- opens a span.
}

TEST(SwiParamsTest, ReadsWeightsAndKeepsDefaultsForMissingClasses) {
  const std::string path = ::testing::TempDir() + "/params.json";
  std::ofstream(path) << R"({"alpha": 0.5, "weights": {"object": 2.0, "other": 0}})";
  auto w = ReadClassWeights(path);
  ASSERT_TRUE(w.ok()) << w.status();
  EXPECT_FLOAT_EQ((*w)[0], 2.0f);
  EXPECT_FLOAT_EQ((*w)[1], DefaultClassWeights()[1]);
  EXPECT_FLOAT_EQ((*w)[3], 0.0f);
}

TEST(SwiParamsTest, RejectsNegativeWeightsAndMissingFiles) {
  const std::string path = ::testing::TempDir() + "/bad_params.json";
  std::ofstream(path) << R"({"weights": {"attribute": -0.1}})";
  auto w = ReadClassWeights(path);
  EXPECT_EQ(w.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(w.status().message()), ::testing::HasSubstr("weights.attribute"));
  EXPECT_EQ(ReadClassWeights("/nonexistent.json").status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace language
