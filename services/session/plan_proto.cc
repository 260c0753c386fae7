#include "services/session/plan_proto.h"

namespace session {

std::optional<TaskKind> TaskKindFromProto(ttr::v1::TaskType type) {
  switch (type) {
    case ttr::v1::TASK_TYPE_BRINGING: return TaskKind::kBringing;
    case ttr::v1::TASK_TYPE_CHANGE_STATE: return TaskKind::kChangeState;
    case ttr::v1::TASK_TYPE_CHECK_STATE: return TaskKind::kCheckState;
    case ttr::v1::TASK_TYPE_MOTION: return TaskKind::kMotion;
    case ttr::v1::TASK_TYPE_PLACING: return TaskKind::kPlacing;
    case ttr::v1::TASK_TYPE_SEARCHING: return TaskKind::kSearching;
    case ttr::v1::TASK_TYPE_TAKING: return TaskKind::kTaking;
    default: return std::nullopt;
  }
}

std::optional<RoleKind> RoleKindFromProto(ttr::v1::Role role) {
  switch (role) {
    case ttr::v1::ROLE_OBJECT: return RoleKind::kObject;
    case ttr::v1::ROLE_BENEFICIARY: return RoleKind::kBeneficiary;
    case ttr::v1::ROLE_SOURCE: return RoleKind::kSource;
    case ttr::v1::ROLE_GOAL: return RoleKind::kGoal;
    case ttr::v1::ROLE_DEVICE: return RoleKind::kDevice;
    case ttr::v1::ROLE_STATE: return RoleKind::kState;
    case ttr::v1::ROLE_AREA: return RoleKind::kArea;
    default: return std::nullopt;
  }
}

ttr::v1::Role ToProto(RoleKind role) {
  switch (role) {
    case RoleKind::kObject: return ttr::v1::ROLE_OBJECT;
    case RoleKind::kBeneficiary: return ttr::v1::ROLE_BENEFICIARY;
    case RoleKind::kSource: return ttr::v1::ROLE_SOURCE;
    case RoleKind::kGoal: return ttr::v1::ROLE_GOAL;
    case RoleKind::kDevice: return ttr::v1::ROLE_DEVICE;
    case RoleKind::kState: return ttr::v1::ROLE_STATE;
    case RoleKind::kArea: return ttr::v1::ROLE_AREA;
  }
  return ttr::v1::ROLE_UNSPECIFIED;
}

ttr::v1::ActionType ToProto(ActionKind action) {
  switch (action) {
    case ActionKind::kMoveTo: return ttr::v1::ACTION_TYPE_MOVE_TO;
    case ActionKind::kLocalize: return ttr::v1::ACTION_TYPE_LOCALIZE;
    case ActionKind::kPickUp: return ttr::v1::ACTION_TYPE_PICK_UP;
    case ActionKind::kPlace: return ttr::v1::ACTION_TYPE_PLACE;
    case ActionKind::kHandOver: return ttr::v1::ACTION_TYPE_HAND_OVER;
    case ActionKind::kSwitch: return ttr::v1::ACTION_TYPE_SWITCH;
    case ActionKind::kInspect: return ttr::v1::ACTION_TYPE_INSPECT;
    case ActionKind::kSearch: return ttr::v1::ACTION_TYPE_SEARCH;
  }
  return ttr::v1::ACTION_TYPE_UNSPECIFIED;
}

}  // namespace session
