// Specification of spatial relations from boxes (image coordinates, y down):
// each relation just inside and just outside its threshold, and which scene
// regions count as a candidate's landmarks.
#include "services/dialogue/relations.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;
using ::testing::Field;

const RelationOptions kOptions;

bool Rel(const Box& s, const Box& l, Relation r) { return HasRelation(s, l, r, kOptions); }

// Two 100x100 boxes side by side: the gap limit is 0.5 x mean width = 50.
TEST(RelationsTest, AThingWhollyInsideAMuchLargerFlatBoxLiesOnIt) {
  const Box clipboard{380, 200, 150, 120};
  EXPECT_TRUE(Rel({400, 255, 90, 25}, clipboard, Relation::kOn));   // A thermometer on it.
  EXPECT_FALSE(Rel({120, 250, 90, 25}, clipboard, Relation::kOn));  // Beside it.
  EXPECT_FALSE(Rel({390, 210, 130, 100}, clipboard, Relation::kOn)); // Nearly as large: not lying on it.
}

TEST(RelationsTest, BehindAllowsASmallGapAbove) {
  const Box board{250, 280, 200, 60};
  EXPECT_TRUE(Rel({300, 150, 70, 100}, board, Relation::kBehind));   // 30 px above it.
  EXPECT_FALSE(Rel({300, 40, 70, 100}, board, Relation::kBehind));   // Far above: not behind.
}

TEST(RelationsTest, NextToAllowsAGapOfHalfTheMeanWidth) {
  const Box subject{0, 0, 100, 100};
  EXPECT_TRUE(Rel(subject, {150, 0, 100, 100}, Relation::kNextTo));   // gap 50
  EXPECT_FALSE(Rel(subject, {151, 0, 100, 100}, Relation::kNextTo));  // gap 51
}

// The smaller height is 100, so at least 30 pixels of vertical overlap.
TEST(RelationsTest, NextToNeedsThirtyPercentVerticalOverlap) {
  const Box subject{0, 0, 100, 100};
  EXPECT_TRUE(Rel(subject, {110, 70, 100, 100}, Relation::kNextTo));   // overlap 30
  EXPECT_FALSE(Rel(subject, {110, 71, 100, 100}, Relation::kNextTo));  // overlap 29
}

TEST(RelationsTest, StackedBoxesAreNotNextToEachOther) {
  EXPECT_FALSE(Rel({0, 0, 100, 100}, {0, 50, 100, 100}, Relation::kNextTo));
}

TEST(RelationsTest, LeftOfNeedsTheCentreBeyondTheLeftEdge) {
  const Box landmark{100, 0, 100, 100};
  EXPECT_TRUE(Rel({0, 0, 199, 100}, landmark, Relation::kLeftOf));   // centre x 99.5
  EXPECT_FALSE(Rel({0, 0, 201, 100}, landmark, Relation::kLeftOf));  // centre x 100.5
  EXPECT_TRUE(Rel({300, 0, 100, 100}, landmark, Relation::kRightOf));
  EXPECT_FALSE(Rel({300, 0, 100, 100}, landmark, Relation::kLeftOf));
}

TEST(RelationsTest, LeftOfMustBeAtLeastAsFarSidewaysAsUpOrDown) {
  const Box landmark{100, 0, 100, 100};  // Centre (150, 50); the subject's centre x is 50.
  EXPECT_TRUE(Rel({0, 100, 100, 100}, landmark, Relation::kLeftOf));   // dy 100 = dx
  EXPECT_FALSE(Rel({0, 101, 100, 100}, landmark, Relation::kLeftOf));  // dy 101 > dx
}

// A table 200x100 with its top at y=100: a 40x40 cup rests on it when its bottom
// edge lies in [100 - 0.25 x 40, 100 + 0.25 x 100] = [90, 125].
TEST(RelationsTest, OnMeansTheBottomEdgeRestsInTheLandmarksTopBand) {
  const Box table{0, 100, 200, 100};
  EXPECT_TRUE(Rel({80, 50, 40, 40}, table, Relation::kOn));    // bottom 90
  EXPECT_FALSE(Rel({80, 49, 40, 40}, table, Relation::kOn));   // bottom 89: floating above
  EXPECT_TRUE(Rel({80, 85, 40, 40}, table, Relation::kOn));    // bottom 125
  EXPECT_FALSE(Rel({80, 86, 40, 40}, table, Relation::kOn));   // bottom 126: sunk in
}

TEST(RelationsTest, OnNeedsHalfTheSubjectOverTheLandmark) {
  const Box table{0, 100, 200, 100};
  EXPECT_TRUE(Rel({180, 60, 40, 40}, table, Relation::kOn));   // overlap 20 = 0.5 x 40
  EXPECT_FALSE(Rel({181, 60, 40, 40}, table, Relation::kOn));  // overlap 19
}

// Under a table 200x100 at the top of the image (centre y=50): the top edge at
// or below the centre line.
TEST(RelationsTest, UnderMeansTheTopEdgeBelowTheLandmarksCentre) {
  const Box table{0, 0, 200, 100};
  EXPECT_TRUE(Rel({80, 50, 40, 40}, table, Relation::kUnder));
  EXPECT_FALSE(Rel({80, 49, 40, 40}, table, Relation::kUnder));
  EXPECT_FALSE(Rel({300, 50, 40, 40}, table, Relation::kUnder));  // not below it
}

