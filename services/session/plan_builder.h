// Plan building for a session: which argument of a parsed task is grounded
// visually, and the plan (the planner's steps with their arguments grounded from
// the deployment map, the grounded object, or the speaker). Pure functions over
// the stored session; thread-safe.
//
//   absl::StatusOr<ttr::v1::Plan> plan =
//       BuildPlan(session, StartLocation::kElsewhere, map, planner_options);
#ifndef TTR_SERVICES_SESSION_PLAN_BUILDER_H_
#define TTR_SERVICES_SESSION_PLAN_BUILDER_H_

#include <string>

#include "absl/status/statusor.h"
#include "services/session/deployment_map.h"
#include "services/session/planner.h"
#include "ttr/v1/session.pb.h"

namespace session {

// Index into task.arguments of the argument grounded visually: the first object
// (the device for change_state; for motion, a goal the map does not know); -1 none.
int VisualArgumentIndex(const ttr::v1::Task& task, TaskKind kind, const DeploymentMap& map);

// Whether a beneficiary span names the person speaking ("me", "us").
bool NamesTheSpeaker(const std::string& span);

// The plan for `session`'s task from `start`: the visual argument carries
// session.description() and, once grounded, session.grounded_object(); named
// areas get their map location. Fails as MakePlan does (INVALID_ARGUMENT for a
// missing role, NOT_FOUND when no plan fits) and INVALID_ARGUMENT for a task
// without a type.
absl::StatusOr<ttr::v1::Plan> BuildPlan(const ttr::v1::StoredSession& session,
                                        StartLocation start, const DeploymentMap& map,
                                        const PlannerOptions& options);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_PLAN_BUILDER_H_
