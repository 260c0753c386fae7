#include "services/session/resolver.h"

#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/metrics.h"
#include "common/status_macros.h"

namespace session {

using ttr::v1::StoredSession;

namespace {

// Passes a store result through, counting a failure in ttr_store_errors_total{op}.
template <typename T>
T CountStoreFailure(T result, const char* op, common::MetricRegistry* metrics) {
  if (!result.ok()) common::CountStoreError(metrics, op);
  return result;
}

// OK when `request` may be applied to the robot's session `stored` (at turn
// `current`); FAILED_PRECONDITION naming the turn to send otherwise.
absl::Status CheckTurn(const ttr::v1::ResolveRequest& request, const StoredSession* stored,
                       int64_t current) {
  const std::string& robot = request.robot_id();
  const bool may_start =
      !stored || request.turn() == current || (Finished(*stored) && request.turn() == 0);
  if (!request.has_instruct() && !stored) {
    return absl::FailedPreconditionError(absl::StrCat(
        KindName(request), ": robot ", robot,
        " has no live session (it may have expired); start one with instruct"));
  }
  if (request.has_instruct() ? !may_start : request.turn() != current) {
    return absl::FailedPreconditionError(
        request.turn() < current
            ? absl::StrCat("turn ", request.turn(), " is stale: robot ", robot,
                           "'s session is at turn ", current, "; send turn ", current)
            : absl::StrCat("turn ", request.turn(), " is ahead of robot ", robot,
                           "'s session, which is at turn ", current));
  }
  return absl::OkStatus();
}

}  // namespace

Resolver::Resolver(const ResolverOptions& options, const Backends* backends, SessionStore* store,
                   const DeploymentMap* map, common::Clock* clock, RandomSource* random)
    : options_(options),
      store_(store),
      clock_(clock),
      runner_(options, backends, map, random != nullptr ? random : SystemRandom::Get(), clock) {}

Resolver::RobotLock::RobotLock(Resolver* resolver, const std::string& robot_id)
    : resolver_(resolver), robot_id_(robot_id) {
  {
    absl::MutexLock lock(&resolver_->robots_mu_);
    std::unique_ptr<RobotMutex>& m = resolver_->robot_mutexes_[robot_id_];
    if (m == nullptr) m = std::make_unique<RobotMutex>();
    ++m->users;
    mutex_ = m.get();
  }
  mutex_->mu.Lock();
}

Resolver::RobotLock::~RobotLock() {
  mutex_->mu.Unlock();
  absl::MutexLock lock(&resolver_->robots_mu_);
  if (--mutex_->users == 0) resolver_->robot_mutexes_.erase(robot_id_);
}

absl::StatusOr<ttr::v1::ResolveResponse> Resolver::Resolve(const ttr::v1::ResolveRequest& request,
                                                           absl::Time deadline) {
  const std::string& robot = request.robot_id();
  RobotLock lock(this, robot);
  // Real time (the deadline is the gRPC one). Waited for a worker or this robot's previous turn.
  if (absl::Now() >= deadline) {
    return absl::DeadlineExceededError(absl::StrCat(
        "robot ", robot, ": the turn's deadline passed before it could start (the server is "
        "busy); nothing was applied"));
  }
  // DEADLINE_EXCEEDED for `what`, saying what the turn's deadline was.
  auto deadline_error = [this](absl::string_view what, absl::string_view outcome) {
    return absl::DeadlineExceededError(absl::StrCat(
        what, " (the turn's deadline: --session_backend_timeout=",
        absl::FormatDuration(options_.backend_timeout),
        " from its arrival, or the client's if sooner; nothing was ", outcome, ")"));
  };
  const absl::Time start = clock_->Now();
  const std::string request_bytes = request.SerializeAsString();
  for (int attempt = 0; attempt <= options_.max_store_retries; ++attempt) {
    TTR_ASSIGN_OR_RETURN(std::shared_ptr<const StoredSession> stored,
                         CountStoreFailure(store_->GetShared(robot), "get", options_.metrics));
    if (stored && stored->last_request() == request_bytes) return stored->last_response();
    const int64_t current = stored ? stored->turn() : 0;
    TTR_RETURN_IF_ERROR(CheckTurn(request, stored.get(), current));
    Turn t;
    t.robot_id = robot;
    t.new_turn = current + 1;
    t.deadline = deadline;
    // An instruct starts the conversation afresh (TurnRunner::Instruct clears
    // the session): only the other turns read what is stored.
    if (stored && !request.has_instruct()) t.s = *stored;
    if (absl::Status applied = runner_.Apply(request, t); !applied.ok()) {
      if (absl::IsDeadlineExceeded(applied)) return deadline_error(applied.message(), "applied");
      return applied;
    }

    StoredSession& s = t.s;
    RecordTurn(request, t.say, {t.new_turn, clock_->Now(), options_.ttl, options_.max_history}, &s);
    ttr::v1::ResolveResponse response = BuildResponse(s, t.say);
    s.set_last_request(request_bytes);
    *s.mutable_last_response() = response;
    // A caller whose deadline passed has been told DEADLINE_EXCEEDED: storing the turn
    // now would advance the session behind its back (its retry would be out of order).
    if (absl::Now() >= deadline) {
      return deadline_error(
          absl::StrCat("robot ", robot, ": the turn's deadline passed before it could be stored"),
          "stored");
    }
    TTR_ASSIGN_OR_RETURN(bool written,
                         CountStoreFailure(store_->CompareAndSet(robot, current, std::move(s)),
                                           "put", options_.metrics));
    if (written) {
      CountAppliedTurn(request, response, options_.metrics);
      common::ObserveTurnLatency(options_.metrics, KindName(request),
                                 absl::ToDoubleSeconds(clock_->Now() - start));
      return response;
    }
    // Another server applied a turn meanwhile: re-read and decide again.
  }
  return absl::AbortedError(absl::StrCat("robot ", robot,
                                         ": concurrent turns kept conflicting; retry the turn"));
}

absl::StatusOr<ttr::v1::SessionInfo> Resolver::GetSession(const std::string& robot_id) {
  TTR_ASSIGN_OR_RETURN(std::shared_ptr<const StoredSession> stored, store_->GetShared(robot_id));
  if (stored == nullptr) {
    return absl::NotFoundError(absl::StrCat("robot ", robot_id, " has no live session"));
  }
  return ToSessionInfo(*stored, /*with_history=*/true);
}

absl::StatusOr<bool> Resolver::EndSession(const std::string& robot_id) {
  RobotLock lock(this, robot_id);
  return store_->Delete(robot_id);
}

absl::StatusOr<ttr::v1::ListSessionsResponse> Resolver::ListSessions(int page_size,
                                                                     const std::string& page_token) {
  if (page_size < 0 || page_size > 1000) {
    return absl::InvalidArgumentError(
        absl::StrCat("page_size: must be in [0, 1000] (got ", page_size, ")"));
  }
  TTR_ASSIGN_OR_RETURN(SessionPage page, store_->List(page_size == 0 ? 100 : page_size, page_token));
  ttr::v1::ListSessionsResponse response;
  for (const StoredSession& s : page.sessions) {
    *response.add_sessions() = ToSessionInfo(s, /*with_history=*/false);
  }
  response.set_next_page_token(page.next_page_token);
  return response;
}

}  // namespace session
