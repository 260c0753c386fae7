// The grounding pipeline: pruning, the paper's suppression with merging
// (ttr-paper), the seven state rules, the variants and the robustness of the
// input checks. Object identity (ttr) is in identity_test.cc.
#include "services/grounding/grounder.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_format.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/grounding/matching.h"
#include "services/grounding/similarity.h"
#include "tests/grounding/phrase_builder.h"

namespace grounding {
namespace {

using common::Attribute;
using common::AttributeKind;
using grounding_test::MakeRegion;
using grounding_test::Phrase;
using ::testing::HasSubstr;

ParamsByVariant Params(float alpha, float beta) {
  GroundingParams p;
  p.alpha = alpha;
  p.beta = beta;
  p.weights = {1.0f, 0.5f, 0.1f, 0.0f};
  ParamsByVariant all;
  all.fill(p);
  return all;
}

class GrounderTest : public ::testing::Test {
 protected:
  GroundResult Run(const std::string& arg, const std::string& classes,
                   const std::vector<Region>& regions, Variant v = Variant::kTtr) {
    auto r = grounder_.Ground(Phrase(arg, classes), regions, v);
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *r : GroundResult{};
  }
  BuiltinLexicon lexicon_;
  Grounder grounder_{&lexicon_, Params(0.3f, 0.5f)};
};

// --- DecideState, the rules of DESIGN.md section 3 over candidates. ---

Candidate Cand(std::vector<Attribute> attributes) {
  Candidate c;
  c.attributes = std::move(attributes);
  c.matches_argument = true;
  return c;
}
const Attribute kRed{"red", AttributeKind::kColour};
const Attribute kBlue{"blue", AttributeKind::kColour};
const Attribute kGreen{"green", AttributeKind::kColour};
const Attribute kPlastic{"plastic", AttributeKind::kMaterial};
const Attribute kCeramic{"ceramic", AttributeKind::kMaterial};

AmbiguityState Decide(const std::vector<Attribute>& arg, const std::vector<Candidate>& cands,
                      int* grounded = nullptr) {
  std::vector<int> matching;
  for (size_t i = 0; i < cands.size(); ++i) matching.push_back(static_cast<int>(i));
  int g = -2;
  std::string reason;
  const AmbiguityState s = DecideState(arg, cands, matching, &g, &reason);
  EXPECT_FALSE(reason.empty());
  if (grounded) *grounded = g;
  return s;
}

TEST(PrunedNoteTest, PrintsAsPrintfDoes) {
  // Ties (x.5 thousandths, exact in binary) round to even, as glibc's printf.
  for (float v : {0.0625f, -0.0625f, 0.1875f, 0.5f, -0.0f, 0.0f, -0.0004f, 0.9995f, 1.0f, -1.0f,
                  0.42f, 0.123456f, 12.3456f, -3.0005f}) {
    EXPECT_EQ(PrunedNote(v, 0.42f), absl::StrFormat("f=%.3f <= alpha=%.3f", v, 0.42f)) << v;
  }
  uint32_t state = 12345;
  for (int i = 0; i < 200000; ++i) {
    state = state * 1664525u + 1013904223u;
    const float v = static_cast<float>(static_cast<int32_t>(state)) / 2147483648.0f * 1.5f;
    ASSERT_EQ(PrunedNote(v, -v), absl::StrFormat("f=%.3f <= alpha=%.3f", v, -v)) << v;
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(PrunedNote(nan, 0.5f), absl::StrFormat("f=%.3f <= alpha=%.3f", nan, 0.5f));
}

TEST(DecideStateTest, NoCandidateIsNotFound) {
  int g = 0;
  std::string reason;
  EXPECT_EQ(DecideState({kRed}, {}, {}, &g, &reason), AmbiguityState::kNF);
  EXPECT_EQ(g, -1);
}

TEST(DecideStateTest, OneCandidateWithoutAskedAttributes) {
  int g = -2;
  EXPECT_EQ(Decide({}, {Cand({})}, &g), AmbiguityState::kNQ);
  EXPECT_EQ(g, 0);
  EXPECT_EQ(Decide({}, {Cand({kRed})}, &g), AmbiguityState::kIMA);
  EXPECT_EQ(g, -1);
}

TEST(DecideStateTest, OneCandidateWithAskedAttributes) {
  EXPECT_EQ(Decide({kRed}, {Cand({kRed, kPlastic})}), AmbiguityState::kNQ);
  EXPECT_EQ(Decide({kRed}, {Cand({kBlue})}), AmbiguityState::kAM);
  EXPECT_EQ(Decide({kRed}, {Cand({kPlastic})}), AmbiguityState::kANF);  // Colour unknown.
  EXPECT_EQ(Decide({kRed}, {Cand({})}), AmbiguityState::kANF);
  EXPECT_EQ(Decide({kPlastic}, {Cand({kCeramic, kRed})}), AmbiguityState::kAM);
  EXPECT_EQ(Decide({kRed}, {Cand({{"red and white", AttributeKind::kColour}})}), AmbiguityState::kNQ);
  EXPECT_EQ(Decide({{"white", AttributeKind::kColour}}, {Cand({{"red and white", AttributeKind::kColour}})}),
            AmbiguityState::kNQ);
}

TEST(DecideStateTest, SeveralCandidatesWithoutAskedAttributes) {
  EXPECT_EQ(Decide({}, {Cand({kRed}), Cand({kBlue})}), AmbiguityState::kAA);
  EXPECT_EQ(Decide({}, {Cand({}), Cand({})}), AmbiguityState::kAOA);
  EXPECT_EQ(Decide({}, {Cand({kRed}), Cand({kRed})}), AmbiguityState::kAOA);
  // A caption that singles one out by an attribute tells them apart (GUIDELINES.md 4).
  EXPECT_EQ(Decide({}, {Cand({kRed}), Cand({})}), AmbiguityState::kAA);
}

TEST(DecideStateTest, SeveralCandidatesWithAskedAttributes) {
  int g = -2;
  EXPECT_EQ(Decide({kRed}, {Cand({kBlue}), Cand({kRed})}, &g), AmbiguityState::kNQ);
  EXPECT_EQ(g, 1);
  // Several match: told apart by their other attributes -> AA, else AOA.
  EXPECT_EQ(Decide({kRed}, {Cand({kRed, kPlastic}), Cand({kRed, kCeramic})}), AmbiguityState::kAA);
  EXPECT_EQ(Decide({kRed}, {Cand({kRed}), Cand({kRed})}), AmbiguityState::kAOA);
  // None matches: the test on all candidates.
  EXPECT_EQ(Decide({kGreen}, {Cand({kRed}), Cand({kBlue})}), AmbiguityState::kAA);
  EXPECT_EQ(Decide({kGreen}, {Cand({kBlue}), Cand({kBlue})}), AmbiguityState::kAOA);
  EXPECT_EQ(Decide({kGreen}, {Cand({}), Cand({})}), AmbiguityState::kAOA);
}

TEST(DecideStateTest, TheAskedTypeChoosesAmongSeveralBeforeTheOtherAttributes) {
  const Attribute street{"street", AttributeKind::kType};
  const Attribute desk{"desk", AttributeKind::kType};
  int g = -2;
  // One lamp of the asked type: the one-candidate rules on it.
  EXPECT_EQ(Decide({street}, {Cand({street}), Cand({})}, &g), AmbiguityState::kNQ);
  EXPECT_EQ(g, 0);
  EXPECT_EQ(Decide({kRed, street}, {Cand({street}), Cand({kRed})}), AmbiguityState::kANF);
  EXPECT_EQ(Decide({kRed, street}, {Cand({street, kBlue}), Cand({kRed})}), AmbiguityState::kAM);
  // Several of the asked type: the asked attributes among those.
  EXPECT_EQ(Decide({kRed, street}, {Cand({street, kBlue}), Cand({street, kRed}), Cand({kRed, desk})}, &g),
            AmbiguityState::kNQ);
  EXPECT_EQ(g, 1);
  // None seen with the type: every candidate counts.
  EXPECT_EQ(Decide({kRed, street}, {Cand({kBlue}), Cand({kRed})}, &g), AmbiguityState::kNQ);
  EXPECT_EQ(g, 1);
}

// --- The pipeline. ---

// The description memo is keyed by the caption's text and checked against its
// words: the same text annotated another way is described again, not recalled.
TEST_F(GrounderTest, SameCaptionAnnotatedTwoWaysIsDescribedEachWay) {
  const std::vector<Region> as_cup = {MakeRegion(0, 0, 50, 50, "a red cup", "xao")};
  GroundResult first = Run("the cup", "xo", as_cup);
  EXPECT_EQ(first.descriptions_computed + first.descriptions_memoized, 1);
  GroundResult again = Run("the cup", "xo", as_cup);
  EXPECT_EQ(again.descriptions_memoized, 1);
  ASSERT_EQ(again.candidates.size(), 1u);
  EXPECT_EQ(again.candidates[0].object_head, "cup");
  // "red" read as the object and "cup" as an attribute: another description.
  std::vector<Region> other = {MakeRegion(0, 0, 50, 50, "a red cup", "xoa")};
  GroundResult changed = Run("the red", "xo", other);
  EXPECT_EQ(changed.descriptions_memoized, 0);
  ASSERT_EQ(changed.candidates.size(), 1u);
  EXPECT_EQ(changed.candidates[0].object_head, "red");
}

TEST_F(GrounderTest, ZeroRegionsIsNotFound) {
  const GroundResult r = Run("the red cup", "xao", {});
  EXPECT_EQ(r.state, AmbiguityState::kNF);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.grounded_index, -1);
}

TEST_F(GrounderTest, MergesDisjointAttributesOfOverlappingProposals) {
  const std::vector<Region> regions = {MakeRegion(10, 10, 100, 100, "a red cup", "xao"),
                                       MakeRegion(12, 8, 100, 104, "a plastic mug", "xao")};
  const GroundResult r = Run("the cup", "xo", regions, Variant::kTtrPaper);
  ASSERT_EQ(r.candidates.size(), 1u);
  const Candidate& c = r.candidates[0];
  EXPECT_EQ(c.region_indices.size(), 2u);
  EXPECT_EQ(AttributeSetKey(c.attributes), "plastic,red");
  // Union of [10,10,100,100] and [12,8,100,104].
  EXPECT_FLOAT_EQ(c.box.x, 10);
  EXPECT_FLOAT_EQ(c.box.y, 8);
  EXPECT_FLOAT_EQ(c.box.w, 102);
  EXPECT_FLOAT_EQ(c.box.h, 104);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  bool traced = false;
  for (const TraceEntry& t : r.trace) {
    if (t.action == "merged") {
      traced = true;
      EXPECT_EQ(t.into_candidate, 0);
      EXPECT_GT(t.iou, 0.5f);
      EXPECT_GT(t.pair_similarity, 0.3f);
    }
  }
  EXPECT_TRUE(traced);
  // Without suppression the same scene looks like two cups told apart.
  EXPECT_EQ(Run("the cup", "xo", regions, Variant::kSwi).state, AmbiguityState::kAA);
}

TEST_F(GrounderTest, KeepsDistantInstancesApart) {
  const std::vector<Region> regions = {MakeRegion(10, 10, 50, 50, "a red cup", "xao"),
                                       MakeRegion(300, 10, 50, 50, "a blue cup", "xao")};
  const GroundResult r = Run("the cup", "xo", regions);
  EXPECT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.state, AmbiguityState::kAA);
  const GroundResult red = Run("the red cup", "xao", regions);
  EXPECT_EQ(red.state, AmbiguityState::kNQ);
  ASSERT_GE(red.grounded_index, 0);
  EXPECT_EQ(red.candidates[red.grounded_index].attributes[0].text, "red");
}

TEST_F(GrounderTest, IouCutoffIsStrict) {
  // IoU([0,0,10,10], [0,0,10,8]) = 80 / 100 = 0.8.
  const std::vector<Region> regions = {MakeRegion(0, 0, 10, 10, "a red cup", "xao"),
                                       MakeRegion(0, 0, 10, 8, "a red cup", "xao")};
  ASSERT_FLOAT_EQ(IoU(regions[0].box, regions[1].box), 0.8f);
  auto at = Params(0.3f, 0.8f)[0];
  auto below = Params(0.3f, 0.79f)[0];
  auto r1 = grounder_.Ground(Phrase("the cup", "xo"), regions, Variant::kTtrPaper, &at);
  auto r2 = grounder_.Ground(Phrase("the cup", "xo"), regions, Variant::kTtrPaper, &below);
  ASSERT_TRUE(r1.ok() && r2.ok());
  EXPECT_EQ(r1->candidates.size(), 2u);
  EXPECT_EQ(r1->state, AmbiguityState::kAOA);
  EXPECT_EQ(r2->candidates.size(), 1u);
  EXPECT_EQ(r2->state, AmbiguityState::kIMA);
}

TEST_F(GrounderTest, AlphaCutoffIsStrict) {
  const auto arg = Phrase("the cup", "xo");
  const std::vector<Region> regions = {MakeRegion(0, 0, 10, 10, "a red cup", "xao")};
  std::vector<float> a = SwiVector(arg, Params(0, 0)[0].weights);
  std::vector<float> c = SwiVector(regions[0].caption, Params(0, 0)[0].weights);
  Normalise(&a);
  Normalise(&c);
  const float f = Dot(a, c);
  auto at = Params(f, 0.5f)[0];
  auto below = Params(std::nextafter(f, 0.0f), 0.5f)[0];
  auto pruned = grounder_.Ground(arg, regions, Variant::kTtrPaper, &at);
  auto kept = grounder_.Ground(arg, regions, Variant::kTtrPaper, &below);
  ASSERT_TRUE(pruned.ok() && kept.ok());
  EXPECT_EQ(pruned->state, AmbiguityState::kNF);
  EXPECT_EQ(pruned->trace[0].action, "pruned");
  EXPECT_THAT(pruned->trace[0].note, HasSubstr("alpha"));
  EXPECT_EQ(kept->state, AmbiguityState::kIMA);
}

TEST_F(GrounderTest, OverlappingOtherObjectIsSuppressedNotMerged) {
  // Same box, similar wording, different object: removed without merging its attributes.
  const std::vector<Region> regions = {MakeRegion(0, 0, 100, 100, "a red cup", "xao"),
                                       MakeRegion(0, 0, 100, 100, "a red bottle", "xao")};
  auto params = Params(0.1f, 0.5f)[0];
  auto r = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtrPaper, &params);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->candidates.size(), 1u);
  EXPECT_EQ(r->candidates[0].region_indices.size(), 1u);
  bool suppressed = false;
  for (const auto& t : r->trace) suppressed |= t.action == "suppressed";
  EXPECT_TRUE(suppressed);
}

