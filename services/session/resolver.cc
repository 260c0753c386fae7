#include "services/session/resolver.h"

#include <algorithm>
#include <optional>
#include <random>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/arena_allocator.h"
#include "common/grpc_status.h"
#include "common/metrics.h"
#include "common/status_macros.h"
#include "services/session/plan_proto.h"
#include "spdlog/spdlog.h"

namespace session {

using ttr::v1::AmbiguityState;
using ttr::v1::SessionState;
using ttr::v1::StoredSession;

struct Resolver::Turn {
  std::string robot_id;               // Whose turn it is.
  StoredSession s;                    // The session being updated (a copy of the stored one).
  int64_t new_turn = 0;               // The turn number this response gets.
  absl::Time deadline;                // Of the whole turn.
  std::string say;                    // What the robot says.
  // The turn's downstream requests and responses (a 60-region scene with class
  // vectors is thousands of small messages): freed at once when the turn ends.
  google::protobuf::Arena arena{common::TurnArenaOptions()};
  template <typename T>
  T* New() {
    return google::protobuf::Arena::CreateMessage<T>(&arena);
  }
  // The description's annotation when ParseInstruction returned it (on the arena).
  ttr::v1::AnnotatedPhrase* description = nullptr;
  // Scene calls in flight (declared after the arena: destroyed, and so waited
  // for, before it).
  std::unique_ptr<SceneWork> scene;
};

namespace {

// A beneficiary that is the person speaking ("me", "us") is grounded already.
bool NamesTheSpeaker(const std::string& span) {
  for (absl::string_view w : absl::StrSplit(span, ' ', absl::SkipEmpty())) {
    if (w == "me" || w == "us" || w == "myself" || w == "you") return true;
  }
  return false;
}

bool Finished(const StoredSession& s) {
  return s.session_state() == ttr::v1::SESSION_STATE_GROUNDED ||
         s.session_state() == ttr::v1::SESSION_STATE_ABORTED;
}

const char* KindName(const ttr::v1::ResolveRequest& r) {
  switch (r.kind_case()) {
    case ttr::v1::ResolveRequest::kInstruct: return "instruct";
    case ttr::v1::ResolveRequest::kObserve: return "observe";
    case ttr::v1::ResolveRequest::kAnswer: return "answer";
    case ttr::v1::ResolveRequest::kCancel: return "cancel";
    default: return "?";
  }
}

// Calls one downstream RPC with the turn's deadline; errors name the RPC and keep
// the downstream code (INVALID_ARGUMENT from a bad image stays INVALID_ARGUMENT).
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
    spdlog::debug("session: {} took {} us", name,
                  absl::ToInt64Microseconds(absl::Now() - start));
  }
  if (status.ok()) return absl::OkStatus();
  absl::Status s = common::FromGrpcStatus(status);
  return absl::Status(s.code(), absl::StrCat(name, ": ", s.message()));
}

// Annotations by phrase text; the phrases live on the turn's arena.
using AnnotationsByText = absl::flat_hash_map<absl::string_view, ttr::v1::AnnotatedPhrase*>;

// ttr_cache_lookups_total{cache="session_annotation"}.
common::CacheCounters& SessionAnnotationCache() {
  static auto* counters = new common::CacheCounters("session_annotation");
  return *counters;
}

// Phrases per Annotate call (the language service takes at most 1024).
constexpr int kMaxPhrasesPerAnnotate = 1000;

// Adds an Annotate call's phrases to `by_text`, keyed by the request's strings.
absl::Status CollectAnnotations(const ttr::v1::AnnotateRequest& request,
                                ttr::v1::AnnotateResponse& response, AnnotationsByText* by_text) {
  if (response.phrases_size() != request.phrases_size()) {
    return absl::InternalError(absl::StrCat("language.Annotate: returned ", response.phrases_size(),
                                            " phrases for ", request.phrases_size()));
  }
  for (int i = 0; i < request.phrases_size(); ++i) {
    (*by_text)[request.phrases(i)] = response.mutable_phrases(i);
  }
  return absl::OkStatus();
}

}  // namespace

