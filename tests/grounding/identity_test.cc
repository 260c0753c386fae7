// Object identity (ttr): one candidate per physical object when people describe
// it several times, groups as evidence of several, type modifiers, scores.
#include "services/grounding/identity.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/grounding/grounder.h"
#include "tests/grounding/phrase_builder.h"

namespace grounding {
namespace {

using grounding_test::MakeRegion;
using grounding_test::Phrase;

class IdentityTest : public ::testing::Test {
 protected:
  IdentityTest() {
    GroundingParams p;
    p.alpha = 0.3f;
    p.beta = 0.5f;
    p.containment = 0.5f;
    p.min_score = 0.0f;
    p.weights = {1.0f, 0.5f, 0.1f, 0.0f};
    params_.fill(p);
  }
  GroundResult Run(const std::string& arg, const std::string& classes,
                   const std::vector<Region>& regions, Variant v = Variant::kTtr) {
    Grounder grounder(&lexicon_, params_);
    auto r = grounder.Ground(Phrase(arg, classes), regions, v);
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *r : GroundResult{};
  }
  BuiltinLexicon lexicon_;
  ParamsByVariant params_;
};

// Three people framed one bus differently (IoU < beta, but nested boxes).
std::vector<Region> OneBusThreeTimes() {
  return {MakeRegion(100, 100, 200, 100, "a red bus", "xao"),
          MakeRegion(110, 120, 60, 50, "the bus is long", "xoxa"),
          MakeRegion(90, 90, 260, 140, "red bus on the road", "aoxxl")};
}

TEST_F(IdentityTest, NestedDescriptionsAreOneObject) {
  const GroundResult r = Run("the bus", "xo", OneBusThreeTimes());
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  EXPECT_EQ(r.candidates[0].region_indices.size(), 3u);
  EXPECT_EQ(r.candidates[0].caption, "long red bus");
  // The paper's rule splits it (IoU of the small box is below beta).
  EXPECT_EQ(Run("the bus", "xo", OneBusThreeTimes(), Variant::kTtrPaper).state,
            AmbiguityState::kAA);
}

// A captioner unsure whether it sees a horse or a cow captions one box both ways.
TEST_F(IdentityTest, SameBoxWithTwoNamesIsOneObjectWithAnUncertainName) {
  const std::vector<Region> regions = {MakeRegion(100, 100, 200, 150, "a white cow", "xao"),
                                       MakeRegion(100, 100, 200, 150, "a white horse", "xao"),
                                       MakeRegion(100, 100, 200, 150, "white horse", "ao"),
                                       MakeRegion(400, 100, 80, 60, "a brown dog", "xao")};
  // Every caption relevant (alpha below any similarity), so the cow captions meet the horse's.
  params_[static_cast<int>(Variant::kTtr)].alpha = -1.0f;
  const GroundResult r = Run("the horse", "xo", regions);
  int on_box = 0;
  for (const Candidate& c : r.candidates) {
    if (c.box.x != 100) continue;
    ++on_box;
    EXPECT_EQ(c.region_indices.size(), 3u);
    ASSERT_EQ(c.other_heads.size(), 1u);
    EXPECT_EQ(c.object_head, "horse");  // the argument's name first: its captions rank higher
    EXPECT_EQ(c.other_heads[0], "cow");
    EXPECT_TRUE(c.matches_argument);
  }
  EXPECT_EQ(on_box, 1);
  EXPECT_EQ(r.state, AmbiguityState::kIMA) << StateName(r.state);
  // Boxes that are not the same box stay two objects when they name two.
  const std::vector<Region> apart = {MakeRegion(100, 100, 200, 150, "a white cow", "xao"),
                                     MakeRegion(120, 100, 200, 150, "a white horse", "xao")};
  EXPECT_EQ(Run("the horse", "xo", apart).candidates.size(), 2u);
}

TEST_F(IdentityTest, ContainmentCutoffIsStrict) {
  // The second box lies half inside the first: containment exactly 0.5.
  const std::vector<Region> regions = {MakeRegion(0, 0, 100, 100, "a cup", "xo"),
                                       MakeRegion(50, 0, 100, 100, "a cup", "xo")};
  params_[static_cast<int>(Variant::kTtr)].beta = 0.9f;
  params_[static_cast<int>(Variant::kTtr)].containment = 0.5f;
  EXPECT_EQ(Run("the cup", "xo", regions).candidates.size(), 2u);
  params_[static_cast<int>(Variant::kTtr)].containment = 0.49f;
  EXPECT_EQ(Run("the cup", "xo", regions).candidates.size(), 1u);
}

TEST_F(IdentityTest, ContradictingColoursAreTwoObjects) {
  const GroundResult r = Run("the car", "xo",
                             {MakeRegion(0, 0, 100, 60, "a blue car", "xao"),
                              MakeRegion(10, 5, 80, 50, "a red car", "xao")});
  EXPECT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.state, AmbiguityState::kAA);
}

TEST_F(IdentityTest, ColoursPeopleGiveOneThingDoNotSplitIt) {
  // IoU 0.67 (below the same-place 0.7): grey and silver are close colours
  // (data/lexicon/close_colours.tsv), so one car with both values.
  const std::vector<Region> car = {MakeRegion(0, 0, 100, 60, "a grey car", "xao"),
                                   MakeRegion(10, 5, 80, 50, "a silver car", "xao")};
  const GroundResult r = Run("the car", "xo", car);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  EXPECT_EQ(AttributeSetKey(r.candidates[0].attributes), "gray,silver");
  EXPECT_EQ(Run("the silver car", "xao", car).state, AmbiguityState::kNQ);
  // A many-coloured painting is also called by one of its colours.
  EXPECT_EQ(Run("the painting", "xo",
                {MakeRegion(0, 0, 100, 80, "a colorful painting", "xao"),
                 MakeRegion(10, 10, 60, 50, "a red painting", "xao")})
                .candidates.size(),
            1u);
  // Side by side they are still two cars.
  EXPECT_EQ(Run("the car", "xo",
                {MakeRegion(0, 0, 100, 60, "a grey car", "xao"),
                 MakeRegion(300, 0, 100, 60, "a silver car", "xao")})
                .state,
            AmbiguityState::kAA);
}

TEST_F(IdentityTest, APluralOnlyNounIsOneThing) {
  // "a pair of pants" and "grey pants": one pair, not a group of pants.
  const std::vector<Region> pants = {MakeRegion(0, 0, 60, 100, "grey pants", "ao"),
                                     MakeRegion(5, 30, 50, 60, "a gray pair of pants", "xaxxo")};
  const GroundResult r = Run("the pants", "xo", pants);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  EXPECT_EQ(Run("the black pants", "xao", pants).state, AmbiguityState::kAM);
  EXPECT_EQ(Run("the sunglasses", "xo", {MakeRegion(0, 0, 40, 15, "black sunglasses", "ao")}).state,
            AmbiguityState::kIMA);
  // A pair of shoes is two shoes.
  EXPECT_EQ(Run("the shoe", "xo", {MakeRegion(0, 0, 40, 15, "a pair of shoes", "xxxo")}).state,
            AmbiguityState::kAOA);
}

TEST_F(IdentityTest, APluralOnOneObjectsPlaceIsThatObject) {
  // "a women walking" framed where three captions put the one woman.
  const std::vector<Region> woman = {MakeRegion(100, 100, 60, 150, "woman walking", "ox"),
                                     MakeRegion(98, 102, 62, 146, "a lady walking", "xox"),
                                     MakeRegion(101, 99, 58, 150, "a women walking", "xox")};
  const GroundResult r = Run("the woman", "xo", woman);
  EXPECT_EQ(r.state, AmbiguityState::kNQ) << StateName(r.state);
  // A group framing more than her is evidence of several.
  EXPECT_EQ(Run("the woman", "xo",
                {woman[0], woman[1], MakeRegion(0, 80, 400, 200, "women walking", "ox")})
                .state,
            AmbiguityState::kAOA);
}

TEST_F(IdentityTest, WhatAVerbActsOnIsMentioned) {
  // The labeller took "newspaper" for a landmark; "reading" is a verb.
  Region reading = MakeRegion(0, 0, 80, 120, "woman reading the newspaper", "oxxl");
  reading.caption.tokens[1].pos = "v";
  const GroundResult r = Run("the newspaper", "xo", {reading});
  EXPECT_EQ(r.state, AmbiguityState::kNQ) << StateName(r.state);
  // A landmark after a spatial word is not: "a cup on the table" shows no table to go to.
  EXPECT_EQ(Run("the table", "xo", {MakeRegion(0, 0, 30, 30, "a cup on the table", "xoxxl")}).state,
            AmbiguityState::kNF);
}

TEST_F(IdentityTest, TwoColoursInTheSameBoxAreOneObjectWithBoth) {
  // IoU 0.86: two people gave one car two colours; it matches either.
  const std::vector<Region> car = {MakeRegion(0, 0, 100, 60, "a grey car", "xao"),
                                   MakeRegion(2, 2, 96, 54, "a silver car", "xao")};
  EXPECT_EQ(Run("the silver car", "xao", car).state, AmbiguityState::kNQ);
  EXPECT_EQ(Run("the red car", "xao", car).state, AmbiguityState::kAM);
  const GroundResult r = Run("the car", "xo", car);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(AttributeSetKey(r.candidates[0].attributes), "gray,silver");
}

TEST_F(IdentityTest, MergedAttributesAreNotRepeated) {
  const GroundResult r = Run("the chair", "xo",
                             {MakeRegion(0, 0, 100, 100, "a red and white chair", "xaxao"),
                              MakeRegion(5, 5, 90, 90, "a white chair", "xao")});
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].caption, "red and white chair");
}