TEST_F(GrounderTest, LandmarkAttributesStayWithTheLandmark) {
  const GroundResult r = Run("the cup", "xo", {MakeRegion(0, 0, 50, 50, "a cup on a wooden table", "xoxxal")});
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_TRUE(r.candidates[0].attributes.empty());
  EXPECT_EQ(r.state, AmbiguityState::kNQ);
}

// Issue 13: "dark blue" and "dark red" share a shade, not a colour.
TEST_F(GrounderTest, DarkBlueIsNotDarkRed) {
  const GroundResult r =
      Run("the dark blue mug", "xaao", {MakeRegion(0, 0, 50, 50, "a dark red mug", "xaao")});
  EXPECT_EQ(r.state, AmbiguityState::kAM);
  const GroundResult same =
      Run("the dark blue mug", "xaao", {MakeRegion(0, 0, 50, 50, "a dark blue cup", "xaao")});
  EXPECT_EQ(same.state, AmbiguityState::kNQ);
  const GroundResult unsure =
      Run("the dark blue mug", "xaao", {MakeRegion(0, 0, 50, 50, "a blue mug", "xao")});
  EXPECT_EQ(unsure.state, AmbiguityState::kNQ);
}

TEST_F(GrounderTest, SynonymCaptionsNameTheArgument) {
  const GroundResult r = Run("the red cup", "xao", {MakeRegion(0, 0, 50, 50, "a blue mug", "xao")});
  EXPECT_EQ(r.state, AmbiguityState::kAM);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_TRUE(r.candidates[0].matches_argument);
}