// A downstream call started asynchronously so it can overlap other work; the
// request and response live on the turn's arena. The destructor cancels and
// waits for a call nobody waited for, so the context and messages never outlive
// the call.
template <typename Request, typename Response>
class PendingCall {
 public:
  // `start(context, request, response, on_done)` issues the call, e.g.
  // stub->async()->Caption(...). `request` is filled by the caller before Start.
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
      if (!status.ok()) {
        absl::Status s = common::FromGrpcStatus(status);
        status_ = absl::Status(s.code(), absl::StrCat(name_, ": ", s.message()));
      }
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

// The scene work a turn starts as soon as it has the scene, overlapping whatever
// the turn does meanwhile: Caption for an image; for regions the robot's own
// captioner made, the annotation of their captions (nothing to caption).
struct Resolver::SceneWork {
  std::unique_ptr<PendingCall<ttr::v1::CaptionRequest, ttr::v1::CaptionResponse>> caption;
  std::unique_ptr<PendingCall<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse>> annotation;
  // Captions the session's annotation cache already had (held for the turn).
  absl::flat_hash_map<std::string, std::shared_ptr<const ttr::v1::AnnotatedPhrase>> cached;
};

uint64_t TurnSeed(const std::string& session_id, int64_t turn) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit.
  auto mix = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (char c : session_id) mix(static_cast<unsigned char>(c));
  for (int i = 0; i < 8; ++i) mix(static_cast<unsigned char>((static_cast<uint64_t>(turn) >> (8 * i)) & 0xff));
  return h;
}

ttr::v1::SessionInfo ToSessionInfo(const StoredSession& s, bool with_history) {
  ttr::v1::SessionInfo info;
  info.set_robot_id(s.robot_id());
  info.set_session_id(s.session_id());
  info.set_turn(s.turn());
  info.set_session_state(s.session_state());
  *info.mutable_task() = s.task();
  *info.mutable_plan() = s.plan();
  *info.mutable_candidates() = s.candidates();
  if (s.session_state() == ttr::v1::SESSION_STATE_AWAITING_ANSWER) {
    *info.mutable_pending_question() = s.pending_question();
  }
  if (with_history) *info.mutable_history() = s.history();
  info.set_updated_unix_ms(s.updated_unix_ms());
  info.set_expires_unix_ms(s.expires_unix_ms());
  return info;
}

Resolver::Resolver(const ResolverOptions& options, const Backends* backends, SessionStore* store,
                   const DeploymentMap* map, common::Clock* clock)
    : options_(options),
      backends_(backends),
      store_(store),
      map_(map),
      clock_(clock),
      annotations_(options.annotation_cache, clock) {}

absl::Mutex& Resolver::RobotMutex(const std::string& robot_id) {
  return robot_mutexes_[TurnSeed(robot_id, 0) % robot_mutexes_.size()];
}

std::string Resolver::NewSessionId(const std::string& robot_id) {
  thread_local std::mt19937_64 random(std::random_device{}());
  char hex[17];
  snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(random()));
  return absl::StrCat(robot_id, "-", hex);
}

namespace {

// Passes a store result through, counting a failure in ttr_store_errors_total{op}.
template <typename T>
T CountStoreFailure(T result, const char* op) {
  if (!result.ok()) common::CountStoreError(op);
  return result;
}

// Metrics of one applied turn: questions asked and finished conversations.
void CountAppliedTurn(const ttr::v1::ResolveRequest& request,
                      const ttr::v1::ResolveResponse& response) {
  const std::string state =
      ttr::v1::AmbiguityState_Name(response.state()).substr(sizeof("AMBIGUITY_STATE_") - 1);
  if (response.has_question()) common::CountQuestionAsked(state);
  if (response.session_state() == ttr::v1::SESSION_STATE_GROUNDED && response.has_plan()) {
    common::CountConversationEnded("grounded");
  } else if (response.session_state() == ttr::v1::SESSION_STATE_ABORTED) {
    common::CountConversationEnded(request.has_cancel() ? "cancelled" : "aborted");
  }
}

}  // namespace