TEST_F(IdentityTest, SeveralIdenticalObjectsAreAoa) {
  const GroundResult r = Run("the chair", "xo",
                             {MakeRegion(0, 0, 100, 100, "a black chair", "xao"),
                              MakeRegion(300, 0, 100, 100, "a black chair", "xao")});
  EXPECT_EQ(r.state, AmbiguityState::kAOA);
}

TEST_F(IdentityTest, AGroupCaptionMeansSeveral) {
  // One taxi described alone, and "two taxis": the other is undescribed.
  const GroundResult one = Run("the taxi", "xo",
                               {MakeRegion(0, 0, 100, 60, "a yellow taxi", "xao"),
                                MakeRegion(0, 0, 400, 100, "two taxis on the road", "xoxxl")});
  EXPECT_EQ(one.state, AmbiguityState::kAOA);
  EXPECT_EQ(Run("the yellow taxi", "xao",
                {MakeRegion(0, 0, 100, 60, "a yellow taxi", "xao"),
                 MakeRegion(0, 0, 400, 100, "two taxis on the road", "xoxxl")})
                .state,
            AmbiguityState::kAOA);
  // Only the group: several, alike.
  EXPECT_EQ(Run("the chair", "xo", {MakeRegion(0, 0, 400, 100, "a row of chairs", "xxxo")}).state,
            AmbiguityState::kAOA);
  // Two chairs described alone: the group adds nothing.
  const GroundResult two = Run("the chair", "xo",
                               {MakeRegion(0, 0, 100, 100, "a red chair", "xao"),
                                MakeRegion(300, 0, 100, 100, "a blue chair", "xao"),
                                MakeRegion(0, 0, 400, 100, "two chairs", "xo")});
  EXPECT_EQ(two.candidates.size(), 2u);
  EXPECT_EQ(two.state, AmbiguityState::kAA);
}