// "tv" and "television" have unrelated toy vectors: without the argument's object
// vector standing in for the caption's, the caption would fall below alpha.
TEST_F(GrounderTest, SynonymCaptionIsNotPrunedByItsOwnWordVector) {
  const std::vector<Region> regions = {MakeRegion(0, 0, 50, 50, "a black television", "xao"),
                                       MakeRegion(2, 2, 48, 48, "the tv", "xo")};
  ASSERT_LT(Cosine(grounding_test::WordVector("tv"), grounding_test::WordVector("television")),
            0.3f);
  const GroundResult r = Run("the tv", "xo", regions);
  ASSERT_EQ(r.candidates.size(), 1u);  // Both proposals merged into one object.
  EXPECT_TRUE(r.candidates[0].matches_argument);
  EXPECT_EQ(r.candidates[0].region_indices.size(), 2u);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);  // "black" was not asked for.
}

TEST_F(GrounderTest, MeteorRunsWithoutVectors) {
  Region region;
  region.box = {0, 0, 10, 10};
  region.caption = Phrase("a red cup", "xao", /*with_vectors=*/false);
  auto r = grounder_.Ground(Phrase("the red cup", "xao", false), {region}, Variant::kMeteor);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->state, AmbiguityState::kNQ);
  auto swi = grounder_.Ground(Phrase("the red cup", "xao", false), {region}, Variant::kSwi);
  EXPECT_EQ(swi.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(swi.status().message(), HasSubstr("class_vectors"));
}

