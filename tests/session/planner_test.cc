// The STRIPS planner, one specification per task type, plus re-planning from
// the object's location and the errors for missing roles; and the deployment map.
#include "services/session/planner.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/session/deployment_map.h"

namespace session {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using A = ActionKind;
using R = RoleKind;

PlanningProblem Problem(TaskKind task, std::set<RoleKind> roles, std::set<RoleKind> visual,
                        StartLocation start = StartLocation::kElsewhere) {
  PlanningProblem p;
  p.task = task;
  p.roles = std::move(roles);
  p.visual = std::move(visual);
  p.start = start;
  return p;
}

std::vector<PlanStep> PlanOf(const PlanningProblem& p) {
  auto plan = MakePlan(p);
  EXPECT_TRUE(plan.ok()) << plan.status();
  return plan.ok() ? *plan : std::vector<PlanStep>{};
}

TEST(PlannerTest, BringingFromASourceToTheSpeaker) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kBringing, {R::kObject, R::kSource, R::kBeneficiary}, {R::kObject})),
              ElementsAre(PlanStep{A::kMoveTo, {R::kSource}}, PlanStep{A::kLocalize, {R::kObject, R::kSource}},
                          PlanStep{A::kPickUp, {R::kObject}}, PlanStep{A::kMoveTo, {R::kBeneficiary}},
                          PlanStep{A::kHandOver, {R::kObject, R::kBeneficiary}}));
}

TEST(PlannerTest, BringingWithoutBeneficiaryHandsItToTheSpeaker) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kBringing, {R::kObject}, {R::kObject})),
              ElementsAre(PlanStep{A::kLocalize, {R::kObject}}, PlanStep{A::kPickUp, {R::kObject}},
                          PlanStep{A::kMoveTo, {R::kBeneficiary}},
                          PlanStep{A::kHandOver, {R::kObject, R::kBeneficiary}}));
}

TEST(PlannerTest, BringingToAGoalPlacesIt) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kBringing, {R::kObject, R::kGoal}, {R::kObject})),
              ElementsAre(PlanStep{A::kLocalize, {R::kObject}}, PlanStep{A::kPickUp, {R::kObject}},
                          PlanStep{A::kMoveTo, {R::kGoal}}, PlanStep{A::kPlace, {R::kObject, R::kGoal}}));
}

TEST(PlannerTest, ReplanningAfterGroundingStartsWhereTheObjectWasSeen) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kBringing, {R::kObject, R::kSource, R::kBeneficiary}, {R::kObject},
                             StartLocation::kObjectLocation)),
              ElementsAre(PlanStep{A::kLocalize, {R::kObject, R::kSource}}, PlanStep{A::kPickUp, {R::kObject}},
                          PlanStep{A::kMoveTo, {R::kBeneficiary}},
                          PlanStep{A::kHandOver, {R::kObject, R::kBeneficiary}}));
}

TEST(PlannerTest, TakingFromASource) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kTaking, {R::kObject, R::kSource}, {R::kObject})),
              ElementsAre(PlanStep{A::kMoveTo, {R::kSource}}, PlanStep{A::kLocalize, {R::kObject, R::kSource}},
                          PlanStep{A::kPickUp, {R::kObject}}));
}

TEST(PlannerTest, PlacingOnAGoal) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kPlacing, {R::kObject, R::kGoal}, {R::kObject})),
              ElementsAre(PlanStep{A::kLocalize, {R::kObject}}, PlanStep{A::kPickUp, {R::kObject}},
                          PlanStep{A::kMoveTo, {R::kGoal}}, PlanStep{A::kPlace, {R::kObject, R::kGoal}}));
}

TEST(PlannerTest, ChangeStateSwitchesTheDevice) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kChangeState, {R::kDevice, R::kState}, {R::kDevice})),
              ElementsAre(PlanStep{A::kLocalize, {R::kDevice}}, PlanStep{A::kSwitch, {R::kDevice, R::kState}}));
}

TEST(PlannerTest, CheckStateInspects) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kCheckState, {R::kObject, R::kState}, {R::kObject})),
              ElementsAre(PlanStep{A::kLocalize, {R::kObject}}, PlanStep{A::kInspect, {R::kObject, R::kState}}));
}

