#include "services/session/plan_builder.h"

#include <map>
#include <optional>

#include "absl/strings/str_split.h"
#include "common/status_macros.h"
#include "services/session/plan_proto.h"

namespace session {
namespace {

// Fills the grounding of one plan argument whose role and text are set.
void GroundArgument(const ttr::v1::StoredSession& s, RoleKind role,
                    std::optional<RoleKind> visual, const DeploymentMap& map,
                    ttr::v1::ActionArgument* arg) {
  if (visual && role == *visual) {
    arg->set_text(s.description());
    if (s.has_grounded_object()) {
      *arg->mutable_object() = s.grounded_object();
      arg->set_grounded(true);
    }
  } else if (role == RoleKind::kState) {
    arg->set_grounded(true);  // A value ("on"), not a thing to find.
  } else if (const MapArea* area = map.Find(arg->text())) {
    ttr::v1::MapLocation* location = arg->mutable_location();
    location->set_name(area->name);
    location->set_x(area->x);
    location->set_y(area->y);
    location->set_theta(area->theta);
    arg->set_grounded(true);
  } else if (role == RoleKind::kBeneficiary && NamesTheSpeaker(arg->text())) {
    arg->set_grounded(true);  // The person who gave the task.
  }
}

}  // namespace

int VisualArgumentIndex(const ttr::v1::Task& task, TaskKind kind, const DeploymentMap& map) {
  for (int i = 0; i < task.arguments_size(); ++i) {
    const ttr::v1::Argument& a = task.arguments(i);
    const bool visual =
        kind == TaskKind::kChangeState ? a.role() == ttr::v1::ROLE_DEVICE
        : kind == TaskKind::kMotion    ? a.role() == ttr::v1::ROLE_GOAL && map.Find(a.text()) == nullptr
                                       : a.role() == ttr::v1::ROLE_OBJECT;
    if (visual) return i;
  }
  return -1;
}

bool NamesTheSpeaker(const std::string& span) {
  for (absl::string_view w : absl::StrSplit(span, ' ', absl::SkipEmpty())) {
    if (w == "me" || w == "us" || w == "myself" || w == "you") return true;
  }
  return false;
}

absl::StatusOr<ttr::v1::Plan> BuildPlan(const ttr::v1::StoredSession& s, StartLocation start,
                                        const DeploymentMap& map, const PlannerOptions& options) {
  const ttr::v1::Task& task = s.task();
  std::optional<TaskKind> kind = TaskKindFromProto(task.type());
  if (!kind) return absl::InvalidArgumentError("task: no task type");
  PlanningProblem problem;
  problem.task = *kind;
  problem.start = start;
  std::map<RoleKind, const ttr::v1::Argument*> by_role;
  for (const ttr::v1::Argument& a : task.arguments()) {
    std::optional<RoleKind> role = RoleKindFromProto(a.role());
    if (!role) continue;
    problem.roles.insert(*role);
    by_role.emplace(*role, &a);  // The first span of each role.
  }
  std::optional<RoleKind> visual;
  if (s.visual_argument() >= 0) {
    visual = RoleKindFromProto(task.arguments(s.visual_argument()).role());
    if (visual) problem.visual.insert(*visual);
  }
  TTR_ASSIGN_OR_RETURN(std::vector<PlanStep> steps, MakePlan(problem, options));
  ttr::v1::Plan plan;
  bool complete = true;
  for (const PlanStep& step : steps) {
    ttr::v1::PlanAction* action = plan.add_actions();
    action->set_type(ToProto(step.action));
    for (RoleKind role : step.roles) {
      ttr::v1::ActionArgument* arg = action->add_arguments();
      arg->set_role(ToProto(role));
      auto it = by_role.find(role);
      arg->set_text(it != by_role.end() ? it->second->text() : "me");
      GroundArgument(s, role, visual, map, arg);
      complete = complete && arg->grounded();
    }
  }
  plan.set_complete(complete);
  return plan;
}

}  // namespace session