// --- Robustness. ---

TEST_F(GrounderTest, RejectsDegenerateAndNegativeBoxes) {
  for (const Box& b : {Box{0, 0, 0, 10}, Box{0, 0, 10, 0}, Box{0, 0, -5, 10}, Box{0, 0, 10, -1}}) {
    Region r = MakeRegion(0, 0, 10, 10, "a cup", "xo");
    r.box = b;
    auto result = grounder_.Ground(Phrase("the cup", "xo"), {MakeRegion(0, 0, 5, 5, "a cup", "xo"), r},
                                   Variant::kTtr);
    EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(result.status().message(), HasSubstr("regions[1].region.box"));
  }
  Region r = MakeRegion(0, 0, 10, 10, "a cup", "xo");
  r.box.x = std::numeric_limits<float>::infinity();
  EXPECT_EQ(grounder_.Ground(Phrase("the cup", "xo"), {r}, Variant::kTtr).status().code(),
            absl::StatusCode::kInvalidArgument);
  // A box partly outside the image (negative x) is still a box.
  EXPECT_TRUE(grounder_.Ground(Phrase("the cup", "xo"), {MakeRegion(-5, -5, 20, 20, "a cup", "xo")},
                               Variant::kTtr).ok());
}

TEST_F(GrounderTest, RejectsNanAndInfiniteScores) {
  for (float s : {std::nanf(""), std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity()}) {
    Region r = MakeRegion(0, 0, 10, 10, "a cup", "xo", s);
    auto result = grounder_.Ground(Phrase("the cup", "xo"), {r}, Variant::kTtr);
    EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(result.status().message(), HasSubstr("regions[0].region.score"));
  }
  // Unbounded but finite logits are fine.
  EXPECT_TRUE(grounder_.Ground(Phrase("the cup", "xo"), {MakeRegion(0, 0, 10, 10, "a cup", "xo", -1e30f)},
                               Variant::kTtr).ok());
}