// A laptop 100x80 with its bottom at y=180; a 40x40 cup in front of it has a
// lower bottom edge, overlaps it by >= 0.2 x 40 = 8 pixels across and touches it.
TEST(RelationsTest, InFrontOfMeansALowerBottomEdgeOverlappingAcross) {
  const Box laptop{100, 100, 100, 80};
  EXPECT_TRUE(Rel({120, 150, 40, 40}, laptop, Relation::kInFrontOf));
  EXPECT_TRUE(Rel({120, 180, 40, 40}, laptop, Relation::kInFrontOf));   // touching
  EXPECT_FALSE(Rel({120, 181, 40, 40}, laptop, Relation::kInFrontOf));  // 1 pixel apart
  EXPECT_TRUE(Rel({192, 150, 40, 40}, laptop, Relation::kInFrontOf));   // overlap 8
  EXPECT_FALSE(Rel({193, 150, 40, 40}, laptop, Relation::kInFrontOf));  // overlap 7
  EXPECT_FALSE(Rel({120, 130, 40, 40}, laptop, Relation::kInFrontOf));  // bottom 170: higher
}

TEST(RelationsTest, BehindMeansAHigherBottomEdgeAndPartlyHidden) {
  const Box laptop{100, 100, 100, 80};
  EXPECT_TRUE(Rel({120, 90, 40, 60}, laptop, Relation::kBehind));    // bottom 150, inside
  EXPECT_FALSE(Rel({120, 30, 40, 60}, laptop, Relation::kBehind));   // bottom 90: not hidden
  EXPECT_FALSE(Rel({120, 50, 40, 60}, laptop, Relation::kBehind));   // bottom 110: on it
  EXPECT_FALSE(Rel({120, 150, 40, 40}, laptop, Relation::kBehind));  // in front
}

// Mean side of two 100x100 boxes is 100: a gap of up to 100 pixels is near.
TEST(RelationsTest, NearAllowsAGapOfTheMeanSide) {
  const Box subject{0, 0, 100, 100};
  EXPECT_TRUE(Rel(subject, {200, 0, 100, 100}, Relation::kNear));
  EXPECT_FALSE(Rel(subject, {201, 0, 100, 100}, Relation::kNear));
  EXPECT_TRUE(Rel(subject, {160, 180, 100, 100}, Relation::kNear));  // gaps 60, 80 -> 100
}

TEST(RelationsTest, BetweenTakesTheCentreBetweenTwoLandmarks) {
  const Box a{0, 0, 100, 100}, b{400, 0, 100, 100};
  EXPECT_TRUE(IsBetween({200, 0, 100, 100}, a, b));
  EXPECT_TRUE(IsBetween({200, 0, 100, 100}, b, a));
  EXPECT_FALSE(IsBetween({200, 200, 100, 100}, a, b));  // below both
  EXPECT_FALSE(IsBetween({500, 0, 100, 100}, a, b));    // beyond b
}

TEST(RelationsTest, NamesRoundTrip) {
  for (Relation r : {Relation::kNextTo, Relation::kLeftOf, Relation::kRightOf, Relation::kOn,
                     Relation::kUnder, Relation::kInFrontOf, Relation::kBehind, Relation::kNear,
                     Relation::kBetween}) {
    Relation back;
    ASSERT_TRUE(ParseRelation(RelationName(r), &back)) << RelationName(r);
    EXPECT_EQ(back, r);
  }
  Relation unused;
  EXPECT_FALSE(ParseRelation("atop", &unused));
}

Candidate Cand(const std::string& caption, const Box& box, std::vector<int> regions) {
  Candidate c;
  c.caption = caption;
  c.object_head = "cup";
  c.box = box;
  c.region_indices = std::move(regions);
  return c;
}

// Landmarks are other regions naming another object: not the candidates' own
// regions, not another cup, not a region without a head noun.
TEST(RelationsTest, LandmarksAreRegionsOfOtherObjects) {
  const std::vector<Candidate> candidates = {Cand("a red cup", {80, 220, 50, 60}, {0}),
                                             Cand("a white cup", {300, 215, 50, 62}, {1})};
  const std::vector<Region> scene = {{{80, 220, 50, 60}, "a red cup"},
                                     {{300, 215, 50, 62}, "a white cup"},
                                     {{370, 180, 160, 100}, "a silver laptop"},
                                     {{600, 200, 40, 40}, "a mug"},
                                     {{10, 10, 40, 40}, ""}};
  const std::vector<Landmark> white =
      FindLandmarks(candidates, 1, scene, RegionHeads(scene), kOptions);
  ASSERT_THAT(white, ElementsAre(Field(&Landmark::region, 2)));
  EXPECT_EQ(white[0].head, "laptop");
  EXPECT_EQ(white[0].relations,
            (std::vector<Relation>{Relation::kNextTo, Relation::kLeftOf, Relation::kNear}));
  const std::vector<Landmark> red =
      FindLandmarks(candidates, 0, scene, RegionHeads(scene), kOptions);
  ASSERT_THAT(red, ElementsAre(Field(&Landmark::region, 2)));
  EXPECT_EQ(red[0].relations, (std::vector<Relation>{Relation::kLeftOf}));
}

}  // namespace
}  // namespace dialogue