absl::StatusOr<ttr::v1::ResolveResponse> Resolver::Resolve(const ttr::v1::ResolveRequest& request,
                                                           absl::Time deadline) {
  const std::string& robot = request.robot_id();
  absl::MutexLock lock(&RobotMutex(robot));
  const std::string request_bytes = request.SerializeAsString();
  for (int attempt = 0; attempt <= options_.max_store_retries; ++attempt) {
    TTR_ASSIGN_OR_RETURN(std::optional<StoredSession> stored,
                         CountStoreFailure(store_->Get(robot), "get"));
    if (stored && stored->last_request() == request_bytes) return stored->last_response();
    const int64_t current = stored ? stored->turn() : 0;
    const bool may_start = !stored || request.turn() == current ||
                           (Finished(*stored) && request.turn() == 0);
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
    Turn t;
    t.robot_id = robot;
    t.new_turn = current + 1;
    t.deadline = deadline;
    if (stored) t.s = std::move(*stored);
    TTR_RETURN_IF_ERROR(Apply(request, t));

    // Finish the session record and the response.
    StoredSession& s = t.s;
    const absl::Time now = clock_->Now();
    s.set_robot_id(robot);
    s.set_turn(t.new_turn);
    s.set_updated_unix_ms(absl::ToUnixMillis(now));
    s.set_expires_unix_ms(absl::ToUnixMillis(now + options_.ttl));
    ttr::v1::HistoryEntry* h = s.add_history();
    h->set_turn(t.new_turn);
    h->set_kind(KindName(request));
    h->set_text(request.has_instruct()  ? request.instruct().instruction()
                : request.has_answer()  ? request.answer().text()
                : request.has_cancel()  ? request.cancel().reason()
                                        : "");
    h->set_response(t.say);
    if (s.history_size() > options_.max_history) {
      s.mutable_history()->DeleteSubrange(0, s.history_size() - options_.max_history);
    }
    ttr::v1::ResolveResponse response;
    response.set_session_id(s.session_id());
    response.set_turn(t.new_turn);
    response.set_session_state(s.session_state());
    response.set_state(s.state());
    *response.mutable_candidates() = s.candidates();
    switch (s.session_state()) {
      case ttr::v1::SESSION_STATE_ABORTED: response.set_abort_reason(s.abort_reason()); break;
      case ttr::v1::SESSION_STATE_AWAITING_ANSWER:
        *response.mutable_question() = s.pending_question();
        break;
      default: *response.mutable_plan() = s.plan(); break;
    }
    response.set_say(t.say);
    *response.mutable_task() = s.task();
    s.set_last_request(request_bytes);
    *s.mutable_last_response() = response;
    TTR_ASSIGN_OR_RETURN(bool written,
                         CountStoreFailure(store_->CompareAndSet(robot, current, s), "put"));
    if (written) {
      CountAppliedTurn(request, response);
      return response;
    }
    // Another server applied a turn meanwhile: re-read and decide again.
  }
  return absl::AbortedError(absl::StrCat("robot ", robot,
                                         ": concurrent turns kept conflicting; retry the turn"));
}

absl::Status Resolver::Apply(const ttr::v1::ResolveRequest& request, Turn& t) {
  const SessionState state = t.s.session_state();
  switch (request.kind_case()) {
    case ttr::v1::ResolveRequest::kInstruct: return Instruct(request.instruct(), t);
    case ttr::v1::ResolveRequest::kObserve:
      if (state != ttr::v1::SESSION_STATE_AWAITING_SCENE &&
          state != ttr::v1::SESSION_STATE_AWAITING_ANSWER) {
        return absl::FailedPreconditionError(
            absl::StrCat("observe: robot ", request.robot_id(), "'s session is ",
                         ttr::v1::SessionState_Name(state), "; no task waits for a scene"));
      }
      return Observe(request.observe().scene(), t);
    case ttr::v1::ResolveRequest::kAnswer:
      if (state != ttr::v1::SESSION_STATE_AWAITING_ANSWER) {
        return absl::FailedPreconditionError(
            absl::StrCat("answer: robot ", request.robot_id(), "'s session is ",
                         ttr::v1::SessionState_Name(state), "; no question is pending"));
      }
      return Answer(request.answer().text(), t);
    case ttr::v1::ResolveRequest::kCancel: return Cancel(request.cancel().reason(), t);
    default: return absl::InvalidArgumentError("kind: set one of instruct, observe, answer, cancel");
  }
}

