#include "services/session/session_service.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/authorization.h"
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
      large_turns_(options.max_large_turns),
      pool_(std::make_unique<common::WorkerPool>(options.worker_threads, options.max_queued_turns)) {
  SetMessageAllocatorFor_Resolve(&resolve_allocator_);
}

SessionServiceImpl::~SessionServiceImpl() { pool_.reset(); }

void SessionServiceImpl::Connect(Backends backends) {
  backends_ = std::move(backends);
  if (options_.inline_turns > 0 && backends_.direct && store_->InProcess()) {
    inline_allowed_ = true;
  }
  resolver_ = std::make_unique<Resolver>(options_.resolver, &backends_, store_.get(), &map_, clock_);
}

namespace {

// True when `request` carries an image or more than `regions` regions.
bool IsLarge(const ttr::v1::ResolveRequest& request, int regions) {
  const ttr::v1::Scene* scene = request.has_instruct() && request.instruct().has_scene()
                                    ? &request.instruct().scene()
                                    : request.has_observe() ? &request.observe().scene() : nullptr;
  if (scene == nullptr) return false;
  return !scene->has_regions() || scene->regions().regions_size() > regions;
}

// Counts one turn in `in_flight` for its lifetime.
class InFlight {
 public:
  explicit InFlight(std::atomic<int>* in_flight)
      : in_flight_(in_flight), before_(in_flight->fetch_add(1)) {}
  InFlight(const InFlight&) = delete;
  InFlight& operator=(const InFlight&) = delete;
  ~InFlight() { in_flight_->fetch_sub(1); }
  // Turns running or waiting when this one arrived.
  int before() const { return before_; }

 private:
  std::atomic<int>* in_flight_;
  int before_;
};

}  // namespace

template <typename Work>
grpc::ServerUnaryReactor* SessionServiceImpl::OnPool(grpc::CallbackServerContext* context,
                                                     Work work, bool large, bool small) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  if (resolver_ == nullptr) {
    reactor->Finish(common::ToGrpcStatus(
        absl::UnavailableError("session service: not connected to its backends yet")));
    return reactor;
  }
  auto busy = [&](const std::string& what) {
    context->AddTrailingMetadata("retry-after-ms", std::to_string(options_.retry_after_ms));
    reactor->Finish(common::ToGrpcStatus(absl::ResourceExhaustedError(
        absl::StrCat("session service: busy: ", what, "; retry after ", options_.retry_after_ms,
                     " ms"))));
  };
  auto in_flight = std::make_shared<InFlight>(&turns_in_flight_);
  if (small && inline_allowed_ && in_flight->before() < options_.inline_turns) {
    absl::Status status = work();
    in_flight.reset();
    reactor->Finish(common::ToGrpcStatus(status));
    return reactor;
  }
  if (large && !large_turns_.TryAcquire()) {
    busy(absl::StrCat(options_.max_large_turns, " large turns (an image, or more than ",
                      options_.large_turn_regions, " regions) are already running"));
    return reactor;
  }
  if (!pool_->Submit([this, reactor, large, in_flight, work = std::move(work)]() mutable {
        absl::Status status = work();
        if (large) large_turns_.Release();
        in_flight.reset();
        reactor->Finish(common::ToGrpcStatus(status));
      })) {
    if (large) large_turns_.Release();
    busy(absl::StrCat("more than ", options_.max_queued_turns, " turns are waiting"));
  }
  return reactor;
}

grpc::ServerUnaryReactor* SessionServiceImpl::Resolve(grpc::CallbackServerContext* context,
                                                      const ttr::v1::ResolveRequest* request,
                                                      ttr::v1::ResolveResponse* response) {
  if (absl::Status s = ValidateResolveRequest(*request); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  if (absl::Status s = common::AuthorizeRobot(common::CallerOf(*context), request->robot_id());
      !s.ok()) {
    return common::FinishUnary(context, s);
  }
  // Real time, not clock_: it becomes the downstream calls' gRPC deadlines.
  absl::Time deadline = absl::Now() + options_.resolver.backend_timeout;
  if (context->deadline() != std::chrono::system_clock::time_point::max()) {
    deadline = std::min(deadline, absl::FromChrono(context->deadline()));
  }
  return OnPool(
      context,
      [this, request, response, deadline] {
        absl::StatusOr<ttr::v1::ResolveResponse> r = resolver_->Resolve(*request, deadline);
        if (r.ok()) response->Swap(&*r);
        return r.status();
      },
      IsLarge(*request, options_.large_turn_regions),
      !IsLarge(*request, options_.inline_turn_regions));
}

grpc::ServerUnaryReactor* SessionServiceImpl::GetSession(
    grpc::CallbackServerContext* context, const ttr::v1::GetSessionRequest* request,
    ttr::v1::SessionInfo* response) {
  if (absl::Status s = common::ValidateRobotId("robot_id", request->robot_id()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  if (absl::Status s = common::AuthorizeRobot(common::CallerOf(*context), request->robot_id());
      !s.ok()) {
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
  if (absl::Status s = common::AuthorizeRobot(common::CallerOf(*context), request->robot_id());
      !s.ok()) {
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
  // A robot token sees only the sessions of its own robots: the page is filtered
  // (it may come back short, or empty with a next_page_token).
  common::Caller caller = common::CallerOf(*context);
  return OnPool(context, [this, request, response, caller = std::move(caller)] {
    absl::StatusOr<ttr::v1::ListSessionsResponse> r =
        resolver_->ListSessions(request->page_size(), request->page_token());
    if (!r.ok()) return r.status();
    if (!common::MayListAll(caller)) {
      auto* sessions = r->mutable_sessions();
      int kept = 0;
      for (int i = 0; i < sessions->size(); ++i) {
        if (common::MayActFor(caller, sessions->Get(i).robot_id())) {
          sessions->SwapElements(kept++, i);
        }
      }
      sessions->DeleteSubrange(kept, sessions->size() - kept);
    }
    response->Swap(&*r);
    return absl::OkStatus();
  });
}

}  // namespace session