TEST_F(IdentityTest, AGroupCaptionsAttributesAreSaidOfItsMembers) {
  // One light said red, one said bare, and "the stoplights are all red" around both.
  const std::vector<Region> lights = {MakeRegion(0, 0, 50, 100, "a red traffic_light", "xao"),
                                      MakeRegion(200, 0, 50, 100, "a traffic_light", "xo"),
                                      MakeRegion(0, 0, 260, 110, "traffic_lights all red", "oxa")};
  const GroundResult r = Run("the traffic_light", "xo", lights);
  EXPECT_EQ(r.state, AmbiguityState::kAOA);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(AttributeSetKey(r.candidates[1].attributes), "red");
  // Without the group the first one is singled out by its colour.
  EXPECT_EQ(Run("the traffic_light", "xo", {lights[0], lights[1]}).state, AmbiguityState::kAA);
  // A group elsewhere says nothing of them.
  EXPECT_EQ(Run("the traffic_light", "xo",
                {lights[0], lights[1], MakeRegion(600, 0, 260, 110, "traffic_lights all red", "oxa")})
                .state,
            AmbiguityState::kAA);
}

TEST_F(IdentityTest, AnotherNameOfTheArgumentHasItsType) {
  // lamp_post and street_lamp are one synonym group of the shared lexicon.
  const std::vector<Region> lamp = {MakeRegion(0, 0, 40, 200, "a tall street lamp", "xaoo")};
  const GroundResult r = Run("the lamp post", "xoo", lamp);
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].object_head, "post");  // Named as asked, not "lamp lamp".
  EXPECT_EQ(Run("the short lamp post", "xaoo", lamp).state, AmbiguityState::kAM);
  // A plain "lamp" is not named so: the asked type is not seen.
  EXPECT_EQ(Run("the street lamp", "xoo", {MakeRegion(0, 0, 40, 200, "a lamp", "xo")}).state,
            AmbiguityState::kANF);
}