// 10,000 cups with boxes side by side: every stage loops over all of them.
std::vector<Region> ManyCups() {
  std::vector<Region> regions;
  for (int i = 0; i < 10000; ++i) {
    regions.push_back(MakeRegion(static_cast<float>((i % 100) * 12),
                                 static_cast<float>((i / 100) * 12), 10, 10, "a red cup", "xao"));
  }
  return regions;
}

TEST_F(GrounderTest, StopsWithTheStatusItsStopGivesWithinAFewHundredRegions) {
  const std::vector<Region> regions = ManyCups();
  int checks = 0;
  const common::Stop stop([&checks]() -> absl::Status {
    return ++checks > 3 ? absl::DeadlineExceededError("Ground: the caller's deadline passed")
                        : absl::OkStatus();
  });
  auto r = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr, nullptr, stop);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(r.status().message(), "Ground: the caller's deadline passed");
  EXPECT_EQ(checks, 4);  // It stopped at the first check that said so.

  const common::Stop cancelled([] { return absl::CancelledError("Ground: cancelled by the caller"); });
  EXPECT_EQ(grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr, nullptr, cancelled)
                .status()
                .code(),
            absl::StatusCode::kCancelled);
}

TEST_F(GrounderTest, AStopThatNeverSaysStopChangesNothing) {
  const std::vector<Region> regions = ManyCups();
  int checks = 0;
  const common::Stop stop([&checks] {
    ++checks;
    return absl::OkStatus();
  });
  auto with = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr, nullptr, stop);
  auto without = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr);
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_EQ(with->state, without->state);
  EXPECT_EQ(with->candidates.size(), without->candidates.size());
  EXPECT_GE(checks, 10000 / 256);  // Looked at least once per 256 regions of a stage.
}