absl::Status Resolver::Instruct(const ttr::v1::Instruct& instruct, Turn& t) {
  StoredSession& s = t.s;
  s.Clear();
  s.set_robot_id(t.robot_id);
  s.set_session_id(NewSessionId(t.robot_id));
  s.set_instruction(instruct.instruction());
  s.set_visual_argument(-1);
  s.set_session_state(ttr::v1::SESSION_STATE_IDLE);
  // Caption the scene (and annotate its captions) while the instruction is
  // parsed: they are independent.
  if (instruct.has_scene()) StartScene(instruct.scene(), t);
  auto& parse_request = *t.New<ttr::v1::ParseInstructionRequest>();
  parse_request.set_text(instruct.instruction());
  parse_request.set_describe_arguments(true);  // The visual one's annotation comes back with it.
  auto& parsed = *t.New<ttr::v1::ParseInstructionResponse>();
  TTR_RETURN_IF_ERROR(Call("language.ParseInstruction", backends_->language.get(),
                           &ttr::v1::LanguageService::Stub::ParseInstruction, parse_request,
                           &parsed, t.deadline));
  if (parsed.argument_descriptions_size() != parsed.task().arguments_size()) {
    return absl::InternalError(absl::StrCat(
        "language.ParseInstruction: returned ", parsed.argument_descriptions_size(),
        " argument descriptions for ", parsed.task().arguments_size(), " arguments"));
  }
  *s.mutable_task() = parsed.task();
  const ttr::v1::Task& task = s.task();
  const std::optional<TaskKind> kind = TaskKindFromProto(task.type());
  if (!kind) {
    Abort("the instruction could not be parsed into a task",
          "Sorry, I didn't understand what to do. Could you say it another way?", t);
    return absl::OkStatus();
  }
  // The argument grounded visually: the object, the device, or a motion goal
  // that the map does not know.
  for (int i = 0; i < task.arguments_size() && s.visual_argument() < 0; ++i) {
    const ttr::v1::Argument& a = task.arguments(i);
    const bool visual =
        *kind == TaskKind::kChangeState ? a.role() == ttr::v1::ROLE_DEVICE
        : *kind == TaskKind::kMotion    ? a.role() == ttr::v1::ROLE_GOAL && map_->Find(a.text()) == nullptr
                                        : a.role() == ttr::v1::ROLE_OBJECT;
    if (visual) {
      s.set_visual_argument(i);
      t.description = parsed.mutable_argument_descriptions(i);
      s.set_description(t.description->text());
    }
  }
  absl::Status planned = Replan(StartLocation::kElsewhere, t);
  if (!planned.ok()) {
    Abort(std::string(planned.message()),
          absl::StrCat("Sorry, I can't plan that: ", planned.message(), "."), t);
    return absl::OkStatus();
  }
  if (s.visual_argument() < 0) {
    s.set_session_state(ttr::v1::SESSION_STATE_GROUNDED);
    t.say = absl::StrCat("OK, I'll ", absl::AsciiStrToLower(s.instruction()), ".");
    if (*kind == TaskKind::kMotion) {
      for (const auto& a : task.arguments()) {
        if (a.role() == ttr::v1::ROLE_GOAL) t.say = absl::StrCat("OK, I'll go ", a.text(), ".");
      }
    }
    return absl::OkStatus();
  }
  s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_SCENE);
  if (instruct.has_scene()) return Observe(instruct.scene(), t);
  std::string where;
  for (const auto& a : task.arguments()) {
    if (a.role() != ttr::v1::ROLE_SOURCE && a.role() != ttr::v1::ROLE_AREA) continue;
    const MapArea* area = map_->Find(a.text());
    where = area ? absl::StrCat(" in the ", area->name) : absl::StrCat(" ", a.text());
  }
  t.say = absl::StrCat("OK, I'll look for ", s.description(), where, ".");
  return absl::OkStatus();
}

std::shared_ptr<const ttr::v1::AnnotatedPhrase> Resolver::CachedAnnotation(absl::string_view text) {
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = annotations_.Get(text);
  SessionAnnotationCache().Record(hit != nullptr);
  return hit;
}

void Resolver::StartScene(const ttr::v1::Scene& scene, Turn& t) {
  t.scene = std::make_unique<SceneWork>();
  if (!scene.has_regions()) {  // An image: the captioning service makes the regions.
    t.scene->caption =
        std::make_unique<PendingCall<ttr::v1::CaptionRequest, ttr::v1::CaptionResponse>>(
            "captioning.Caption", t.deadline, &t.arena);
    ttr::v1::CaptionRequest& caption = t.scene->caption->request();
    *caption.mutable_scene() = scene;
    caption.set_max_regions(options_.max_regions);
    t.scene->caption->Start(backends_->captioning.get(), [](auto* async, auto... args) {
      async->Caption(args...);
    });
    return;
  }
  // Regions from the robot's own captioner need no captioning (DESIGN.md 2).
  if (scene.regions().regions_size() == 0) return;
  // The captions as sent, each distinct one once; GroundDescription annotates
  // whatever this misses (captions past the batch limit, a rephrased description).
  t.scene->annotation =
      std::make_unique<PendingCall<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse>>(
          "language.Annotate", t.deadline, &t.arena);
  ttr::v1::AnnotateRequest& annotate = t.scene->annotation->request();
  annotate.set_with_vectors(true);
  absl::flat_hash_set<absl::string_view> seen;
  auto want = [&](absl::string_view text) {
    if (text.empty() || !seen.insert(text).second) return;
    std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = CachedAnnotation(text);
    if (hit != nullptr) {
      t.scene->cached.emplace(std::string(text), std::move(hit));
    } else if (annotate.phrases_size() < kMaxPhrasesPerAnnotate) {
      annotate.add_phrases(text.data(), text.size());
    }
  };
  // An Observe already knows the description (an Instruct learns it from the parse).
  want(t.s.description());
  for (const ttr::v1::Region& r : scene.regions().regions()) want(r.caption());
  if (annotate.phrases_size() == 0) {  // Everything was cached.
    t.scene->annotation.reset();
    return;
  }
  t.scene->annotation->Start(backends_->language.get(), [](auto* async, auto... args) {
    async->Annotate(args...);
  });
}

absl::Status Resolver::Observe(const ttr::v1::Scene& scene, Turn& t) {
  if (t.scene == nullptr) StartScene(scene, t);
  TTR_RETURN_IF_ERROR(CaptionScene(scene, t));
  t.s.set_unclear_answers(0);
  t.s.set_pending_is_description_request(false);
  return GroundDescription(t);
}

