// Conversions between the planner's domain types and ttr.v1 enums, the one
// place where planning meets generated code. Pure functions; thread-safe.
#ifndef TTR_SERVICES_SESSION_PLAN_PROTO_H_
#define TTR_SERVICES_SESSION_PLAN_PROTO_H_

#include <optional>

#include "services/session/planner.h"
#include "ttr/v1/common.pb.h"

namespace session {

// nullopt for TASK_TYPE_UNSPECIFIED.
std::optional<TaskKind> TaskKindFromProto(ttr::v1::TaskType type);
// nullopt for ROLE_UNSPECIFIED.
std::optional<RoleKind> RoleKindFromProto(ttr::v1::Role role);
ttr::v1::Role ToProto(RoleKind role);
ttr::v1::ActionType ToProto(ActionKind action);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_PLAN_PROTO_H_
