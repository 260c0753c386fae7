// How the session calls the captioning, language, grounding and dialogue
// services (backends.h: gRPC stubs, or in ttr-stack their handlers directly):
// `Call` for a blocking call, `PendingCall` for one started early so it
// overlaps other work. Both take the turn's deadline and name the RPC in their
// errors, keeping the downstream code (INVALID_ARGUMENT from a bad image stays
// INVALID_ARGUMENT). A PendingCall is used by one thread at a time; its
// completion may run on another.
//
//   TTR_RETURN_IF_ERROR(Call("dialogue.Ask", backends.dialogue.get(), &DialogueBackend::Ask,
//                            request, &response, deadline));
#ifndef TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_
#define TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "google/protobuf/arena.h"
#include "services/session/backends.h"
#include "spdlog/spdlog.h"

namespace session {

// `status` of the RPC `name` with a message that starts with the name.
inline absl::Status NamedStatus(const char* name, const absl::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(status.code(), absl::StrCat(name, ": ", status.message()));
}

// A backend method: issues one call that ends by calling its CallDone.
template <typename Backend, typename Request, typename Response>
using BackendMethod = void (Backend::*)(CallContext*, const Request*, Response*, CallDone);

// Where a call's end is recorded, waited for by the issuing thread.
class CallEnd {
 public:
  CallDone Done(const char* name) {
    return [this, name](absl::Status status) {
      absl::MutexLock lock(&mu_);
      status_ = NamedStatus(name, status);
      done_ = true;
    };
  }
  void Fail(absl::Status status) {
    absl::MutexLock lock(&mu_);
    status_ = std::move(status);
    done_ = true;
  }
  bool done() {
    absl::MutexLock lock(&mu_);
    return done_;
  }
  absl::Status Wait() {
    absl::MutexLock lock(&mu_);
    mu_.Await(absl::Condition(&done_));
    return status_;
  }

 private:
  absl::Mutex mu_;
  bool done_ ABSL_GUARDED_BY(mu_) = false;
  absl::Status status_ ABSL_GUARDED_BY(mu_);
};

// Calls one downstream RPC, blocking until it ends. FAILED_PRECONDITION when
// the backend is missing.
template <typename Backend, typename Request, typename Response>
absl::Status Call(const char* name, Backend* backend,
                  BackendMethod<Backend, Request, Response> method, const Request& request,
                  Response* response, absl::Time deadline) {
  if (backend == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat(name, ": not connected"));
  }
  CallContext context(deadline);
  CallEnd end;
  const absl::Time start = absl::Now();
  (backend->*method)(&context, &request, response, end.Done(name));
  absl::Status status = end.Wait();
  if (spdlog::should_log(spdlog::level::debug)) {
    spdlog::debug("session: {} took {} us", name, absl::ToInt64Microseconds(absl::Now() - start));
  }
  return status;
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
        context_(deadline),
        request_(google::protobuf::Arena::CreateMessage<Request>(arena)),
        response_(google::protobuf::Arena::CreateMessage<Response>(arena)) {}
  PendingCall(const PendingCall&) = delete;
  PendingCall& operator=(const PendingCall&) = delete;
  ~PendingCall() {
    if (!started_) return;
    if (!end_.done()) context_.Cancel();
    end_.Wait();
  }

  Request& request() { return *request_; }

  // Issues the call, e.g. Start(backends.language.get(), &LanguageBackend::Annotate).
  // A direct call of a small request has ended when this returns.
  template <typename Backend>
  void Start(Backend* backend, BackendMethod<Backend, Request, Response> method) {
    started_ = true;
    if (backend == nullptr) {
      end_.Fail(absl::FailedPreconditionError(absl::StrCat(name_, ": not connected")));
      return;
    }
    (backend->*method)(&context_, request_, response_, end_.Done(name_));
  }

  // Waits for the call; the response is valid when OK.
  absl::Status Wait() {
    if (!started_) return absl::InternalError(absl::StrCat(name_, ": never started"));
    return end_.Wait();
  }
  Response& response() { return *response_; }

 private:
  const char* const name_;
  CallContext context_;
  Request* const request_;
  Response* const response_;
  bool started_ = false;  // Only the owning thread reads and writes it.
  CallEnd end_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_DOWNSTREAM_CALL_H_