TEST_F(GrounderTest, AcceptsTenThousandRegionsAndRejectsMore) {
  std::vector<Region> regions;
  const Region proto = MakeRegion(0, 0, 10, 10, "a white plate", "xao");
  for (int i = 0; i < 10000; ++i) {
    Region r = proto;
    r.box.x = static_cast<float>((i % 100) * 12);
    r.box.y = static_cast<float>((i / 100) * 12);
    regions.push_back(r);
  }
  regions[5000] = MakeRegion(600, 600, 10, 10, "a red cup", "xao");
  auto ok = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr);
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->state, AmbiguityState::kNQ);
  regions.push_back(proto);
  auto too_many = grounder_.Ground(Phrase("the red cup", "xao"), regions, Variant::kTtr);
  EXPECT_EQ(too_many.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(too_many.status().message(), HasSubstr("10000"));
}

TEST_F(GrounderTest, SkipsEmptyCaptionsAndToleratesNonAsciiOnes) {
  Region empty;
  empty.box = {0, 0, 10, 10};
  std::vector<Region> regions = {empty, MakeRegion(0, 0, 10, 10, "une tasse rouge café", "xoax"),
                                 MakeRegion(50, 50, 10, 10, "a red cup", "xao")};
  const GroundResult r = Run("the red cup", "xao", regions);
  EXPECT_EQ(r.state, AmbiguityState::kNQ);
  bool skipped = false;
  for (const auto& t : r.trace) skipped |= t.region_index == 0 && t.note == "empty caption";
  EXPECT_TRUE(skipped);
}

