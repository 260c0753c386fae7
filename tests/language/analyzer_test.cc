// The analyzer on tiny in-process models (tests/language/tiny_models.h).
#include "services/language/analyzer.h"

#include <thread>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/language/swi_params.h"
#include "tests/language/tiny_models.h"

namespace language {
namespace {

using common::AttributeKind;
using common::SemanticClass;

class AnalyzerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { analyzer_ = testing::TinyAnalyzer().release(); }
  static void TearDownTestSuite() { delete analyzer_; }
  static Analyzer* analyzer_;
};
Analyzer* AnalyzerTest::analyzer_ = nullptr;

TEST_F(AnalyzerTest, AnnotatesObjectAttributesAndLandmark) {
  ASSERT_NE(analyzer_, nullptr);
  auto p = analyzer_->Annotate("A red cup on the table");
  ASSERT_TRUE(p.ok()) << p.status();
  ASSERT_EQ(p->tokens.size(), 6u);
  EXPECT_EQ(p->tokens[1].semantic_class, SemanticClass::kAttribute);
  EXPECT_EQ(p->tokens[2].semantic_class, SemanticClass::kObject);
  EXPECT_EQ(p->tokens[5].semantic_class, SemanticClass::kSpatialLandmark);
  EXPECT_EQ(p->object_head, "cup");
  EXPECT_EQ(p->landmark, "table");
  ASSERT_EQ(p->attributes.size(), 1u);
  EXPECT_EQ(p->attributes[0].text, "red");
  EXPECT_EQ(p->attributes[0].kind, AttributeKind::kColour);
  for (const common::Token& t : p->tokens) {
    EXPECT_GT(t.confidence, 0.0f);
    EXPECT_LE(t.confidence, 1.0f);
  }
}

TEST_F(AnalyzerTest, LemmatisesThroughWordNet) {
  auto p = analyzer_->Annotate("two red cups");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->tokens[2].lemma, "cup");
  EXPECT_EQ(p->tokens[2].pos, "n");
}

TEST_F(AnalyzerTest, ClassVectorsSumTheWordVectorsPerClass) {
  auto p = analyzer_->Annotate("a red cup on the table");
  ASSERT_TRUE(p.ok());
  const auto& obj = p->class_vectors[static_cast<int>(SemanticClass::kObject)];
  const auto& attr = p->class_vectors[static_cast<int>(SemanticClass::kAttribute)];
  const auto& other = p->class_vectors[static_cast<int>(SemanticClass::kOther)];
  ASSERT_EQ(obj.size(), 4u);
  EXPECT_THAT(obj, ::testing::ElementsAre(1, 0, 0, 0));
  EXPECT_THAT(attr, ::testing::ElementsAre(0, 1, 0, 0));
  // "the" is in the vocabulary, "a" and "on" are not (OOV contributes nothing).
  EXPECT_THAT(other, ::testing::ElementsAre(0.1f, 0.1f, 0.1f, 0.1f));
  const std::vector<float> v = Swi(*p, {1.0f, 0.5f, 0.2f, 0.0f});
  EXPECT_THAT(v, ::testing::ElementsAre(1.0f, 0.5f, 0.2f, 0.0f));
}

TEST_F(AnalyzerTest, WithoutVectorsLeavesClassVectorsEmpty) {
  auto p = analyzer_->Annotate("a red cup", /*with_vectors=*/false);
  ASSERT_TRUE(p.ok());
  for (const auto& v : p->class_vectors) EXPECT_TRUE(v.empty());
  EXPECT_TRUE(Swi(*p, DefaultClassWeights()).empty());
  // The cache serves both kinds of call.
  auto again = analyzer_->Annotate("a red cup", /*with_vectors=*/true);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->class_vectors[0].size(), 4u);
}

TEST_F(AnalyzerTest, RejectsTextWithoutWordsAndTooManyTokens) {
  EXPECT_EQ(analyzer_->Annotate("  , . ").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(analyzer_->ParseInstruction("").status().code(), absl::StatusCode::kInvalidArgument);
  std::string many;
  for (int i = 0; i < 513; ++i) many += "cup ";
  auto s = analyzer_->Annotate(many).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("limit of 512"));
  std::string fits;
  for (int i = 0; i < 512; ++i) fits += "cup ";
  EXPECT_TRUE(analyzer_->Annotate(fits).ok());
}

