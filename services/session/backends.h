// The four services the session service orchestrates, behind one interface per
// service with the RPCs' own request and response messages. Two transports
// implement them: gRPC stubs (BackendsOverChannel, BackendsAt: the
// multi-process stack, and tests' in-process servers), and in ttr-stack direct
// calls of the services' handlers in the same process, with no serialising and
// no change of thread for small calls (services/stack/local_backends.h). Either
// way a call carries its deadline and can be cancelled (CallContext), and ends
// with the status the RPC would (codes and messages as the service gives them).
#ifndef TTR_SERVICES_SESSION_BACKENDS_H_
#define TTR_SERVICES_SESSION_BACKENDS_H_

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"
#include "absl/time/time.h"
#include "ttr/v1/captioning.pb.h"
#include "ttr/v1/dialogue.pb.h"
#include "ttr/v1/grounding.pb.h"
#include "ttr/v1/language.pb.h"

namespace session {

// One downstream call's deadline and cancellation, whichever transport carries it.
class CallContext {
 public:
  explicit CallContext(absl::Time deadline) : deadline_(deadline) {}
  CallContext(const CallContext&) = delete;
  CallContext& operator=(const CallContext&) = delete;

  absl::Time deadline() const { return deadline_; }
  // Asks the callee to stop: a gRPC call is cancelled, a direct one sees it at
  // its next check. Called by the thread that issued the call, after issuing it.
  void Cancel() {
    cancelled_.store(true, std::memory_order_relaxed);
    if (grpc_) grpc_->TryCancel();
  }
  const std::atomic<bool>* cancelled() const { return &cancelled_; }
  // The gRPC context of the call, with the deadline (made by the gRPC transport).
  grpc::ClientContext* Grpc() {
    if (!grpc_) {
      grpc_.emplace();
      grpc_->set_deadline(absl::ToChronoTime(deadline_));
    }
    return &*grpc_;
  }

 private:
  const absl::Time deadline_;
  std::atomic<bool> cancelled_{false};
  std::optional<grpc::ClientContext> grpc_;
};

// Called once when a call ends, with its status (not yet named by the caller),
// on the issuing thread for a direct call run inline, else on another.
using CallDone = std::function<void(absl::Status)>;

// Each method issues one call: `request` and `response` (and `context`) must
// live until `done` ran.
class CaptioningBackend {
 public:
  virtual ~CaptioningBackend() = default;
  virtual void Caption(CallContext* context, const ttr::v1::CaptionRequest* request,
                       ttr::v1::CaptionResponse* response, CallDone done) = 0;
};

class LanguageBackend {
 public:
  virtual ~LanguageBackend() = default;
  virtual void ParseInstruction(CallContext* context,
                                const ttr::v1::ParseInstructionRequest* request,
                                ttr::v1::ParseInstructionResponse* response, CallDone done) = 0;
  virtual void Annotate(CallContext* context, const ttr::v1::AnnotateRequest* request,
                        ttr::v1::AnnotateResponse* response, CallDone done) = 0;
};

class GroundingBackend {
 public:
  virtual ~GroundingBackend() = default;
  virtual void Ground(CallContext* context, const ttr::v1::GroundRequest* request,
                      ttr::v1::GroundResponse* response, CallDone done) = 0;
};

class DialogueBackend {
 public:
  virtual ~DialogueBackend() = default;
  virtual void Ask(CallContext* context, const ttr::v1::AskRequest* request,
                   ttr::v1::AskResponse* response, CallDone done) = 0;
  virtual void Interpret(CallContext* context, const ttr::v1::InterpretRequest* request,
                         ttr::v1::InterpretResponse* response, CallDone done) = 0;
  virtual void Say(CallContext* context, const ttr::v1::SayRequest* request,
                   ttr::v1::SayResponse* response, CallDone done) = 0;
};

struct Backends {
  std::unique_ptr<CaptioningBackend> captioning;
  std::unique_ptr<LanguageBackend> language;
  std::unique_ptr<GroundingBackend> grounding;
  std::unique_ptr<DialogueBackend> dialogue;
  // True when no call waits on the network (ttr-stack's direct calls): the
  // session may then run small turns on gRPC's callback thread
  // (SessionServiceOptions::inline_turns).
  bool direct = false;
};

// All four as gRPC stubs over one channel (tests' in-process servers).
Backends BackendsOverChannel(const std::shared_ptr<grpc::Channel>& channel);

struct BackendAddresses {
  std::string captioning;  // HOST:PORT of ttr.v1.CaptioningService.
  std::string language;    // HOST:PORT of ttr.v1.LanguageService.
  std::string grounding;   // HOST:PORT of ttr.v1.GroundingService.
  std::string dialogue;    // HOST:PORT of ttr.v1.DialogueService.
  // Send and receive limit of the channels (--internal_max_message_bytes). Default 128 MiB.
  int max_message_bytes = 128 << 20;
  // PEM roots to check the services' TLS certificates; "" (default) = plaintext.
  std::string tls_root_certs_pem;
  // Bearer token (a `service` grant, common/authorization.h) sent on every call
  // when TLS is on; "" (default) = none.
  std::string token;
};

// gRPC stubs, one channel per address (separately started services): plaintext,
// or TLS with the token when tls_root_certs_pem is set.
Backends BackendsAt(const BackendAddresses& addresses);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_BACKENDS_H_