absl::Status Resolver::CaptionScene(const ttr::v1::Scene& scene, Turn& t) {
  if (t.scene->caption == nullptr) {  // The robot sent regions (at most max_regions kept).
    auto* regions = t.s.mutable_scene_regions()->mutable_regions();
    const auto& given = scene.regions().regions();
    const int keep = options_.max_regions > 0 ? std::min(options_.max_regions, given.size())
                                              : given.size();
    regions->Clear();
    regions->Reserve(keep);
    for (int i = 0; i < keep; ++i) *regions->Add() = given[i];
    if (scene.has_image_size()) {
      *t.s.mutable_image_size() = scene.image_size();
    } else {
      t.s.clear_image_size();
    }
    return absl::OkStatus();
  }
  TTR_RETURN_IF_ERROR(t.scene->caption->Wait());
  ttr::v1::CaptionResponse& response = t.scene->caption->response();
  t.s.mutable_scene_regions()->mutable_regions()->Swap(response.mutable_regions());
  if (response.has_image_size()) {
    *t.s.mutable_image_size() = response.image_size();
  } else if (scene.has_image_size()) {
    *t.s.mutable_image_size() = scene.image_size();
  } else {
    t.s.clear_image_size();
  }
  return absl::OkStatus();
}

absl::Status Resolver::GroundDescription(Turn& t) {
  StoredSession& s = t.s;
  const auto& regions = s.scene_regions().regions();
  // Annotations (with the class vectors for SWI) by text: the scene's captions
  // annotated when the scene arrived, then the description and whatever those
  // miss, in batches of at most kMaxPhrasesPerAnnotate.
  // The missing batches go out before the early one is waited for, so the
  // description (known only after the parse) overlaps the captions' annotation.
  using PendingAnnotate = PendingCall<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse>;
  PendingAnnotate* early =
      t.scene != nullptr && t.scene->annotation != nullptr ? t.scene->annotation.get() : nullptr;
  // Annotations on the turn's arena (`by_text`: ours to move) and those the
  // session's cache holds (`cached`: shared, copied).
  AnnotationsByText by_text;
  absl::flat_hash_map<absl::string_view, std::shared_ptr<const ttr::v1::AnnotatedPhrase>> cached;
  if (t.description != nullptr && t.description->text() == s.description()) {
    by_text.emplace(s.description(), t.description);
  }
  if (t.scene != nullptr) cached.insert(t.scene->cached.begin(), t.scene->cached.end());
  if (early != nullptr) {
    for (const std::string& text : early->request().phrases()) by_text.emplace(text, nullptr);
  }
  std::vector<absl::string_view> missing;
  auto need = [&](absl::string_view text) {
    if (by_text.contains(text) || cached.contains(text)) return;
    std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = CachedAnnotation(text);
    if (hit != nullptr) {
      cached.emplace(text, std::move(hit));
    } else {
      by_text.emplace(text, nullptr);
      missing.push_back(text);
    }
  };
  need(s.description());
  for (const ttr::v1::Region& r : regions) need(r.caption());
  std::vector<std::unique_ptr<PendingAnnotate>> batches;
  for (size_t from = 0; from < missing.size(); from += kMaxPhrasesPerAnnotate) {
    batches.push_back(std::make_unique<PendingAnnotate>("language.Annotate", t.deadline, &t.arena));
    ttr::v1::AnnotateRequest& annotate = batches.back()->request();
    annotate.set_with_vectors(true);
    for (size_t i = from; i < std::min(missing.size(), from + kMaxPhrasesPerAnnotate); ++i) {
      annotate.add_phrases(missing[i].data(), missing[i].size());
    }
    batches.back()->Start(backends_->language.get(),
                          [](auto* async, auto... args) { async->Annotate(args...); });
  }
  if (early != nullptr) batches.push_back(std::move(t.scene->annotation));
  for (const auto& batch : batches) {
    TTR_RETURN_IF_ERROR(batch->Wait());
    TTR_RETURN_IF_ERROR(CollectAnnotations(batch->request(), batch->response(), &by_text));
    for (int i = 0; i < batch->request().phrases_size(); ++i) {
      annotations_.Put(batch->request().phrases(i), batch->response().phrases(i));
    }
  }
  // A cached annotation is copied; one of the turn's moves (a swap within the
  // arena) into its first use and is copied from there into any later one (two
  // regions with the same caption).
  absl::flat_hash_set<absl::string_view> moved;
  auto take = [&](absl::string_view text, ttr::v1::AnnotatedPhrase* into) {
    if (auto it = cached.find(text); it != cached.end()) {
      *into = *it->second;
      return;
    }
    ttr::v1::AnnotatedPhrase*& from = by_text[text];
    if (moved.insert(text).second) {
      into->Swap(from);
    } else {
      *into = *from;
    }
    from = into;
  };
  auto& ground = *t.New<ttr::v1::GroundRequest>();
  take(s.description(), ground.mutable_argument());
  for (int i = 0; i < regions.size(); ++i) {
    ttr::v1::AnnotatedRegion* r = ground.add_regions();
    *r->mutable_region() = regions[i];
    take(regions[i].caption(), r->mutable_caption());
  }
  if (s.has_image_size()) *ground.mutable_image_size() = s.image_size();
  auto& grounded = *t.New<ttr::v1::GroundResponse>();
  TTR_RETURN_IF_ERROR(Call("grounding.Ground", backends_->grounding.get(),
                           &ttr::v1::GroundingService::Stub::Ground, ground, &grounded,
                           t.deadline));
  ground.mutable_argument()->clear_class_vectors();
  *s.mutable_annotated_argument() = ground.argument();
  s.set_state(grounded.state());
  common::CountStateDecided(
      ttr::v1::AmbiguityState_Name(grounded.state()).substr(sizeof("AMBIGUITY_STATE_") - 1));
  s.mutable_candidates()->Swap(grounded.mutable_candidates());
  s.clear_grounded_object();
  if (grounded.state() == ttr::v1::AMBIGUITY_STATE_NQ) {
    if (grounded.grounded_index() < 0 || grounded.grounded_index() >= s.candidates_size()) {
      return absl::InternalError(absl::StrCat("grounding.Ground: state NQ with grounded_index ",
                                              grounded.grounded_index(), " outside the ",
                                              s.candidates_size(), " candidates"));
    }
    return GroundTo(grounded.grounded_index(), t);
  }
  return AskQuestion(0, t);
}

