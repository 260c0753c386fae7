// Test seam for the session service: in-process fake Captioning, Language,
// Grounding and Dialogue services answering from scripts that a test sets, plus
// a harness that serves them with a real SessionServiceImpl on an OS-picked
// port. The fakes count their calls and remember the last requests. Thread-safe.
#ifndef TTR_TESTS_SESSION_FAKE_BACKENDS_H_
#define TTR_TESTS_SESSION_FAKE_BACKENDS_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/mutex.h"
#include "common/grpc_status.h"
#include "common/server.h"
#include "services/dialogue/dialogue_service.h"
#include "services/language/analyzer.h"
#include "services/session/backends.h"
#include "services/session/session_service.h"
#include "tests/common/fake_clock.h"
#include "ttr/v1/captioning.grpc.pb.h"
#include "ttr/v1/dialogue.grpc.pb.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"
#include "ttr/v1/session.grpc.pb.h"

namespace testing_util {

inline ttr::v1::Region MakeRegion(const std::string& caption, float x, float y, float w, float h,
                                  float score = 0.9f) {
  ttr::v1::Region r;
  r.set_caption(caption);
  r.mutable_box()->set_x(x);
  r.mutable_box()->set_y(y);
  r.mutable_box()->set_w(w);
  r.mutable_box()->set_h(h);
  r.set_score(score);
  return r;
}

inline ttr::v1::Candidate MakeCandidate(const std::string& caption, float x, bool matches = true) {
  ttr::v1::Candidate c;
  c.set_caption(caption);
  c.mutable_box()->set_x(x);
  c.mutable_box()->set_y(10);
  c.mutable_box()->set_w(40);
  c.mutable_box()->set_h(50);
  std::vector<std::string> words = absl::StrSplit(caption, ' ', absl::SkipEmpty());
  c.set_object_head(words.empty() ? "" : words.back());
  c.set_matches_argument(matches);
  c.set_score(0.8f);
  return c;
}

// Passes regions through; an image gets `image_regions`.
class FakeCaptioning final : public ttr::v1::CaptioningService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Caption(grpc::CallbackServerContext* context,
                                    const ttr::v1::CaptionRequest* request,
                                    ttr::v1::CaptionResponse* response) override {
    absl::MutexLock lock(&mu);
    ++calls;
    if (!failure.ok()) return common::FinishUnary(context, failure);
    if (request->scene().has_regions()) {
      *response->mutable_regions() = request->scene().regions().regions();
    } else {
      *response->mutable_regions() = image_regions;
    }
    if (request->scene().has_image_size()) *response->mutable_image_size() = request->scene().image_size();
    return common::FinishUnary(context, grpc::Status::OK);
  }
  absl::Mutex mu;
  int calls = 0;
  grpc::Status failure = grpc::Status::OK;  // Returned instead when not OK.
  google::protobuf::RepeatedPtrField<ttr::v1::Region> image_regions;
};

