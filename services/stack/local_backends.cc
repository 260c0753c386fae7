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
// (a gRPC client would have stopped waiting). Counted in `counters` as the
// server counts the RPC.
template <typename Handler>
void Run(CallContext* context, const char* what, common::RpcCounters* counters, CallDone done,
         Handler handler) {
  const absl::Time start = absl::Now();
  const absl::Time deadline = context->deadline();
  auto end = [start, deadline, counters, done = std::move(done)](absl::Status status) {
    const absl::Time now = absl::Now();
    if (status.ok() && now > deadline) status = DeadlineExceeded();
    counters->Record(static_cast<int>(status.code()), absl::ToDoubleSeconds(now - start));
    done(std::move(status));
  };
  if (start > deadline) {
    end(DeadlineExceeded());
    return;
  }
  handler(common::Stop::Until(absl::ToChronoTime(deadline), context->cancelled(), what),
          std::move(end));
}

class LocalCaptioning final : public session::CaptioningBackend {
 public:
  LocalCaptioning(captioning::CaptioningServiceImpl* service, common::MetricRegistry* metrics)
      : service_(service), caption_(metrics, "/ttr.v1.CaptioningService/Caption") {}
  void Caption(CallContext* c, const ttr::v1::CaptionRequest* request,
               ttr::v1::CaptionResponse* response, CallDone done) override {
    Run(c, "Caption", &caption_, std::move(done),
        [&](common::Stop, common::UnaryDone end) { end(service_->Caption(*request, response)); });
  }

 private:
  captioning::CaptioningServiceImpl* const service_;
  common::RpcCounters caption_;
};

class LocalLanguage final : public session::LanguageBackend {
 public:
  LocalLanguage(language::LanguageServiceImpl* service, common::MetricRegistry* metrics)
      : service_(service),
        parse_(metrics, "/ttr.v1.LanguageService/ParseInstruction"),
        annotate_(metrics, "/ttr.v1.LanguageService/Annotate") {}
  void ParseInstruction(CallContext* c, const ttr::v1::ParseInstructionRequest* request,
                        ttr::v1::ParseInstructionResponse* response, CallDone done) override {
    Run(c, "ParseInstruction", &parse_, std::move(done),
        [&](common::Stop stop, common::UnaryDone end) {
          service_->ParseInstruction(std::move(stop), *request, response, std::move(end));
        });
  }
  void Annotate(CallContext* c, const ttr::v1::AnnotateRequest* request,
                ttr::v1::AnnotateResponse* response, CallDone done) override {
    Run(c, "Annotate", &annotate_, std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Annotate(std::move(stop), *request, response, std::move(end));
    });
  }

 private:
  language::LanguageServiceImpl* const service_;
  common::RpcCounters parse_, annotate_;
};

class LocalGrounding final : public session::GroundingBackend {
 public:
  LocalGrounding(grounding::GroundingServiceImpl* service, common::MetricRegistry* metrics)
      : service_(service), ground_(metrics, "/ttr.v1.GroundingService/Ground") {}
  void Ground(CallContext* c, const ttr::v1::GroundRequest* request,
              ttr::v1::GroundResponse* response, CallDone done) override {
    Run(c, "Ground", &ground_, std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Ground(std::move(stop), *request, response, std::move(end));
    });
  }

 private:
  grounding::GroundingServiceImpl* const service_;
  common::RpcCounters ground_;
};

class LocalDialogue final : public session::DialogueBackend {
 public:
  LocalDialogue(dialogue::DialogueServiceImpl* service, common::MetricRegistry* metrics)
      : service_(service),
        ask_(metrics, "/ttr.v1.DialogueService/Ask"),
        interpret_(metrics, "/ttr.v1.DialogueService/Interpret"),
        say_(metrics, "/ttr.v1.DialogueService/Say") {}
  void Ask(CallContext* c, const ttr::v1::AskRequest* request, ttr::v1::AskResponse* response,
           CallDone done) override {
    Run(c, "Ask", &ask_, std::move(done), [&](common::Stop stop, common::UnaryDone end) {
      service_->Ask(std::move(stop), *request, response, std::move(end));
    });
  }
  void Interpret(CallContext* c, const ttr::v1::InterpretRequest* request,
                 ttr::v1::InterpretResponse* response, CallDone done) override {
    Run(c, "Interpret", &interpret_, std::move(done), [&](common::Stop, common::UnaryDone end) {
      service_->Interpret(*request, response, std::move(end));
    });
  }
  void Say(CallContext* c, const ttr::v1::SayRequest* request, ttr::v1::SayResponse* response,
           CallDone done) override {
    Run(c, "Say", &say_, std::move(done), [&](common::Stop, common::UnaryDone end) {
      service_->Say(*request, response, std::move(end));
    });
  }

 private:
  dialogue::DialogueServiceImpl* const service_;
  common::RpcCounters ask_, interpret_, say_;
};

}  // namespace

session::Backends LocalBackends(captioning::CaptioningServiceImpl* captioning,
                                language::LanguageServiceImpl* language,
                                grounding::GroundingServiceImpl* grounding,
                                dialogue::DialogueServiceImpl* dialogue,
                                common::MetricRegistry* metrics) {
  session::Backends b;  // A service not given stays unconnected (FAILED_PRECONDITION).
  if (captioning != nullptr) b.captioning = std::make_unique<LocalCaptioning>(captioning, metrics);
  if (language != nullptr) b.language = std::make_unique<LocalLanguage>(language, metrics);
  if (grounding != nullptr) b.grounding = std::make_unique<LocalGrounding>(grounding, metrics);
  if (dialogue != nullptr) b.dialogue = std::make_unique<LocalDialogue>(dialogue, metrics);
  b.direct = true;
  return b;
}

}  // namespace stack