TEST_F(AnalyzerTest, ParsesTaskAndArgumentSpans) {
  auto p = analyzer_->ParseInstruction("take the mug from the table");
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(p->task, "taking");
  EXPECT_GT(p->task_confidence, 0.3f);
  ASSERT_EQ(p->arguments.size(), 2u);
  EXPECT_EQ(p->arguments[0].role, "object");
  EXPECT_EQ(p->arguments[0].text, "the mug");
  EXPECT_EQ(p->arguments[0].begin, 1);
  EXPECT_EQ(p->arguments[0].end, 3);
  EXPECT_EQ(p->arguments[1].role, "source");
  EXPECT_EQ(p->arguments[1].text, "from the table");
  EXPECT_EQ(p->tokens.size(), 6u);
}

TEST_F(AnalyzerTest, ConcurrentCallsAgree) {
  const auto expected = analyzer_->Annotate("a blue mug");
  ASSERT_TRUE(expected.ok());
  std::vector<std::thread> threads;
  std::atomic<int> mismatches{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        auto p = analyzer_->Annotate(i % 2 ? "a blue mug" : "green cup near the sink " +
                                                                 std::to_string(t * 100 + i));
        if (!p.ok()) ++mismatches;
        if (i % 2 && p.ok() && p->object_head != expected->object_head) ++mismatches;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(EnsureObjectHeadTest, MaterialNounEndingThePhraseIsTheHead) {
  auto wordnet = WordNet::Open();
  ASSERT_TRUE(wordnet.ok()) << wordnet.status();
  auto tok = [](const char* text, SemanticClass c) {
    common::Token t;
    t.text = text;
    t.lemma = text;
    t.semantic_class = c;
    return t;
  };
  const SemanticClass A = SemanticClass::kAttribute, O = SemanticClass::kOther,
                      B = SemanticClass::kObject;
  std::vector<common::Token> glass = {tok("the", O), tok("glass", A), tok("on", O), tok("the", O),
                                      tok("shelf", SemanticClass::kSpatialLandmark)};
  EnsureObjectHead(&glass, **wordnet);
  EXPECT_EQ(glass[1].semantic_class, B);
  // An object already present, a colour, and "one" after the run: unchanged.
  std::vector<common::Token> bottle = {tok("a", O), tok("glass", A), tok("bottle", B)};
  EnsureObjectHead(&bottle, **wordnet);
  EXPECT_EQ(bottle[1].semantic_class, A);
  std::vector<common::Token> blue = {tok("the", O), tok("blue", A)};
  EnsureObjectHead(&blue, **wordnet);
  EXPECT_EQ(blue[1].semantic_class, A);
  std::vector<common::Token> plastic_one = {tok("the", O), tok("plastic", A), tok("one", O)};
  EnsureObjectHead(&plastic_one, **wordnet);
  EXPECT_EQ(plastic_one[1].semantic_class, A);
}

TEST(ExtractAttributesTest, MergesTwoColoursAndColourModifiers) {
  auto tok = [](const char* text, SemanticClass c) {
    common::Token t;
    t.text = text;
    t.semantic_class = c;
    return t;
  };
  const SemanticClass A = SemanticClass::kAttribute, O = SemanticClass::kOther,
                      B = SemanticClass::kObject;
  auto attrs = ExtractAttributes({tok("a", O), tok("red", A), tok("and", A), tok("white", A),
                                  tok("plastic", A), tok("mug", B)});
  ASSERT_EQ(attrs.size(), 2u);
  EXPECT_EQ(attrs[0].text, "red and white");
  EXPECT_EQ(attrs[0].kind, AttributeKind::kColour);
  EXPECT_EQ(attrs[1].text, "plastic");
  EXPECT_EQ(attrs[1].kind, AttributeKind::kMaterial);
  attrs = ExtractAttributes({tok("light", A), tok("blue", A), tok("vase", B)});
  ASSERT_EQ(attrs.size(), 1u);
  EXPECT_EQ(attrs[0].text, "light blue");
  // "and" between a colour and a material does not join them.
  attrs = ExtractAttributes({tok("red", A), tok("and", O), tok("wooden", A), tok("box", B)});
  ASSERT_EQ(attrs.size(), 2u);
}

}  // namespace
}  // namespace language