// ParseInstruction answers from `tasks` (keyed by the instruction); Annotate takes
// the last word as the object head and marks known colours as attributes.
class FakeLanguage final : public ttr::v1::LanguageService::CallbackService {
 public:
  grpc::ServerUnaryReactor* ParseInstruction(grpc::CallbackServerContext* context,
                                             const ttr::v1::ParseInstructionRequest* request,
                                             ttr::v1::ParseInstructionResponse* response) override {
    absl::MutexLock lock(&mu);
    ++parse_calls;
    last_parse = *request;
    auto it = tasks.find(request->text());
    if (it != tasks.end()) *response->mutable_task() = it->second;
    if (request->describe_arguments()) {
      for (const ttr::v1::Argument& a : response->task().arguments()) {
        FakeAnnotate(language::ArgumentDescription(a.text()), !request->describe_without_vectors(),
                     response->add_argument_descriptions());
      }
    }
    return common::FinishUnary(context, grpc::Status::OK);
  }
  grpc::ServerUnaryReactor* Annotate(grpc::CallbackServerContext* context,
                                     const ttr::v1::AnnotateRequest* request,
                                     ttr::v1::AnnotateResponse* response) override {
    absl::MutexLock lock(&mu);
    ++annotate_calls;
    last_annotate = *request;
    annotate_requests.push_back(*request);
    for (const std::string& phrase : request->phrases()) {
      FakeAnnotate(phrase, request->with_vectors(), response->add_phrases());
    }
    if (hold_phrases_over > 0 && request->phrases_size() > hold_phrases_over) {
      grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
      held.push_back(reactor);  // Finished by ReleaseHeld().
      return reactor;
    }
    return common::FinishUnary(context, grpc::Status::OK);
  }
  // Annotate calls held unanswered (hold_phrases_over set).
  int held_calls() {
    absl::MutexLock lock(&mu);
    return static_cast<int>(held.size());
  }
  // Answers every held call (OK; a caller that gave up ignores it).
  void ReleaseHeld() {
    std::vector<grpc::ServerUnaryReactor*> release;
    {
      absl::MutexLock lock(&mu);
      release.swap(held);
      hold_phrases_over = 0;
    }
    for (grpc::ServerUnaryReactor* r : release) r->Finish(grpc::Status::OK);
  }
  // Annotate calls of more than this many phrases are held until ReleaseHeld (0 = none).
  int hold_phrases_over = 0;
  std::vector<grpc::ServerUnaryReactor*> held;
  // Words become tokens, colour words attributes, the last word the object head
// (unless it is "that", "it", "the" or "this");
  // with_vectors adds a one-dimensional object vector.
  static void FakeAnnotate(const std::string& phrase, bool with_vectors, ttr::v1::AnnotatedPhrase* p) {
    p->set_text(phrase);
    std::vector<std::string> words = absl::StrSplit(phrase, ' ', absl::SkipEmpty());
    for (const std::string& w : words) {
      p->add_tokens()->set_text(w);
      if (w == "red" || w == "blue" || w == "white" || w == "green") {
        ttr::v1::Attribute* a = p->add_attributes();
        a->set_text(w);
        a->set_kind(ttr::v1::ATTRIBUTE_KIND_COLOUR);
      }
    }
    // A last word that names nothing ("bring me that") gives no object head.
    const bool names_nothing = !words.empty() && (words.back() == "that" || words.back() == "it" ||
                                                  words.back() == "the" || words.back() == "this");
    if (!words.empty() && !names_nothing) p->set_object_head(words.back());
    if (with_vectors) {
      ttr::v1::ClassVector* v = p->add_class_vectors();
      v->set_semantic_class(ttr::v1::SEMANTIC_CLASS_OBJECT);
      v->add_values(1.0f);
    }
  }
  absl::Mutex mu;
  std::map<std::string, ttr::v1::Task> tasks;
  int parse_calls = 0;
  int annotate_calls = 0;
  ttr::v1::AnnotateRequest last_annotate;
  ttr::v1::ParseInstructionRequest last_parse;
  std::vector<ttr::v1::AnnotateRequest> annotate_requests;  // Every call, in arrival order.
};

// Ground answers from `scripts` keyed by the argument text; `failure` (when not
// OK) is returned instead.
class FakeGrounding final : public ttr::v1::GroundingService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Ground(grpc::CallbackServerContext* context,
                                   const ttr::v1::GroundRequest* request,
                                   ttr::v1::GroundResponse* response) override {
    absl::MutexLock lock(&mu);
    ++calls;
    last_request = *request;
    if (!failure.ok()) return common::FinishUnary(context, failure);
    auto it = scripts.find(request->argument().text());
    if (it == scripts.end()) {
      response->set_state(ttr::v1::AMBIGUITY_STATE_NF);
      response->set_grounded_index(-1);
    } else {
      *response = it->second;
    }
    return common::FinishUnary(context, grpc::Status::OK);
  }
  absl::Mutex mu;
  std::map<std::string, ttr::v1::GroundResponse> scripts;
  grpc::Status failure = grpc::Status::OK;
  int calls = 0;
  ttr::v1::GroundRequest last_request;
};