absl::Status Resolver::GroundTo(int candidate, Turn& t) {
  StoredSession& s = t.s;
  *s.mutable_grounded_object() = s.candidates(candidate);
  s.clear_pending_question();
  s.set_pending_is_description_request(false);
  absl::Status planned = Replan(StartLocation::kObjectLocation, t);
  if (!planned.ok()) {
    Abort(std::string(planned.message()),
          absl::StrCat("Sorry, I can't plan that: ", planned.message(), "."), t);
    return absl::OkStatus();
  }
  s.set_session_state(ttr::v1::SESSION_STATE_GROUNDED);
  auto& ask = *t.New<ttr::v1::AskRequest>();
  ask.set_state(ttr::v1::AMBIGUITY_STATE_NQ);
  if (s.state() == ttr::v1::AMBIGUITY_STATE_NQ) {
    *ask.mutable_argument() = s.annotated_argument();
  } else {
    // Grounded by an answer: the acknowledgement names what was chosen ("OK, I'll
    // bring the white cup"), not the words of the instruction ("the cup").
    const ttr::v1::Candidate& chosen = s.grounded_object();
    ttr::v1::AnnotatedPhrase* described = ask.mutable_argument();
    described->set_text(absl::StrCat("the ", chosen.caption()));
    described->set_object_head(chosen.object_head());
    *described->mutable_attributes() = chosen.attributes();
    described->set_landmark(s.annotated_argument().landmark());
  }
  *ask.add_candidates() = s.grounded_object();
  ask.set_task(s.task().type());
  ask.set_seed(TurnSeed(s.session_id(), t.new_turn));
  ask.set_attempt(0);
  if (s.has_image_size()) *ask.mutable_image_size() = s.image_size();
  ask.set_task_text(s.instruction());
  auto& asked = *t.New<ttr::v1::AskResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Ask", backends_->dialogue.get(),
                           &ttr::v1::DialogueService::Stub::Ask, ask, &asked, t.deadline));
  t.say = asked.acknowledgement().empty() ? "OK." : asked.acknowledgement();
  return absl::OkStatus();
}

absl::Status Resolver::AskQuestion(int attempt, Turn& t) {
  StoredSession& s = t.s;
  if (attempt == 0) {
    if (s.questions_asked() >= options_.max_questions) {
      Abort(absl::StrCat("no object agreed on after ", s.questions_asked(), " questions"),
            "Sorry, I couldn't work out which one you mean, so I'll stop here.", t);
      return absl::OkStatus();
    }
    s.set_unclear_answers(0);
  }
  auto& ask = *t.New<ttr::v1::AskRequest>();
  ask.set_state(s.state());
  *ask.mutable_argument() = s.annotated_argument();
  *ask.mutable_candidates() = s.candidates();
  ask.set_task(s.task().type());
  ask.set_seed(TurnSeed(s.session_id(), t.new_turn));
  ask.set_attempt(attempt);
  if (s.has_image_size()) *ask.mutable_image_size() = s.image_size();
  ask.set_task_text(s.instruction());
  auto& asked = *t.New<ttr::v1::AskResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Ask", backends_->dialogue.get(),
                           &ttr::v1::DialogueService::Stub::Ask, ask, &asked, t.deadline));
  if (!asked.has_question() || asked.question().text().empty()) {
    return absl::InternalError(absl::StrCat("dialogue.Ask: no question for state ",
                                            ttr::v1::AmbiguityState_Name(s.state())));
  }
  s.mutable_pending_question()->Swap(asked.mutable_question());
  s.set_pending_is_description_request(false);
  if (attempt == 0) s.set_questions_asked(s.questions_asked() + 1);
  s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_ANSWER);
  t.say = s.pending_question().text();
  return absl::OkStatus();
}