TEST(PlannerTest, SearchingAnArea) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kSearching, {R::kObject, R::kArea}, {R::kObject})),
              ElementsAre(PlanStep{A::kMoveTo, {R::kArea}}, PlanStep{A::kSearch, {R::kObject, R::kArea}}));
}

TEST(PlannerTest, MotionToANamedArea) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kMotion, {R::kGoal}, {})),
              ElementsAre(PlanStep{A::kMoveTo, {R::kGoal}}));
}

TEST(PlannerTest, MotionToAThingLocalizesItFirst) {
  EXPECT_THAT(PlanOf(Problem(TaskKind::kMotion, {R::kGoal}, {R::kGoal})),
              ElementsAre(PlanStep{A::kLocalize, {R::kGoal}}, PlanStep{A::kMoveTo, {R::kGoal}}));
}

TEST(PlannerTest, MissingRolesAreInvalidArguments) {
  auto placing = MakePlan(Problem(TaskKind::kPlacing, {R::kObject}, {R::kObject}));
  EXPECT_EQ(placing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(placing.status().message(), HasSubstr("placing task needs the goal argument"));
  EXPECT_EQ(MakePlan(Problem(TaskKind::kChangeState, {R::kState}, {})).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MakePlan(Problem(TaskKind::kBringing, {R::kSource}, {})).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(PlannerTest, APlanLongerThanTheLimitIsNotFound) {
  PlannerOptions options;
  options.max_steps = 4;  // Bringing from a source needs 5.
  auto plan = MakePlan(Problem(TaskKind::kBringing, {R::kObject, R::kSource}, {R::kObject}), options);
  EXPECT_EQ(plan.status().code(), absl::StatusCode::kNotFound);
  options.max_steps = 5;
  EXPECT_TRUE(MakePlan(Problem(TaskKind::kBringing, {R::kObject, R::kSource}, {R::kObject}), options).ok());
}

TEST(DeploymentMapTest, FindsNamesAndAliasesAsWholeWords) {
  auto map = DeploymentMap::Parse(R"({"areas": [
      {"name": "Kitchen", "aliases": ["kitchenette"], "x": 1, "y": 2, "theta": 0.5},
      {"name": "living room", "aliases": ["lounge"]}, {"name": "room"}]})");
  ASSERT_TRUE(map.ok()) << map.status();
  ASSERT_NE(map->Find("from the kitchen"), nullptr);
  EXPECT_EQ(map->Find("from the KITCHEN.")->name, "kitchen");
  EXPECT_DOUBLE_EQ(map->Find("in the kitchenette")->y, 2);
  EXPECT_EQ(map->Find("to the lounge")->name, "living room");
  EXPECT_EQ(map->Find("to the living room")->name, "living room");  // Longest match wins.
  EXPECT_EQ(map->Find("the kitchens"), nullptr);
  EXPECT_EQ(map->Find("the table"), nullptr);
}

TEST(DeploymentMapTest, RejectsMalformedMaps) {
  EXPECT_THAT(DeploymentMap::Parse("[]").status().message(), HasSubstr("not a JSON object"));
  EXPECT_THAT(DeploymentMap::Parse(R"({"areas": [{"x": 1}]})").status().message(),
              HasSubstr("map.areas[0].name"));
  EXPECT_THAT(DeploymentMap::Parse(R"({"areas": [{"name": "a"}, {"name": "b", "aliases": ["a"]}]})")
                  .status().message(),
              HasSubstr("used twice"));
  EXPECT_THAT(DeploymentMap::Parse(R"({"areas": [{"name": "a", "x": "far"}]})").status().message(),
              HasSubstr("map.areas[0].x"));
  EXPECT_EQ(DeploymentMap::Load("/nonexistent/map.json").status().code(), absl::StatusCode::kNotFound);
}

TEST(DeploymentMapTest, TheShippedHomeMapLoads) {
  auto map = DeploymentMap::Load("data/maps/home.json");
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_EQ(map->Find("from the kitchen")->name, "kitchen");
  EXPECT_EQ(map->Find("to the bedroom")->name, "bedroom");
}

}  // namespace
}  // namespace session
