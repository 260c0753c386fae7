#include "services/session/session_service.h"

#include <chrono>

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

SessionServiceImpl::SessionServiceImpl(const SessionServiceOptions& options,
                                       std::unique_ptr<SessionStore> store, DeploymentMap map,
                                       common::Clock* clock)
    : options_(options),
      store_(std::move(store)),
      map_(std::move(map)),
      clock_(clock),
      pool_(std::make_unique<WorkerPool>(options.worker_threads, options.max_queued_turns)) {
  SetMessageAllocatorFor_Resolve(&resolve_allocator_);
}

SessionServiceImpl::~SessionServiceImpl() { pool_.reset(); }

void SessionServiceImpl::Connect(Backends backends) {
  backends_ = std::move(backends);
  resolver_ = std::make_unique<Resolver>(options_.resolver, &backends_, store_.get(), &map_, clock_);
}

template <typename Work>
grpc::ServerUnaryReactor* SessionServiceImpl::OnPool(grpc::CallbackServerContext* context,
                                                     Work work) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  if (resolver_ == nullptr) {
    reactor->Finish(common::ToGrpcStatus(
        absl::UnavailableError("session service: not connected to its backends yet")));
    return reactor;
  }
  if (!pool_->Submit([reactor, work = std::move(work)]() mutable {
        reactor->Finish(common::ToGrpcStatus(work()));
      })) {
    reactor->Finish(common::ToGrpcStatus(absl::ResourceExhaustedError(absl::StrCat(
        "session service: more than ", options_.max_queued_turns, " turns are waiting"))));
  }
  return reactor;
}

grpc::ServerUnaryReactor* SessionServiceImpl::Resolve(grpc::CallbackServerContext* context,
                                                      const ttr::v1::ResolveRequest* request,
                                                      ttr::v1::ResolveResponse* response) {
  if (absl::Status s = ValidateResolveRequest(*request); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  absl::Time deadline = clock_->Now() + options_.resolver.backend_timeout;
  if (context->deadline() != std::chrono::system_clock::time_point::max()) {
    deadline = std::min(deadline, absl::FromChrono(context->deadline()));
  }
  return OnPool(context, [this, request, response, deadline] {
    absl::StatusOr<ttr::v1::ResolveResponse> r = resolver_->Resolve(*request, deadline);
    if (r.ok()) response->Swap(&*r);
    return r.status();
  });
}

grpc::ServerUnaryReactor* SessionServiceImpl::GetSession(
    grpc::CallbackServerContext* context, const ttr::v1::GetSessionRequest* request,
    ttr::v1::SessionInfo* response) {
  if (absl::Status s = common::ValidateRobotId("robot_id", request->robot_id()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return OnPool(context, [this, request, response] {
    absl::StatusOr<ttr::v1::SessionInfo> r = resolver_->GetSession(request->robot_id());
    if (r.ok()) response->Swap(&*r);
    return r.status();
  });
}

grpc::ServerUnaryReactor* SessionServiceImpl::EndSession(
    grpc::CallbackServerContext* context, const ttr::v1::EndSessionRequest* request,
    ttr::v1::EndSessionResponse* response) {
  if (absl::Status s = common::ValidateRobotId("robot_id", request->robot_id()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return OnPool(context, [this, request, response] {
    absl::StatusOr<bool> existed = resolver_->EndSession(request->robot_id());
    if (existed.ok()) response->set_existed(*existed);
    return existed.status();
  });
}

grpc::ServerUnaryReactor* SessionServiceImpl::ListSessions(
    grpc::CallbackServerContext* context, const ttr::v1::ListSessionsRequest* request,
    ttr::v1::ListSessionsResponse* response) {
  if (request->page_size() < 0 || request->page_size() > 1000) {
    return common::FinishUnary(
        context, absl::InvalidArgumentError(absl::StrCat(
                     "page_size: must be in [0, 1000] (got ", request->page_size(), ")")));
  }
  if (absl::Status s = common::ValidateText("page_token", request->page_token(), 200,
                                            /*allow_empty=*/true);
      !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return OnPool(context, [this, request, response] {
    absl::StatusOr<ttr::v1::ListSessionsResponse> r =
        resolver_->ListSessions(request->page_size(), request->page_token());
    if (r.ok()) response->Swap(&*r);
    return r.status();
  });
}

}  // namespace session