TEST_F(IdentityTest, ContentsTellObjectsApartAsTypesDo) {
  const std::vector<Region> bowls = {MakeRegion(0, 0, 80, 60, "a bowl of soup", "xoxa"),
                                     MakeRegion(300, 0, 80, 60, "a bowl of cereal", "xoxa")};
  const GroundResult soup = Run("the soup bowl", "xoo", bowls);
  EXPECT_EQ(soup.state, AmbiguityState::kNQ);
  ASSERT_GE(soup.grounded_index, 0);
  EXPECT_EQ(soup.candidates[soup.grounded_index].caption, "a bowl of soup");
  EXPECT_EQ(Run("the bowl", "xo", bowls).state, AmbiguityState::kAA);
}

TEST_F(IdentityTest, TypeModifiersTellObjectsApart) {
  const std::vector<Region> knives = {MakeRegion(0, 0, 100, 30, "a steak knife", "xoo"),
                                      MakeRegion(300, 0, 100, 30, "a carving knife", "xoo")};
  int grounded = -1;
  const GroundResult steak = Run("the steak knife", "xoo", knives);
  EXPECT_EQ(steak.state, AmbiguityState::kNQ);
  grounded = steak.grounded_index;
  ASSERT_GE(grounded, 0);
  EXPECT_EQ(steak.candidates[grounded].caption, "a steak knife");
  EXPECT_EQ(Run("the knife", "xo", knives).state, AmbiguityState::kAA);
  // Only a carving knife: a knife of another type.
  EXPECT_EQ(Run("the steak knife", "xoo", {knives[1]}).state, AmbiguityState::kAM);
}

TEST_F(IdentityTest, ALoneLowScoreCaptionIsNoObject) {
  const GroundResult r = Run("the cup", "xo", {MakeRegion(0, 0, 50, 50, "a cup", "xo", -1.5f)});
  EXPECT_EQ(r.state, AmbiguityState::kNF);
  // Seen twice it is real.
  const GroundResult twice = Run("the cup", "xo",
                                 {MakeRegion(0, 0, 50, 50, "a cup", "xo", -1.5f),
                                  MakeRegion(2, 2, 48, 48, "a cup on a table", "xoxxl", -1.0f)});
  EXPECT_EQ(twice.state, AmbiguityState::kNQ);
}

TEST_F(IdentityTest, AnObjectOnlyMentionedIsStillThere) {
  const GroundResult r =
      Run("the backpack", "xo", {MakeRegion(0, 0, 80, 200, "a man wearing a silver backpack", "xoxxaa")});
  EXPECT_EQ(r.state, AmbiguityState::kIMA);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].object_head, "backpack");
}

