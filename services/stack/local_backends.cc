#include "services/stack/local_backends.h"

#include <memory>
#include <utility>

#include "absl/time/clock.h"

namespace stack {
namespace {

using session::CallContext;
using session::CallDone;

// What a gRPC client reports when the deadline passed first.
absl::Status DeadlineExceeded() { return absl::DeadlineExceededError("Deadline Exceeded"); }

// Runs `handler(stop, done)` as a call of `context`: not at all once the
// deadline passed, and DEADLINE_EXCEEDED for a call that succeeded too late
// (a gRPC client would have stopped waiting).
template <typename Handler>
void Run(CallContext* context, const char* what, CallDone done, Handler handler) {
  const absl::Time deadline = context->deadline();
  if (absl::Now() > deadline) {
    done(DeadlineExceeded());
    return;
  }
  handler(common::Stop::Until(absl::ToChronoTime(deadline), context->cancelled(), what),
          [deadline, done = std::move(done)](absl::Status status) {
            done(status.ok() && absl::Now() > deadline ? DeadlineExceeded() : std::move(status));
          });
}

class LocalCaptioning final : public session::CaptioningBackend {
 public:
  explicit LocalCaptioning(captioning::CaptioningServiceImpl* service) : service_(service) {}
  void Caption(CallContext* c, const ttr::v1::CaptionRequest* request,
               ttr::v1::CaptionResponse* response, CallDone done) override {
    Run(c, "Caption", std::move(done), [&](common::Stop, common::UnaryDone end) {
      end(service_->Caption(*request, response));
    });
  }

 private:
  captioning::CaptioningServiceImpl* const service_;
};

class LocalLanguage final : public session::LanguageBackend {
 public:
  explicit LocalLanguage(language::LanguageServiceImpl* service) : service_(service) {}
  void ParseInstruction(CallContext* c, const ttr::v1::ParseInstructionRequest* request,
                        ttr::v1::ParseInstructionResponse* response, CallDone done) override {
    Run(c, "ParseInstruction", std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->ParseInstruction(std::move(stop), *request, response, std::move(end));
    });
  }
  void Annotate(CallContext* c, const ttr::v1::AnnotateRequest* request,
                ttr::v1::AnnotateResponse* response, CallDone done) override {
    Run(c, "Annotate", std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Annotate(std::move(stop), *request, response, std::move(end));
    });
  }

 private:
  language::LanguageServiceImpl* const service_;
};

class LocalGrounding final : public session::GroundingBackend {
 public:
  explicit LocalGrounding(grounding::GroundingServiceImpl* service) : service_(service) {}
  void Ground(CallContext* c, const ttr::v1::GroundRequest* request,
              ttr::v1::GroundResponse* response, CallDone done) override {
    Run(c, "Ground", std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Ground(std::move(stop), *request, response, std::move(end));
    });
  }

 private:
  grounding::GroundingServiceImpl* const service_;
};

class LocalDialogue final : public session::DialogueBackend {
 public:
  explicit LocalDialogue(dialogue::DialogueServiceImpl* service) : service_(service) {}
  void Ask(CallContext* c, const ttr::v1::AskRequest* request, ttr::v1::AskResponse* response,
           CallDone done) override {
    Run(c, "Ask", std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Ask(std::move(stop), *request, response, std::move(end));
    });
  }
  void Interpret(CallContext* c, const ttr::v1::InterpretRequest* request,
                 ttr::v1::InterpretResponse* response, CallDone done) override {
    Run(c, "Interpret", std::move(done), [&](common::Stop, common::UnaryDone end) {
      service_->Interpret(*request, response, std::move(end));
    });
  }
  void Say(CallContext* c, const ttr::v1::SayRequest* request, ttr::v1::SayResponse* response,
           CallDone done) override {
    Run(c, "Say", std::move(done), [&](common::Stop, common::UnaryDone end) {
      service_->Say(*request, response, std::move(end));
    });
  }

 private:
  dialogue::DialogueServiceImpl* const service_;
};

}  // namespace

session::Backends LocalBackends(captioning::CaptioningServiceImpl* captioning,
                                language::LanguageServiceImpl* language,
                                grounding::GroundingServiceImpl* grounding,
                                dialogue::DialogueServiceImpl* dialogue) {
  session::Backends b;  // A service not given stays unconnected (FAILED_PRECONDITION).
  if (captioning != nullptr) b.captioning = std::make_unique<LocalCaptioning>(captioning);
  if (language != nullptr) b.language = std::make_unique<LocalLanguage>(language);
  if (grounding != nullptr) b.grounding = std::make_unique<LocalGrounding>(grounding);
  if (dialogue != nullptr) b.dialogue = std::make_unique<LocalDialogue>(dialogue);
  return b;
}

}  // namespace stack