absl::Status Resolver::AskForDescription(int attempt, Turn& t) {
  static constexpr const char* kFirst[] = {
      "OK, not that one. What should I look for instead?",
      "All right. Can you describe the one you want?",
      "OK. Which object should I take instead?"};
  static constexpr const char* kAgain[] = {
      "Sorry, I didn't get that. Can you describe the object, like \"the blue mug\"?",
      "Sorry, I didn't catch that. Which object do you mean? For example \"the small glass\"."};
  StoredSession& s = t.s;
  const uint64_t seed = TurnSeed(s.session_id(), t.new_turn);
  const int phrasing = attempt == 0 ? static_cast<int>(seed % 3) : static_cast<int>(seed % 2);
  ttr::v1::Question* q = s.mutable_pending_question();
  q->Clear();
  q->set_text(attempt == 0 ? kFirst[phrasing] : kAgain[phrasing]);
  q->set_expected_answer(ttr::v1::ANSWER_KIND_DESCRIPTION);
  q->set_state(s.state());
  q->set_phrasing(phrasing);
  s.set_pending_is_description_request(true);
  if (attempt == 0) s.set_unclear_answers(0);
  s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_ANSWER);
  t.say = q->text();
  return absl::OkStatus();
}

absl::Status Resolver::Answer(const std::string& text, Turn& t) {
  StoredSession& s = t.s;
  auto& interpret = *t.New<ttr::v1::InterpretRequest>();
  interpret.set_answer(text);
  {
    auto& annotate = *t.New<ttr::v1::AnnotateRequest>();
    annotate.add_phrases(text);
    auto& annotated = *t.New<ttr::v1::AnnotateResponse>();
    TTR_RETURN_IF_ERROR(Call("language.Annotate", backends_->language.get(),
                             &ttr::v1::LanguageService::Stub::Annotate, annotate, &annotated,
                             t.deadline));
    if (annotated.phrases_size() == 1) {
      interpret.mutable_annotated_answer()->Swap(annotated.mutable_phrases(0));
    }
  }
  *interpret.mutable_question() = s.pending_question();
  *interpret.mutable_candidates() = s.candidates();
  *interpret.mutable_argument() = s.annotated_argument();
  if (s.has_image_size()) *interpret.mutable_image_size() = s.image_size();
  auto& meaning = *t.New<ttr::v1::InterpretResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Interpret", backends_->dialogue.get(),
                           &ttr::v1::DialogueService::Stub::Interpret, interpret, &meaning,
                           t.deadline));
  const int n = s.candidates_size();
  const bool valid_choice = meaning.has_choice() && meaning.choice() >= 0 && meaning.choice() < n;
  // The candidate a yes/no question was about: the first that names the object.
  int asked_about = -1;
  for (int i = 0; i < n && asked_about < 0; ++i) {
    if (s.candidates(i).matches_argument()) asked_about = i;
  }
  switch (meaning.act()) {
    case ttr::v1::ANSWER_ACT_AFFIRM:
      if (s.pending_is_description_request()) return Unclear(t);
      if (s.pending_question().options_size() == 1 &&
          s.pending_question().options(0).candidate_index() >= 0 &&
          s.pending_question().options(0).candidate_index() < n) {
        return GroundTo(s.pending_question().options(0).candidate_index(), t);
      }
      if (s.pending_question().expected_answer() == ttr::v1::ANSWER_KIND_YES_NO && n > 0) {
        return GroundTo(asked_about >= 0 ? asked_about : 0, t);
      }
      return Unclear(t);
    case ttr::v1::ANSWER_ACT_SELECT:
      return valid_choice ? GroundTo(meaning.choice(), t) : Unclear(t);
    case ttr::v1::ANSWER_ACT_ANY:
      if (asked_about >= 0) return GroundTo(asked_about, t);
      if (n > 0 && s.state() != ttr::v1::AMBIGUITY_STATE_NF) return GroundTo(0, t);
      return Unclear(t);
    case ttr::v1::ANSWER_ACT_DENY:
      s.set_denials(s.denials() + 1);
      if (s.state() == ttr::v1::AMBIGUITY_STATE_NF || s.pending_is_description_request() ||
          s.denials() > 1) {
        Abort("the person declined the objects the robot found",
              "OK, I'll stop here. Tell me if you want something else.", t);
        return absl::OkStatus();
      }
      return AskForDescription(0, t);
    case ttr::v1::ANSWER_ACT_REPHRASE:
      if (valid_choice) return GroundTo(meaning.choice(), t);
      if (meaning.new_description().empty()) return Unclear(t);
      s.set_description(meaning.new_description());
      return GroundDescription(t);
    case ttr::v1::ANSWER_ACT_ABORT:
      Abort("the person asked to stop", "OK, I'll stop.", t);
      return absl::OkStatus();
    default: return Unclear(t);
  }
}

