// Specification of resolution against the candidates and the scene.
#include "services/dialogue/resolve.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/dialogue/stage_test_util.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;

// Three cups left to right; a plate under the left one, a laptop beside the
// right one, a book behind the middle one.
AnswerContext Scene() {
  std::vector<Candidate> cups = {StageCand("a red cup", 100, 200, 40, 50),
                                 StageCand("a white cup", 300, 200, 40, 50),
                                 StageCand("a blue cup", 500, 200, 40, 50)};
  std::vector<Region> scene = {{{90, 245, 80, 20}, "a plate"},
                               {{560, 170, 70, 80}, "an open laptop"},
                               {{290, 150, 60, 80}, "a book"}};
  return StageContext("the cup", cups, AnswerKind::kChoice, scene);
}

Resolution Res(const std::string& reply, const AnswerContext& ctx = Scene()) {
  std::vector<std::string> tokens = Toks(reply);
  CueTags tags = TagCues(tokens, ctx);
  return Resolve(FindReferences(tokens, tags, ctx), ctx, RelationOptions());
}

TEST(ResolveTest, AttributesNarrowToTheBestMatch) {
  EXPECT_THAT(Res("the white one").remaining, ElementsAre(1));
  EXPECT_THAT(Res("the red cup").remaining, ElementsAre(0));
}

TEST(ResolveTest, PositionsAndOrdinalsPickAmongTheRest) {
  EXPECT_THAT(Res("the one on the right").remaining, ElementsAre(2));
  EXPECT_THAT(Res("the middle one").remaining, ElementsAre(1));
  EXPECT_THAT(Res("the first one").remaining, ElementsAre(0));
  EXPECT_THAT(Res("the last").remaining, ElementsAre(2));
}

