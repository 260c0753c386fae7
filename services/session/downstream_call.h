// How the session calls the captioning, language, grounding and dialogue
// services: `Call` for a blocking call, `PendingCall` for one started early so
// it overlaps other work. Both take the turn's deadline and name the RPC in
// their errors, keeping the downstream code (INVALID_ARGUMENT from a bad image
// stays INVALID_ARGUMENT). A PendingCall is used by one thread at a time; its
// completion callback may run on another.
//
//   TTR_RETURN_IF_ERROR(Call("dialogue.Ask", stub, &DialogueService::Stub::Ask,
//                            request, &response, deadline));
#ifndef TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_
#define TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/grpc_status.h"
#include "google/protobuf/arena.h"
#include "spdlog/spdlog.h"

namespace session {

// `status` of the RPC `name` as an absl::Status whose message starts with the name.
inline absl::Status NamedStatus(const char* name, const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  absl::Status s = common::FromGrpcStatus(status);
  return absl::Status(s.code(), absl::StrCat(name, ": ", s.message()));
}

// Calls one downstream RPC, blocking until it ends or `deadline` passes.
// FAILED_PRECONDITION when the stub is missing.
template <typename Stub, typename Request, typename Response>
absl::Status Call(const char* name, Stub* stub,
                  grpc::Status (Stub::*method)(grpc::ClientContext*, const Request&, Response*),
                  const Request& request, Response* response, absl::Time deadline) {
  if (stub == nullptr) return absl::FailedPreconditionError(absl::StrCat(name, ": not connected"));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(deadline));
  const absl::Time start = absl::Now();
  grpc::Status status = (stub->*method)(&context, request, response);
  if (spdlog::should_log(spdlog::level::debug)) {
    spdlog::debug("session: {} took {} us", name, absl::ToInt64Microseconds(absl::Now() - start));
  }
  return NamedStatus(name, status);
}

// A downstream call started asynchronously so it can overlap other work; the
// request and response live on the turn's arena. The destructor cancels and
// waits for a call nobody waited for, so the context and messages never outlive
// the call.
template <typename Request, typename Response>
class PendingCall {
 public:
  // `request()` is filled by the caller before Start.
  PendingCall(const char* name, absl::Time deadline, google::protobuf::Arena* arena)
      : name_(name),
        request_(google::protobuf::Arena::CreateMessage<Request>(arena)),
        response_(google::protobuf::Arena::CreateMessage<Response>(arena)) {
    context_.set_deadline(absl::ToChronoTime(deadline));
  }
  PendingCall(const PendingCall&) = delete;
  PendingCall& operator=(const PendingCall&) = delete;
  ~PendingCall() {
    absl::MutexLock lock(&mu_);
    if (!started_) return;
    if (!done_) context_.TryCancel();
    mu_.Await(absl::Condition(&done_));
  }

  Request& request() { return *request_; }

  // `start(async, context, request, response, on_done)` issues the call, e.g.
  // [](auto* async, auto... args) { async->Caption(args...); }.
  template <typename Stub, typename Issue>
  void Start(Stub* stub, Issue start) {
    absl::MutexLock lock(&mu_);
    started_ = true;
    if (stub == nullptr) {
      status_ = absl::FailedPreconditionError(absl::StrCat(name_, ": not connected"));
      done_ = true;
      return;
    }
    start(stub->async(), &context_, request_, response_, [this](grpc::Status status) {
      absl::MutexLock lock(&mu_);
      status_ = NamedStatus(name_, status);
      done_ = true;
    });
  }

  // Waits for the call; the response is valid when OK.
  absl::Status Wait() {
    absl::MutexLock lock(&mu_);
    if (!started_) return absl::InternalError(absl::StrCat(name_, ": never started"));
    mu_.Await(absl::Condition(&done_));
    return status_;
  }
  Response& response() { return *response_; }

 private:
  const char* const name_;
  grpc::ClientContext context_;
  Request* const request_;
  Response* const response_;
  absl::Mutex mu_;
  bool started_ ABSL_GUARDED_BY(mu_) = false;
  bool done_ ABSL_GUARDED_BY(mu_) = false;
  absl::Status status_ ABSL_GUARDED_BY(mu_);
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_