TEST_F(GrounderTest, RejectsAnArgumentWithNoObjectWord) {
  auto r = grounder_.Ground(Phrase("the red one", "xax"), {MakeRegion(0, 0, 10, 10, "a red cup", "xao")},
                            Variant::kTtr);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("argument"));
  // An unlabelled noun is still an object word.
  common::AnnotatedPhrase noun = Phrase("the cup", "xx");
  noun.tokens[1].pos = "n";
  EXPECT_TRUE(grounder_.Ground(noun, {MakeRegion(0, 0, 10, 10, "a cup", "xo")}, Variant::kTtr).ok());
}

TEST_F(GrounderTest, RejectsMismatchedOrNonFiniteVectors) {
  Region r = MakeRegion(0, 0, 10, 10, "a cup", "xo");
  r.caption.class_vectors[0].push_back(1.0f);
  auto bad_dim = grounder_.Ground(Phrase("the cup", "xo"), {r}, Variant::kTtr);
  EXPECT_EQ(bad_dim.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad_dim.status().message(), HasSubstr("regions[0].caption.class_vectors"));
  Region nan = MakeRegion(0, 0, 10, 10, "a cup", "xo");
  nan.caption.class_vectors[0][3] = std::nanf("");
  EXPECT_EQ(grounder_.Ground(Phrase("the cup", "xo"), {nan}, Variant::kTtr).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST_F(GrounderTest, CandidatesAreSortedByScore) {
  const std::vector<Region> regions = {MakeRegion(0, 0, 10, 10, "a cup on the table", "xoxxl"),
                                       MakeRegion(100, 0, 10, 10, "a red cup", "xao"),
                                       MakeRegion(200, 0, 10, 10, "the red cup", "xao")};
  const GroundResult r = Run("the red cup", "xao", regions, Variant::kSwi);
  for (size_t i = 1; i < r.candidates.size(); ++i) {
    EXPECT_GE(r.candidates[i - 1].score, r.candidates[i].score);
  }
}

}  // namespace
}  // namespace grounding