// Ask renders "<STATE> question, attempt A, phrasing P" (P = seed % 3) with the
// expected answer kind of the state; NQ gets "OK, I'll take the <caption>.".
// Interpret answers from `meanings` keyed by the answer text (UNCLEAR otherwise).
// Say is the real dialogue service's (services/dialogue/sayings.h).
class FakeDialogue final : public ttr::v1::DialogueService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Ask(grpc::CallbackServerContext* context,
                                const ttr::v1::AskRequest* request,
                                ttr::v1::AskResponse* response) override {
    absl::MutexLock lock(&mu);
    ++ask_calls;
    last_ask = *request;
    if (request->state() == ttr::v1::AMBIGUITY_STATE_NQ) {
      response->set_acknowledgement(absl::StrCat(
          "OK, I'll take the ", request->candidates_size() ? request->candidates(0).caption() : "?",
          "."));
      return common::FinishUnary(context, grpc::Status::OK);
    }
    ttr::v1::Question* q = response->mutable_question();
    const int phrasing = static_cast<int>(request->seed() % 3);
    q->set_text(absl::StrCat(ttr::v1::AmbiguityState_Name(request->state()).substr(16),
                             " question, attempt ", request->attempt(), ", phrasing ", phrasing));
    q->set_state(request->state());
    q->set_phrasing(phrasing);
    switch (request->state()) {
      case ttr::v1::AMBIGUITY_STATE_AA:
      case ttr::v1::AMBIGUITY_STATE_AOA:
        q->set_expected_answer(ttr::v1::ANSWER_KIND_CHOICE);
        for (int i = 0; i < request->candidates_size(); ++i) {
          ttr::v1::Option* o = q->add_options();
          o->set_candidate_index(i);
          o->set_label(request->candidates(i).caption());
        }
        break;
      case ttr::v1::AMBIGUITY_STATE_NF: q->set_expected_answer(ttr::v1::ANSWER_KIND_DESCRIPTION); break;
      default: q->set_expected_answer(ttr::v1::ANSWER_KIND_YES_NO); break;
    }
    return common::FinishUnary(context, grpc::Status::OK);
  }
  grpc::ServerUnaryReactor* Interpret(grpc::CallbackServerContext* context,
                                      const ttr::v1::InterpretRequest* request,
                                      ttr::v1::InterpretResponse* response) override {
    absl::MutexLock lock(&mu);
    ++interpret_calls;
    last_interpret = *request;
    auto it = meanings.find(request->answer());
    if (it != meanings.end()) {
      *response = it->second;
    } else {
      response->set_act(ttr::v1::ANSWER_ACT_UNCLEAR);
      response->set_choice(-1);
    }
    return common::FinishUnary(context, grpc::Status::OK);
  }
  grpc::ServerUnaryReactor* Say(grpc::CallbackServerContext* context,
                                const ttr::v1::SayRequest* request,
                                ttr::v1::SayResponse* response) override {
    {
      absl::MutexLock lock(&mu);
      ++say_calls;
      last_say = *request;
    }
    return real.Say(context, request, response);
  }
  absl::Mutex mu;
  dialogue::DialogueServiceImpl real;
  std::map<std::string, ttr::v1::InterpretResponse> meanings;
  int say_calls = 0;
  ttr::v1::SayRequest last_say;
  int ask_calls = 0;
  int interpret_calls = 0;
  ttr::v1::AskRequest last_ask;
  ttr::v1::InterpretRequest last_interpret;
};

inline ttr::v1::InterpretResponse Meaning(ttr::v1::AnswerAct act, int choice = -1,
                                          const std::string& description = "") {
  ttr::v1::InterpretResponse r;
  r.set_act(act);
  r.set_choice(choice);
  if (!description.empty()) r.set_new_description(description);
  return r;
}

// The four fakes and a session service, all in one server on 127.0.0.1:0; the
// session service reaches the fakes through the server's in-process channel.
class SessionHarness {
 public:
  // `store` defaults to an in-memory store on `clock`. `server_options` (TLS,
  // tokens) default to plaintext on 127.0.0.1:0; the stub is then plaintext.
  explicit SessionHarness(session::SessionServiceOptions options = {},
                          std::unique_ptr<session::SessionStore> store = nullptr,
                          session::DeploymentMap map = session::DeploymentMap(),
                          const common::ServerOptions* tls_server_options = nullptr) {
    if (store == nullptr) {
      session::SessionStoreOptions store_options;
      store_options.ttl = options.resolver.ttl;
      store = *session::NewSessionStore(store_options, &clock);
    }
    service = std::make_unique<session::SessionServiceImpl>(options, std::move(store),
                                                            std::move(map), &clock);
    common::ServerOptions server_options;
    if (tls_server_options != nullptr) server_options = *tls_server_options;
    server_options.address = "127.0.0.1:0";
    server_options.shutdown_deadline = absl::Seconds(1);
    auto started = common::GrpcServer::Start(
        server_options, {&captioning, &language, &grounding, &dialogue, service.get()}, {});
    if (!started.ok()) {
      start_status = started.status();
      return;
    }
    server = std::move(*started);
    service->Connect(session::BackendsOverChannel(server->InProcessChannel()));
    stub = ttr::v1::SessionService::NewStub(
        grpc::CreateChannel(server->bound_address(), grpc::InsecureChannelCredentials()));
  }
  ~SessionHarness() {
    language.ReleaseHeld();
    if (server) server->Shutdown();
  }

  // One Resolve call with a 10 s deadline.
  grpc::Status Resolve(const ttr::v1::ResolveRequest& request, ttr::v1::ResolveResponse* response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    return stub->Resolve(&context, request, response);
  }

  FakeClock clock;
  FakeCaptioning captioning;
  FakeLanguage language;
  FakeGrounding grounding;
  FakeDialogue dialogue;
  std::unique_ptr<session::SessionServiceImpl> service;
  std::unique_ptr<common::GrpcServer> server;
  std::unique_ptr<ttr::v1::SessionService::Stub> stub;
  absl::Status start_status;
};

}  // namespace testing_util

#endif  // TTR_TESTS_SESSION_FAKE_BACKENDS_H_
