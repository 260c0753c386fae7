// Specification of soft matching (soft_match.h): words the captions lack,
// matched to the caption words they mean by a word similarity (here a fixed
// table standing in for the language service's vectors) and by the lexicon's
// kinds. Replies and pairs are written for these tests.
#include "services/dialogue/soft_match.h"

#include <map>
#include <utility>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/dialogue/resolve.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

// Similarities by (sorted) word pair; every other pair is unrelated (0), a word
// outside `known` is unknown.
class TableSimilarity : public lexicon::WordSimilarity {
 public:
  explicit TableSimilarity(std::map<std::pair<std::string, std::string>, float> table)
      : table_(std::move(table)) {}
  float Similarity(absl::string_view a, absl::string_view b) const override {
    std::pair<std::string, std::string> key(a, b);
    if (key.first > key.second) std::swap(key.first, key.second);
    auto it = table_.find(key);
    return it == table_.end() ? 0.0f : it->second;
  }

 private:
  std::map<std::pair<std::string, std::string>, float> table_;
};

const TableSimilarity& Table() {
  static const TableSimilarity* t = new TableSimilarity({{{"handbag", "tote"}, 0.91f},
                                                         {{"denim", "jean"}, 1.0f},
                                                         {{"blue", "green"}, 0.9f},
                                                         {{"small", "teeny"}, 0.79f},
                                                         {{"rucksack", "hamper"}, 0.5f}});
  return *t;
}

References Refs(const std::string& reply, const AnswerContext& ctx,
                const lexicon::WordSimilarity* similarity = &Table()) {
  std::vector<std::string> tokens = Toks(reply);
  References refs = FindReferences(tokens, TagCues(tokens, ctx), ctx);
  SoftMatchOptions options;
  options.similarity = similarity;
  SoftMatch(ctx, options, &refs);
  return refs;
}

std::vector<int> Picks(const std::string& reply, const AnswerContext& ctx,
                       const lexicon::WordSimilarity* similarity = &Table()) {
  return Resolve(Refs(reply, ctx, similarity), ctx, RelationOptions()).remaining;
}

// The analyzer found `head` as the reply's object (as it would for "the tote").
AnswerContext Bags(const std::string& head = "tote") {
  AnswerContext ctx = StageContext(
      "the present", {StageCand("a leather handbag", 80), StageCand("a canvas rucksack", 300)},
      AnswerKind::kChoice);
  ctx.annotated = common::AnnotatedPhrase();
  ctx.annotated->object_head = head;
  return ctx;
}

TEST(SoftMatchTest, ANounTheCaptionsLackNamesTheCandidateItMeans) {
  References refs = Refs("the tote", Bags());
  EXPECT_THAT(refs.novel_objects, IsEmpty());
  EXPECT_THAT(refs.objects, ElementsAre("handbag"));
  EXPECT_THAT(Picks("the tote", Bags()), ElementsAre(0));
  // Below the threshold a word stays new ("hamper" is only somewhat like a rucksack).
  EXPECT_THAT(Refs("the hamper", Bags("hamper")).novel_objects, ElementsAre("hamper"));
  // Without a similarity nothing is matched by meaning.
  EXPECT_THAT(Refs("the tote", Bags(), nullptr).novel_objects, ElementsAre("tote"));
}

TEST(SoftMatchTest, AModifierTheCaptionsLackBecomesTheCaptionWord) {
  const AnswerContext jackets = StageContext(
      "the jacket", {StageCand("a denim jacket", 80), StageCand("a leather jacket", 300)},
      AnswerKind::kChoice);
  EXPECT_THAT(Refs("the jean one", jackets).attributes, ElementsAre("denim"));
  EXPECT_THAT(Picks("the jean one", jackets), ElementsAre(0));
}

TEST(SoftMatchTest, TwoValuesOfOneKindNeverMatch) {
  const AnswerContext mugs = StageContext(
      "the mug", {StageCand("a blue mug", 80), StageCand("a yellow mug", 300)}, AnswerKind::kChoice);
  // "green" and "blue" are close in the table, but the lexicon says both are colours.
  EXPECT_THAT(Refs("the green one", mugs).attributes, ElementsAre("green"));
}

TEST(SoftMatchTest, SizeWordsOfTheLexiconAndByMeaning) {
  const AnswerContext boxes = StageContext(
      "the box", {StageCand("a cardboard box", 100, 200, 60, 60), StageCand("a cardboard box", 400, 150, 200, 200)},
      AnswerKind::kChoice);
  // "massive" is a size word of the lexicon (broader: big), vectors or not.
  EXPECT_THAT(Picks("the massive one", boxes, nullptr), ElementsAre(1));
  // "teeny" is in neither list; its vector is close to "small".
  References teeny = Refs("the teeny one", boxes);
  EXPECT_THAT(teeny.attributes, IsEmpty());
  EXPECT_THAT(Picks("the teeny one", boxes), ElementsAre(0));
}

TEST(SoftMatchTest, LandmarkWordsBecomeTheCaptionWordTheyName) {
  const AnswerContext pillows = StageContext(
      "the pillow", {StageCand("a pillow on the sofa", 80), StageCand("a pillow on the bed", 300)},
      AnswerKind::kChoice);
  References refs = Refs("the one on the couch", pillows);
  ASSERT_EQ(refs.landmarks.size(), 1u);
  EXPECT_THAT(refs.landmarks[0].words, ElementsAre("sofa"));  // Lexicon synonym.
  EXPECT_THAT(Picks("the one on the couch", pillows), ElementsAre(0));
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// Word forms need no vectors: a part of a caption's closed compound ("flat" of
// "flathead", "bench" of "workbench") or a comparative ("newer" of "new") is
// that caption word; a part of two caption words is none of them.
TEST(SoftMatchTest, APartOfACompoundOrAComparativeIsTheCaptionWord) {
  const AnswerContext drivers = StageContext(
      "the screwdriver",
      {StageCand("a flathead screwdriver", 70), StageCand("a phillips screwdriver", 290)},
      AnswerKind::kChoice);
  EXPECT_THAT(Picks("the flat one", drivers, nullptr), ElementsAre(0));
  const AnswerContext hammers = StageContext(
      "the hammer", {StageCand("a rusty hammer", 90), StageCand("a new hammer", 330)},
      AnswerKind::kChoice);
  EXPECT_THAT(Picks("the newer one", hammers, nullptr), ElementsAre(1));
  const AnswerContext benches = StageContext(
      "the hammer",
      {StageCand("a hammer on the workbench", 60), StageCand("a hammer on the pegboard", 480)},
      AnswerKind::kChoice);
  EXPECT_THAT(Picks("the one on the bench", benches, nullptr), ElementsAre(0));
  const AnswerContext two = StageContext(
      "the screwdriver",
      {StageCand("a flathead screwdriver", 70), StageCand("a flatblade screwdriver", 290)},
      AnswerKind::kChoice);
  EXPECT_THAT(Picks("the flat one", two, nullptr), ElementsAre(0, 1));
}

}  // namespace
}  // namespace dialogue
