// A small STRIPS planner for the seven task types. Each task type has a goal
// template; each action (MOVE_TO, LOCALIZE, PICK_UP, PLACE, HAND_OVER, SWITCH,
// INSPECT, SEARCH) has precondition / add / delete templates over the task's
// argument roles. A breadth-first forward search from the initial state gives the
// shortest abstract plan. Pure functions over domain types; thread-safe.
//
//   PlanningProblem p;
//   p.task = TaskKind::kBringing;
//   p.roles = {RoleKind::kObject, RoleKind::kSource};
//   p.visual = {RoleKind::kObject};
//   auto plan = MakePlan(p);  // MOVE_TO source, LOCALIZE object source, PICK_UP object,
//                             // MOVE_TO beneficiary, HAND_OVER object beneficiary
#ifndef TTR_SERVICES_SESSION_PLANNER_H_
#define TTR_SERVICES_SESSION_PLANNER_H_

#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace session {

enum class TaskKind { kBringing, kChangeState, kCheckState, kMotion, kPlacing, kSearching, kTaking };
enum class RoleKind { kObject, kBeneficiary, kSource, kGoal, kDevice, kState, kArea };
enum class ActionKind { kMoveTo, kLocalize, kPickUp, kPlace, kHandOver, kSwitch, kInspect, kSearch };

// "MOVE_TO", "LOCALIZE", ...
const char* ActionKindName(ActionKind a);

// Where the robot is when planning starts.
enum class StartLocation {
  kElsewhere,       // Where it received the task.
  kObjectLocation,  // Where the visual argument was seen (re-planning after grounding).
};

struct PlanningProblem {
  TaskKind task = TaskKind::kBringing;
  // Roles the instruction names. A bringing task without beneficiary or goal is
  // planned for the speaker (a beneficiary role is added).
  std::set<RoleKind> roles;
  // Roles grounded visually (the object, device, or a motion goal that is a thing).
  std::set<RoleKind> visual;
  StartLocation start = StartLocation::kElsewhere;
};

// One step: the action and the roles it acts on, in order (e.g. LOCALIZE
// {kObject, kSource}; the robot's own place is not listed).
struct PlanStep {
  ActionKind action = ActionKind::kMoveTo;
  std::vector<RoleKind> roles;
  bool operator==(const PlanStep& o) const { return action == o.action && roles == o.roles; }
};

// "LOCALIZE(object, source)", for test output and logs.
std::string PlanStepString(const PlanStep& step);
inline void PrintTo(const PlanStep& step, std::ostream* os) { *os << PlanStepString(step); }

struct PlannerOptions {
  // Longest plan the search explores; default 12 steps.
  int max_steps = 12;
};

// The shortest plan reaching the task's goal. INVALID_ARGUMENT when a role that
// the task needs is missing (an object for bringing, taking, placing, searching and
// check_state; a goal for placing and motion; a device for change_state); NOT_FOUND when no plan exists within options.max_steps.
absl::StatusOr<std::vector<PlanStep>> MakePlan(const PlanningProblem& problem,
                                              const PlannerOptions& options = {});

}  // namespace session

#endif  // TTR_SERVICES_SESSION_PLANNER_H_