TEST(ResolveTest, RelationsToSceneRegions) {
  Resolution r = Res("the one next to the laptop");
  EXPECT_THAT(r.remaining, ElementsAre(2));
  EXPECT_TRUE(r.landmark_in_scene);
  EXPECT_THAT(Res("the one on the plate").remaining, ElementsAre(0));
  EXPECT_THAT(Res("the cup in front of the book").remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one by the computer").remaining, ElementsAre(2));  // laptop ~ computer
}

// Several candidates stand near the laptop by their boxes; the one whose
// caption names it is the one meant.
TEST(ResolveTest, ACaptionNamingTheLandmarkNarrowsWhatTheBoxesLeave) {
  std::vector<Candidate> books = {StageCand("a notebook", 170, 295, 92, 62),
                                  StageCand("a notebook next to the laptop", 320, 300, 88, 58),
                                  StageCand("a notebook", 470, 290, 95, 64)};
  std::vector<Region> scene = {{{170, 295, 92, 62}, "a notebook"},
                               {{320, 300, 88, 58}, "a notebook next to the laptop"},
                               {{470, 290, 95, 64}, "a notebook"},
                               {{300, 170, 150, 110}, "a laptop"}};
  const AnswerContext ctx = StageContext("the notebook", books, AnswerKind::kChoice, scene);
  EXPECT_THAT(Res("the one by the laptop", ctx).remaining, ElementsAre(1));
}

// "second from the window" counts from the landmark, not from a side.
TEST(ResolveTest, OrdinalsCountFromALandmark) {
  std::vector<Candidate> glasses = {StageCand("a glass", 150, 200, 45, 70),
                                    StageCand("a glass", 300, 205, 45, 68),
                                    StageCand("a glass", 450, 200, 46, 70)};
  std::vector<Region> scene = {{{560, 40, 80, 250}, "a window"}};
  const AnswerContext ctx = StageContext("the glass", glasses, AnswerKind::kChoice, scene);
  // No door: the count says nothing.
  const std::vector<std::pair<const char*, std::vector<int>>> cases = {
      {"second from the window", {1}}, {"the first one from the window", {2}},
      {"second from the left", {1}}, {"second from the door", {0, 1, 2}}};
  for (const auto& [reply, want] : cases) EXPECT_EQ(Res(reply, ctx).remaining, want) << reply;
}

TEST(ResolveTest, ClosestToAndFurthestFromPickByDistance) {
  // A door between two jackets, nearer the right one; both are "near" it.
  std::vector<Candidate> jackets = {StageCand("a leather jacket", 20, 60, 160, 260),
                                    StageCand("a denim jacket", 410, 70, 160, 250)};
  std::vector<Region> scene = {{{230, 0, 150, 470}, "a door"}};
  const AnswerContext ctx = StageContext("the jacket", jackets, AnswerKind::kChoice, scene);
  EXPECT_THAT(Res("the one closest to the door", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("nearest the door", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one furthest from the door", ctx).remaining, ElementsAre(0));
  // Equally far: nothing is settled.
  std::vector<Candidate> even = {StageCand("a jacket", 20, 60, 160, 260),
                                 StageCand("a jacket", 430, 60, 160, 260)};
  const AnswerContext tie = StageContext("the jacket", even, AnswerKind::kChoice, scene);
  EXPECT_THAT(Res("the one closest to the door", tie).remaining, ElementsAre(0, 1));
}

// A place phrase the boxes do not settle (the relation holds for none or for
// several, or "in" / "at", which they do not check) still means "near that":
// the candidate clearly nearest to the landmark; sides and near ties do not.
TEST(ResolveTest, APlacePhraseTheBoxesDoNotSettlePicksTheNearest) {
  std::vector<Candidate> keys = {StageCand("a key", 200, 400, 40, 20),
                                 StageCand("a key", 500, 150, 40, 20)};
  std::vector<Region> scene = {{{480, 120, 100, 70}, "a bowl"},
                               {{300, 150, 120, 100}, "a toolbox"}};
  const AnswerContext ctx = StageContext("the key", keys, AnswerKind::kChoice, scene);
  Resolution in = Res("the one in the bowl", ctx);
  EXPECT_THAT(in.remaining, ElementsAre(1));
  EXPECT_TRUE(in.landmark_in_scene);
  EXPECT_THAT(Res("the one at the bowl", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one away from the bowl", ctx).remaining, ElementsAre(0));
  EXPECT_THAT(Res("the one further from the bowl", ctx).remaining, ElementsAre(0));
  // In front of the toolbox by no box (neither touches it): the nearer one.
  std::vector<Candidate> hammers = {StageCand("a hammer", 90, 330, 170, 60),
                                    StageCand("a hammer", 330, 330, 170, 60)};
  std::vector<Region> bench = {{{300, 150, 250, 150}, "a toolbox"}};
  const AnswerContext work = StageContext("the hammer", hammers, AnswerKind::kChoice, bench);
  EXPECT_THAT(Res("the one in front of the toolbox", work).remaining, ElementsAre(1));
  // A side says nothing of distance; two as near as each other settle nothing.
  EXPECT_THAT(Res("the one left of the toolbox", work).remaining, ElementsAre(0));
  std::vector<Region> middle = {{{270, 150, 20, 20}, "a toolbox"}};
  const AnswerContext tie = StageContext("the hammer", hammers, AnswerKind::kChoice, middle);
  Resolution even = Res("the one in the toolbox", tie);
  EXPECT_THAT(even.remaining, ElementsAre(0, 1));
  EXPECT_FALSE(even.landmark_in_scene);
}

TEST(ResolveTest, BehindAndOnAreOneLookInTwoDimensions) {
  // The right stapler's box lies wholly inside the monitor's: the boxes say
  // "on", the person says "behind".
  std::vector<Candidate> staplers = {StageCand("a stapler", 150, 280, 100, 50),
                                     StageCand("a stapler", 460, 170, 90, 45)};
  std::vector<Region> scene = {{{380, 60, 230, 180}, "a monitor"}};
  const AnswerContext ctx = StageContext("the stapler", staplers, AnswerKind::kChoice, scene);
  EXPECT_THAT(Res("the one behind the monitor", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one on the monitor", ctx).remaining, ElementsAre(1));
}

TEST(ResolveTest, ANegatedLandmarkExcludesWhatTheBoxesShowThere) {
  Resolution r = Res("not the one next to the laptop");
  EXPECT_THAT(r.excluded, ElementsAre(2));
  EXPECT_THAT(Res("the one that isn't on the plate").excluded, ElementsAre(0));
}

TEST(ResolveTest, BetweenTwoLandmarks) {
  std::vector<Candidate> cups = {StageCand("a cup", 100), StageCand("a cup", 300),
                                 StageCand("a cup", 500)};
  std::vector<Region> scene = {{{180, 200, 60, 50}, "a plate"}, {{380, 200, 60, 50}, "a book"}};
  const AnswerContext ctx = StageContext("the cup", cups, AnswerKind::kChoice, scene);
  EXPECT_THAT(Res("the one between the plate and the book", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one between the book and the plate", ctx).remaining, ElementsAre(1));
}

TEST(ResolveTest, ALandmarkMissingFromTheSceneDoesNotSettleIt) {
  Resolution r = Res("the one next to the sink");
  EXPECT_FALSE(r.landmark_in_scene);
  EXPECT_THAT(r.remaining, ElementsAre(0, 1, 2));
}

TEST(ResolveTest, WithoutASceneTheCaptionNamesTheLandmark) {
  const AnswerContext ctx = StageContext(
      "the cup", {StageCand("a cup on the table", 10), StageCand("a cup on the shelf", 300)},
      AnswerKind::kChoice);
  Resolution r = Res("the one on the shelf", ctx);
  EXPECT_THAT(r.remaining, ElementsAre(1));
  EXPECT_FALSE(r.landmark_in_scene);
}

// Both captions have a lid; the one with more of the reply's words is meant.
TEST(ResolveTest, TheCaptionWithMostOfTheLandmarkWordsIsMeant) {
  const AnswerContext ctx = StageContext("the lunch box",
                                         {StageCand("a lunch box with a red lid", 10),
                                          StageCand("a lunch box with a blue lid", 300)},
                                         AnswerKind::kChoice);
  EXPECT_THAT(Res("the one with the blue lid", ctx).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one with the lid", ctx).remaining, ElementsAre(0, 1));
}

// How a box stands: the one clearly taller than wide is "upright" or "hanging",
// the one clearly wider than tall "lying"; when two stand alike, neither.
TEST(ResolveTest, UprightAndLyingByTheBoxes) {
  const AnswerContext ctx = StageContext("the hammer",
                                         {StageCand("a hammer", 60, 260, 130, 50),
                                          StageCand("a hammer", 250, 270, 125, 48),
                                          StageCand("a hammer", 480, 80, 60, 140)},
                                         AnswerKind::kChoice);
  EXPECT_THAT(Res("the hanging one", ctx).remaining, ElementsAre(2));
  EXPECT_THAT(Res("the one standing upright", ctx).remaining, ElementsAre(2));
  EXPECT_THAT(Res("the one lying down", ctx).remaining, ElementsAre(0, 1, 2));  // Two lie.
  const AnswerContext two = StageContext(
      "the hammer",
      {StageCand("a hammer", 60, 260, 130, 50), StageCand("a hammer", 480, 80, 60, 140)},
      AnswerKind::kChoice);
  EXPECT_THAT(Res("the one lying flat", two).remaining, ElementsAre(0));
  // "underneath", "above" with nothing after them are positions.
  const AnswerContext stack = StageContext(
      "the folder",
      {StageCand("a red folder", 60, 250, 180, 40), StageCand("a blue folder", 60, 300, 180, 40)},
      AnswerKind::kChoice);
  EXPECT_THAT(Res("the one underneath", stack).remaining, ElementsAre(1));
  EXPECT_THAT(Res("the one above", stack).remaining, ElementsAre(0));
}

TEST(ResolveTest, NegatedReferencesExclude) {
  EXPECT_THAT(Res("not the red one").excluded, ElementsAre(0));
  EXPECT_THAT(Res("not the one on the left").excluded, ElementsAre(0));
}

}  // namespace
}  // namespace dialogue
