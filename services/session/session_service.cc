#include "services/session/session_service.h"

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/validation.h"

namespace session {

absl::Status ValidateResolveRequest(const ttr::v1::ResolveRequest& request) {
  const common::Limits& limits = common::DefaultLimits();
  if (absl::Status s = common::ValidateRobotId("robot_id", request.robot_id()); !s.ok()) return s;
  if (request.turn() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("turn: must be >= 0 (got ", request.turn(), ")"));
  }
  switch (request.kind_case()) {
    case ttr::v1::ResolveRequest::kInstruct:
      if (absl::Status s = common::ValidateText("instruct.instruction",
                                                request.instruct().instruction(),
                                                limits.max_text_bytes);
          !s.ok()) {
        return s;
      }
      if (request.instruct().has_scene()) {
        return common::ValidateScene("instruct.scene", request.instruct().scene());
      }
      return absl::OkStatus();
    case ttr::v1::ResolveRequest::kObserve:
      return common::ValidateScene("observe.scene", request.observe().scene());
    case ttr::v1::ResolveRequest::kAnswer:
      return common::ValidateText("answer.text", request.answer().text(), limits.max_text_bytes);
    case ttr::v1::ResolveRequest::kCancel:
      return common::ValidateText("cancel.reason", request.cancel().reason(),
                                  limits.max_text_bytes, /*allow_empty=*/true);
    default:
      return absl::InvalidArgumentError("kind: set one of instruct, observe, answer, cancel");
  }
}

grpc::ServerUnaryReactor* SessionServiceImpl::Resolve(grpc::CallbackServerContext* context,
                                                      const ttr::v1::ResolveRequest* request,
                                                      ttr::v1::ResolveResponse*) {
  if (absl::Status s = ValidateResolveRequest(*request); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return common::FinishUnary(
      context, absl::UnimplementedError(
                   "Resolve: sessions, planning and orchestration are not built yet"));
}

grpc::ServerUnaryReactor* SessionServiceImpl::GetSession(
    grpc::CallbackServerContext* context, const ttr::v1::GetSessionRequest* request,
    ttr::v1::SessionInfo*) {
  if (absl::Status s = common::ValidateRobotId("robot_id", request->robot_id()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return common::FinishUnary(
      context, absl::UnimplementedError("GetSession: the session store is not built yet"));
}

grpc::ServerUnaryReactor* SessionServiceImpl::EndSession(
    grpc::CallbackServerContext* context, const ttr::v1::EndSessionRequest* request,
    ttr::v1::EndSessionResponse*) {
  if (absl::Status s = common::ValidateRobotId("robot_id", request->robot_id()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return common::FinishUnary(
      context, absl::UnimplementedError("EndSession: the session store is not built yet"));
}

grpc::ServerUnaryReactor* SessionServiceImpl::ListSessions(
    grpc::CallbackServerContext* context, const ttr::v1::ListSessionsRequest*,
    ttr::v1::ListSessionsResponse*) {
  return common::FinishUnary(
      context, absl::UnimplementedError("ListSessions: the session store is not built yet"));
}

}  // namespace session