absl::Status Resolver::Unclear(Turn& t) {
  StoredSession& s = t.s;
  if (s.unclear_answers() >= 1) {
    Abort("the answers could not be understood",
          "Sorry, I still don't understand, so I'll stop here. You can give me the task again.", t);
    return absl::OkStatus();
  }
  s.set_unclear_answers(1);
  return s.pending_is_description_request() ? AskForDescription(1, t) : AskQuestion(1, t);
}

absl::Status Resolver::Cancel(const std::string& reason, Turn& t) {
  Abort(reason.empty() ? "cancelled" : absl::StrCat("cancelled: ", reason),
        "OK, I've cancelled the task.", t);
  return absl::OkStatus();
}

void Resolver::Abort(const std::string& reason, const std::string& say, Turn& t) {
  t.s.set_session_state(ttr::v1::SESSION_STATE_ABORTED);
  t.s.set_abort_reason(reason);
  t.s.clear_pending_question();
  t.s.set_pending_is_description_request(false);
  t.s.clear_plan();
  t.say = say;
}

absl::Status Resolver::Replan(StartLocation start, Turn& t) {
  StoredSession& s = t.s;
  const ttr::v1::Task& task = s.task();
  PlanningProblem problem;
  problem.task = *TaskKindFromProto(task.type());
  problem.start = start;
  std::map<RoleKind, const ttr::v1::Argument*> by_role;
  for (const ttr::v1::Argument& a : task.arguments()) {
    std::optional<RoleKind> role = RoleKindFromProto(a.role());
    if (!role) continue;
    problem.roles.insert(*role);
    by_role.emplace(*role, &a);  // The first span of each role.
  }
  std::optional<RoleKind> visual;
  if (s.visual_argument() >= 0) {
    visual = RoleKindFromProto(task.arguments(s.visual_argument()).role());
    if (visual) problem.visual.insert(*visual);
  }
  TTR_ASSIGN_OR_RETURN(std::vector<PlanStep> steps, MakePlan(problem, options_.planner));
  ttr::v1::Plan plan;
  bool complete = true;
  for (const PlanStep& step : steps) {
    ttr::v1::PlanAction* action = plan.add_actions();
    action->set_type(ToProto(step.action));
    for (RoleKind role : step.roles) {
      ttr::v1::ActionArgument* arg = action->add_arguments();
      arg->set_role(ToProto(role));
      auto it = by_role.find(role);
      arg->set_text(it != by_role.end() ? it->second->text() : "me");
      if (visual && role == *visual) {
        arg->set_text(s.description());
        if (s.has_grounded_object()) {
          *arg->mutable_object() = s.grounded_object();
          arg->set_grounded(true);
        }
      } else if (role == RoleKind::kState) {
        arg->set_grounded(true);  // A value ("on"), not a thing to find.
      } else if (const MapArea* area = map_->Find(arg->text())) {
        ttr::v1::MapLocation* location = arg->mutable_location();
        location->set_name(area->name);
        location->set_x(area->x);
        location->set_y(area->y);
        location->set_theta(area->theta);
        arg->set_grounded(true);
      } else if (role == RoleKind::kBeneficiary && NamesTheSpeaker(arg->text())) {
        arg->set_grounded(true);  // The person who gave the task.
      }
      complete = complete && arg->grounded();
    }
  }
  plan.set_complete(complete);
  s.mutable_plan()->Swap(&plan);
  return absl::OkStatus();
}

absl::StatusOr<ttr::v1::SessionInfo> Resolver::GetSession(const std::string& robot_id) {
  TTR_ASSIGN_OR_RETURN(std::optional<StoredSession> stored, store_->Get(robot_id));
  if (!stored) {
    return absl::NotFoundError(absl::StrCat("robot ", robot_id, " has no live session"));
  }
  return ToSessionInfo(*stored, /*with_history=*/true);
}

absl::StatusOr<bool> Resolver::EndSession(const std::string& robot_id) {
  absl::MutexLock lock(&RobotMutex(robot_id));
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