// One fence framed four times along its length: the first two boxes barely
// touch (containment 0.36, IoU 0.17), so taken best first they open two
// clusters, and each later caption joins one of them. The later two overlap
// (IoU 0.44): the second pass makes the two clusters one fence.
TEST_F(IdentityTest, ClustersThatLaterCaptionsShowToBeOneObjectAreJoined) {
  params_[static_cast<int>(Variant::kTtr)].beta = 0.3f;  // The tuned value.
  const std::vector<Region> fence = {
      MakeRegion(285, 310, 90, 32, "a fence", "xo"),
      MakeRegion(178, 308, 147, 28, "a green fence", "xao"),
      MakeRegion(264, 306, 108, 33, "green fence by the building", "aoxxl"),
      MakeRegion(189, 305, 165, 37, "green fence near the building", "aoxxl")};
  const GroundResult r = Run("the fence", "xo", fence);
  ASSERT_EQ(r.candidates.size(), 1u) << r.candidates[0].caption;
  EXPECT_EQ(r.candidates[0].region_indices.size(), 4u);
  EXPECT_EQ(r.state, AmbiguityState::kIMA) << StateName(r.state);
  EXPECT_EQ(Run("the red fence", "xao", fence).state, AmbiguityState::kAM);
  bool traced = false;
  for (const TraceEntry& e : r.trace) {
    traced |= e.action == "merged" && e.into_candidate == 0 &&
              e.note.find("later captions of both are on one place") != std::string::npos;
  }
  EXPECT_TRUE(traced);
  // Two fences side by side, each framed twice, stay two.
  const std::vector<Region> two = {MakeRegion(0, 300, 100, 30, "a fence", "xo"),
                                   MakeRegion(10, 302, 90, 30, "a green fence", "xao"),
                                   MakeRegion(200, 300, 100, 30, "a fence", "xo"),
                                   MakeRegion(205, 301, 95, 30, "a green fence", "xao")};
  EXPECT_EQ(Run("the fence", "xo", two).candidates.size(), 2u);
  // A colour contradiction keeps them apart when no two boxes fill one place.
  const std::vector<Region> apart = {MakeRegion(285, 310, 90, 32, "a fence", "xo"),
                                     MakeRegion(178, 308, 147, 28, "a green fence", "xao"),
                                     MakeRegion(264, 306, 108, 33, "red fence by the building", "aoxxl"),
                                     MakeRegion(189, 305, 165, 37, "green fence near the building", "aoxxl")};
  EXPECT_EQ(Run("the fence", "xo", apart).candidates.size(), 2u);
}

// "left" and "right" say where a headlight is, not what kind: two alike
// headlights are AOA, not told apart by a type (GUIDELINES.md section 3).
TEST_F(IdentityTest, APositionBeforeTheNounIsNoType) {
  const std::vector<Region> lights = {MakeRegion(0, 0, 20, 15, "the left headlight", "xoo"),
                                      MakeRegion(80, 0, 20, 15, "the right headlight", "xoo")};
  const GroundResult r = Run("the headlight", "xo", lights);
  EXPECT_EQ(r.state, AmbiguityState::kAOA) << StateName(r.state);
  for (const Candidate& c : r.candidates) EXPECT_EQ(c.object_head, "headlight");
  EXPECT_EQ(Run("the window", "xo",
                {MakeRegion(0, 0, 50, 40, "a side window", "xoo"),
                 MakeRegion(80, 0, 50, 40, "a window", "xo")})
                .state,
            AmbiguityState::kAOA);
}

// A closed compound names its type in one word (data/lexicon/hypernyms.tsv:
// teaspoon, tablespoon -> spoon): a teaspoon and a tablespoon are told apart,
// two teaspoons are alike, and "the tea spoon" is the teaspoon.
TEST_F(IdentityTest, AClosedCompoundSaysItsType) {
  const std::vector<Region> spoons = {MakeRegion(0, 0, 40, 10, "a teaspoon", "xo"),
                                      MakeRegion(200, 0, 50, 12, "a tablespoon", "xo")};
  EXPECT_EQ(Run("the spoon", "xo", spoons).state, AmbiguityState::kAA);
  EXPECT_EQ(Run("the tea spoon", "xoo", spoons).state, AmbiguityState::kNQ);
  EXPECT_EQ(Run("the spoon", "xo",
                {MakeRegion(0, 0, 40, 10, "a teaspoon", "xo"),
                 MakeRegion(200, 0, 40, 10, "a teaspoon", "xo")})
                .state,
            AmbiguityState::kAOA);
  // One alone: a type neither asks nor adds an attribute.
  EXPECT_EQ(Run("the spoon", "xo", {spoons[0]}).state, AmbiguityState::kNQ);
}

TEST_F(IdentityTest, TheTraceSaysWhichCaptionsBecameOneObject) {
  const GroundResult r = Run("the bus", "xo", OneBusThreeTimes());
  int merged = 0;
  for (const TraceEntry& e : r.trace) {
    if (e.action == "merged") {
      ++merged;
      EXPECT_EQ(e.into_candidate, 0);
      EXPECT_THAT(e.note, ::testing::HasSubstr("is the same object as"));
    }
  }
  EXPECT_EQ(merged, 2);
}

}  // namespace
}  // namespace grounding