namespace grounding {
namespace {

TEST(DescribeObjectTest, FoldsKnownCompoundsButKeepsMaterials) {
  const BuiltinLexicon lexicon;
  // "toilet" labelled attribute: the compound toilet_paper is known, so it is the name.
  ObjectDescription d = DescribeObject(grounding_test::Phrase("a toilet paper", "xao"), lexicon);
  EXPECT_EQ(d.object.head, "paper");
  EXPECT_EQ(d.object.modifier, "toilet");
  ASSERT_EQ(d.attributes.size(), 1u);  // The modifier as the object's type.
  EXPECT_EQ(d.attributes[0].text, "toilet");
  EXPECT_EQ(d.attributes[0].kind, AttributeKind::kType);
  // A material stays an attribute even when labelled object.
  d = DescribeObject(grounding_test::Phrase("a wicker basket", "xoo"), lexicon);
  EXPECT_EQ(d.object.head, "basket");
  EXPECT_EQ(d.object.modifier, "");
  ASSERT_EQ(d.attributes.size(), 1u);
  EXPECT_EQ(d.attributes[0].kind, common::AttributeKind::kMaterial);
}

TEST(DescribeObjectTest, DropsModifiersOfNoKnownKind) {
  const BuiltinLexicon lexicon;
  const ObjectDescription d = DescribeObject(grounding_test::Phrase("a potted green plant", "xaao"), lexicon);
  ASSERT_EQ(d.attributes.size(), 1u);
  EXPECT_EQ(d.attributes[0].text, "green");
}

TEST(DescribeObjectTest, AnAttributeAfterADeterminerDescribesAnotherThing) {
  const BuiltinLexicon lexicon;
  // "white" and "cloth" (a material word) are the cloth's, not the table's.
  ObjectDescription d =
      DescribeObject(grounding_test::Phrase("the table has a white cloth", "xoxxaa"), lexicon);
  EXPECT_EQ(d.object.head, "table");
  EXPECT_TRUE(d.attributes.empty()) << AttributeSetKey(d.attributes);
  // Without a determiner the words after the head are the object's.
  d = DescribeObject(grounding_test::Phrase("the table is round and white", "xoxaxa"), lexicon);
  EXPECT_EQ(AttributeSetKey(d.attributes), "round,white");
}

TEST(DescribeObjectTest, AThingBeforeAPrepositionIsWhatTheCaptionIsAbout) {
  const BuiltinLexicon lexicon;
  // The labeller took the fruit for a colour and the plate for the object.
  ObjectDescription d = DescribeObject(grounding_test::Phrase("orange on plate", "aao"), lexicon);
  EXPECT_EQ(d.object.head, "orange");
  EXPECT_TRUE(d.attributes.empty());
  EXPECT_FALSE(NamesObject({"plate", ""}, d.object, lexicon));
  d = DescribeObject(grounding_test::Phrase("a small orange on the plate", "xaaxxo"), lexicon);
  EXPECT_EQ(d.object.head, "orange");
  ASSERT_EQ(d.attributes.size(), 1u);
  EXPECT_EQ(d.attributes[0].text, "small");
  // A landmark-labelled word is not read so ("red buses right headlight").
  d = DescribeObject(grounding_test::Phrase("red buses right headlight", "llxo"), lexicon);
  EXPECT_EQ(d.object.head, "headlight");
  // Nor a spatial word after the head.
  d = DescribeObject(grounding_test::Phrase("a red plate on the table", "xaoxxl"), lexicon);
  EXPECT_EQ(d.object.head, "plate");
}

TEST(DescribeObjectTest, WhatAnObjectHoldsNamesItsType) {
  const BuiltinLexicon lexicon;
  ObjectDescription d = DescribeObject(grounding_test::Phrase("a bowl of soup", "xoxa"), lexicon);
  EXPECT_EQ(d.object.head, "bowl");
  EXPECT_EQ(d.object.modifier, "soup");
  ASSERT_EQ(d.attributes.size(), 1u);
  EXPECT_EQ(d.attributes[0].kind, AttributeKind::kType);
  d = DescribeObject(grounding_test::Phrase("a glass of the water", "xoxxo"), lexicon);
  EXPECT_EQ(d.object.modifier, "water");
  // Not a landmark, a colour or a group word.
  EXPECT_EQ(DescribeObject(grounding_test::Phrase("window of a building", "oxxl"), lexicon).object.modifier, "");
  EXPECT_EQ(DescribeObject(grounding_test::Phrase("a cup of red", "xoxa"), lexicon).object.modifier, "");
}

TEST(ArgumentForGroundingTest, LandmarkLabelledGoalBecomesTheObject) {
  const common::AnnotatedPhrase goal = grounding_test::Phrase("to the blue chair", "xxll");
  const common::AnnotatedPhrase p = ArgumentForGrounding(goal);
  EXPECT_EQ(p.object_head, "chair");
  ASSERT_EQ(p.attributes.size(), 1u);
  EXPECT_EQ(p.attributes[0].text, "blue");
  EXPECT_TRUE(p.class_vectors[static_cast<int>(common::SemanticClass::kSpatialLandmark)].empty());
  // A phrase with an object is left alone.
  const common::AnnotatedPhrase cup = grounding_test::Phrase("the cup on the table", "xoxxl");
  EXPECT_EQ(ArgumentForGrounding(cup).object_head, "cup");
  EXPECT_EQ(ArgumentForGrounding(cup).landmark, "table");
}

TEST_F(GrounderTest, GroundsAGoalSpanLabelledAsLandmark) {
  const GroundResult r = Run("to the blue chair", "xxll",
                             {MakeRegion(0, 0, 100, 100, "a blue chair", "xao"),
                              MakeRegion(300, 0, 100, 100, "a red chair", "xao")});
  EXPECT_EQ(r.state, AmbiguityState::kNQ);
}

}  // namespace
}  // namespace grounding
