#include "services/session/turn_runner.h"

#include "absl/strings/str_cat.h"
#include "common/metrics.h"
#include "common/status_macros.h"
#include "services/session/dialogue_requests.h"
#include "services/session/downstream_call.h"
#include "services/session/plan_builder.h"
#include "services/session/plan_proto.h"

namespace session {

// Candidates a question may offer (the dialogue service's default limit).
constexpr int kMaxCandidatesAsked = 64;

using ttr::v1::StoredSession;

namespace {

// The dialogue saying for stopping because of `cause`.
ttr::v1::Saying AbortSaying(AbortCause cause) {
  switch (cause) {
    case AbortCause::kNotUnderstood: return ttr::v1::SAYING_NOT_UNDERSTOOD;
    case AbortCause::kCannotPlan: return ttr::v1::SAYING_CANNOT_PLAN;
    case AbortCause::kTooManyQuestions: return ttr::v1::SAYING_TOO_MANY_QUESTIONS;
    case AbortCause::kDeclined: return ttr::v1::SAYING_DECLINED;
    case AbortCause::kStopped: return ttr::v1::SAYING_STOPPED;
    case AbortCause::kStillUnclear: return ttr::v1::SAYING_STILL_UNCLEAR;
    case AbortCause::kCancelled: return ttr::v1::SAYING_CANCELLED;
  }
  return ttr::v1::SAYING_STOPPED;
}

AnswerAct ActFromProto(ttr::v1::AnswerAct act) {
  switch (act) {
    case ttr::v1::ANSWER_ACT_AFFIRM: return AnswerAct::kAffirm;
    case ttr::v1::ANSWER_ACT_DENY: return AnswerAct::kDeny;
    case ttr::v1::ANSWER_ACT_SELECT: return AnswerAct::kSelect;
    case ttr::v1::ANSWER_ACT_ANY: return AnswerAct::kAny;
    case ttr::v1::ANSWER_ACT_REPHRASE: return AnswerAct::kRephrase;
    case ttr::v1::ANSWER_ACT_ABORT: return AnswerAct::kAbort;
    default: return AnswerAct::kUnclear;
  }
}

// The pending question of `s` as the conversation's rules see it.
PendingQuestion PendingOf(const StoredSession& s) {
  PendingQuestion p;
  p.candidates = s.candidates_size();
  for (int i = 0; i < p.candidates && p.asked_about < 0; ++i) {
    if (s.candidates(i).matches_argument()) p.asked_about = i;
  }
  const ttr::v1::Question& q = s.pending_question();
  if (q.options_size() == 1) p.single_option = q.options(0).candidate_index();
  p.yes_no = q.expected_answer() == ttr::v1::ANSWER_KIND_YES_NO;
  p.description_request = s.pending_is_description_request();
  p.not_found = s.state() == ttr::v1::AMBIGUITY_STATE_NF;
  p.denials = s.denials();
  p.unclear_answers = s.unclear_answers();
  return p;
}

// Whether grounding can take `argument` as naming an object: it has an object
// head, or a token tagged object, or a noun that is no landmark (as
// grounding's own test). "that", "it" and "the" name none.
bool NamesAnObject(const ttr::v1::AnnotatedPhrase& argument) {
  if (!argument.object_head().empty()) return true;
  for (const ttr::v1::Token& token : argument.tokens()) {
    if (token.semantic_class() == ttr::v1::SEMANTIC_CLASS_OBJECT) return true;
    if (token.pos() == "n" && token.semantic_class() != ttr::v1::SEMANTIC_CLASS_SPATIAL_LANDMARK) {
      return true;
    }
  }
  return false;
}

}  // namespace

TurnRunner::TurnRunner(const ResolverOptions& options, const Backends* backends,
                       const DeploymentMap* map, RandomSource* random, common::Clock* clock)
    : options_(options),
      backends_(backends),
      map_(map),
      random_(random),
      scenes_(options.annotation_cache, options.max_regions, backends, clock, options.metrics) {}

absl::Status TurnRunner::Apply(const ttr::v1::ResolveRequest& request, Turn& t) {
  const ttr::v1::SessionState state = t.s.session_state();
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
    case ttr::v1::ResolveRequest::kCancel:
      return Abort(AbortCause::kCancelled, request.cancel().reason(), t);
    default: return absl::InvalidArgumentError("kind: set one of instruct, observe, answer, cancel");
  }
}

absl::Status TurnRunner::Instruct(const ttr::v1::Instruct& instruct, Turn& t) {
  StoredSession& s = t.s;
  s.Clear();
  s.set_robot_id(t.robot_id);
  s.set_session_id(NewSessionId(t.robot_id, *random_));
  s.set_instruction(instruct.instruction());
  s.set_visual_argument(-1);
  s.set_session_state(ttr::v1::SESSION_STATE_IDLE);
  // Caption the scene (and annotate its captions) while the instruction is
  // parsed: they are independent.
  if (instruct.has_scene()) scenes_.Start(instruct.scene(), t);
  auto& parse_request = *t.New<ttr::v1::ParseInstructionRequest>();
  parse_request.set_text(instruct.instruction());
  parse_request.set_describe_arguments(true);  // The visual one's annotation comes back with it,
  parse_request.set_describe_without_vectors(true);  // without vectors: grounding has its own.
  auto& parsed = *t.New<ttr::v1::ParseInstructionResponse>();
  TTR_RETURN_IF_ERROR(Call("language.ParseInstruction", backends_->language.get(),
                           &LanguageBackend::ParseInstruction, parse_request,
                           &parsed, t.deadline));
  if (parsed.argument_descriptions_size() != parsed.task().arguments_size()) {
    return absl::InternalError(absl::StrCat(
        "language.ParseInstruction: returned ", parsed.argument_descriptions_size(),
        " argument descriptions for ", parsed.task().arguments_size(), " arguments"));
  }
  *s.mutable_task() = parsed.task();
  const std::optional<TaskKind> kind = TaskKindFromProto(s.task().type());
  if (!kind) return Abort(AbortCause::kNotUnderstood, "", t);
  const int visual = VisualArgumentIndex(s.task(), *kind, *map_);
  if (visual >= 0) {
    s.set_visual_argument(visual);
    t.description = parsed.mutable_argument_descriptions(visual);
    s.set_description(t.description->text());
  }
  return StartTask(instruct, t);
}

absl::Status TurnRunner::StartTask(const ttr::v1::Instruct& instruct, Turn& t) {
  StoredSession& s = t.s;
  const ttr::v1::Task& task = s.task();
  absl::Status planned = Replan(StartLocation::kElsewhere, t);
  if (!planned.ok()) return Abort(AbortCause::kCannotPlan, std::string(planned.message()), t);
  if (s.visual_argument() < 0) {
    s.set_session_state(ttr::v1::SESSION_STATE_GROUNDED);
    auto& say = *t.New<ttr::v1::SayRequest>();
    say.set_saying(ttr::v1::SAYING_WILL_DO);
    say.set_task_text(s.instruction());
    if (task.type() == ttr::v1::TASK_TYPE_MOTION) {
      for (const auto& a : task.arguments()) {
        if (a.role() == ttr::v1::ROLE_GOAL) say.set_goal(a.text());
      }
    }
    return Say(say, t).status();
  }
  if (instruct.has_scene()) {
    s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_SCENE);
    return Observe(instruct.scene(), t);
  }
  if (t.description != nullptr && !NamesAnObject(*t.description)) return AskForObject(t);
  return LookFor(t);
}

absl::Status TurnRunner::LookFor(Turn& t) {
  StoredSession& s = t.s;
  s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_SCENE);
  auto& say = *t.New<ttr::v1::SayRequest>();
  say.set_saying(ttr::v1::SAYING_WILL_LOOK);
  say.set_object(s.description());
  for (const auto& a : s.task().arguments()) {
    if (a.role() != ttr::v1::ROLE_SOURCE && a.role() != ttr::v1::ROLE_AREA) continue;
    const MapArea* area = map_->Find(a.text());
    say.set_area(area ? area->name : "");  // The last such span wins.
    say.set_place(area ? "" : a.text());
  }
  return Say(say, t).status();
}

absl::Status TurnRunner::Observe(const ttr::v1::Scene& scene, Turn& t) {
  if (t.scene == nullptr) scenes_.Start(scene, t);
  TTR_RETURN_IF_ERROR(scenes_.TakeRegions(scene, t));
  t.s.set_unclear_answers(0);
  t.s.set_pending_is_description_request(false);
  return GroundDescription(t);
}

absl::Status TurnRunner::GroundDescription(Turn& t) {
  StoredSession& s = t.s;
  auto& ground = *t.New<ttr::v1::GroundRequest>();
  TTR_RETURN_IF_ERROR(scenes_.FillGroundRequest(t, &ground));
  if (!NamesAnObject(ground.argument())) return AskForObject(t);
  auto& grounded = *t.New<ttr::v1::GroundResponse>();
  TTR_RETURN_IF_ERROR(Call("grounding.Ground", backends_->grounding.get(),
                           &GroundingBackend::Ground, ground, &grounded,
                           t.deadline));
  t.ground = &ground;
  *s.mutable_annotated_argument() = ground.argument();
  s.set_state(grounded.state());
  common::CountStateDecided(options_.metrics,
      ttr::v1::AmbiguityState_Name(grounded.state()).substr(sizeof("AMBIGUITY_STATE_") - 1));
  s.mutable_candidates()->Swap(grounded.mutable_candidates());
  s.mutable_grounding_trace()->Swap(grounded.mutable_trace());  // The latest only.
  s.clear_grounded_object();
  if (grounded.state() == ttr::v1::AMBIGUITY_STATE_NQ) {
    if (grounded.grounded_index() < 0 || grounded.grounded_index() >= s.candidates_size()) {
      return absl::InternalError(absl::StrCat("grounding.Ground: state NQ with grounded_index ",
                                              grounded.grounded_index(), " outside the ",
                                              s.candidates_size(), " candidates"));
    }
    return GroundTo(grounded.grounded_index(), t);
  }
  // Dialogue takes at most kMaxCandidatesAsked candidates (services/dialogue/question.h
  // max_candidates): the question offers the best ones (Ground sorts them best first).
  if (s.candidates_size() > kMaxCandidatesAsked) {
    s.mutable_candidates()->DeleteSubrange(kMaxCandidatesAsked,
                                           s.candidates_size() - kMaxCandidatesAsked);
  }
  return AskQuestion(0, t);
}

absl::Status TurnRunner::GroundTo(int candidate, Turn& t) {
  StoredSession& s = t.s;
  *s.mutable_grounded_object() = s.candidates(candidate);
  s.clear_pending_question();
  s.set_pending_is_description_request(false);
  absl::Status planned = Replan(StartLocation::kObjectLocation, t);
  if (!planned.ok()) return Abort(AbortCause::kCannotPlan, std::string(planned.message()), t);
  s.set_session_state(ttr::v1::SESSION_STATE_GROUNDED);
  auto& ask = *t.New<ttr::v1::AskRequest>();
  FillAskRequest(s, AskFor::kAcknowledgement, 0, TurnSeed(s.session_id(), t.new_turn), t.ground,
                 &ask);
  t.ground = nullptr;  // Its regions, if any, are the AskRequest's now.
  auto& asked = *t.New<ttr::v1::AskResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Ask", backends_->dialogue.get(),
                           &DialogueBackend::Ask, ask, &asked, t.deadline));
  if (asked.acknowledgement().empty()) {
    return absl::InternalError("dialogue.Ask: no acknowledgement for state NQ");
  }
  t.say = asked.acknowledgement();
  return absl::OkStatus();
}

absl::Status TurnRunner::AskQuestion(int attempt, Turn& t) {
  StoredSession& s = t.s;
  if (attempt == 0) {
    if (!MayAskAnother(s.questions_asked(), options_.max_questions)) {
      return Abort(AbortCause::kTooManyQuestions, absl::StrCat(s.questions_asked()), t);
    }
    s.set_unclear_answers(0);
  }
  auto& ask = *t.New<ttr::v1::AskRequest>();
  FillAskRequest(s, AskFor::kQuestion, attempt, TurnSeed(s.session_id(), t.new_turn), t.ground,
                 &ask);
  t.ground = nullptr;  // Its regions, if any, are the AskRequest's now.
  auto& asked = *t.New<ttr::v1::AskResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Ask", backends_->dialogue.get(),
                           &DialogueBackend::Ask, ask, &asked, t.deadline));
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

absl::Status TurnRunner::AskForDescription(int attempt, ttr::v1::Saying saying, Turn& t) {
  StoredSession& s = t.s;
  auto& say = *t.New<ttr::v1::SayRequest>();
  say.set_saying(saying);
  say.set_seed(TurnSeed(s.session_id(), t.new_turn));
  TTR_ASSIGN_OR_RETURN(const ttr::v1::SayResponse* said, Say(say, t));
  ttr::v1::Question* q = s.mutable_pending_question();
  q->Clear();
  q->set_text(said->text());
  q->set_expected_answer(ttr::v1::ANSWER_KIND_DESCRIPTION);
  q->set_state(s.state());
  q->set_phrasing(said->phrasing());
  s.set_pending_is_description_request(true);
  if (attempt == 0) s.set_unclear_answers(0);
  s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_ANSWER);
  return absl::OkStatus();
}

absl::Status TurnRunner::AskForObject(Turn& t) {
  StoredSession& s = t.s;
  s.clear_candidates();
  s.clear_grounded_object();
  s.set_state(ttr::v1::AMBIGUITY_STATE_UNSPECIFIED);
  TTR_RETURN_IF_ERROR(AskForDescription(0, ttr::v1::SAYING_ASK_OBJECT, t));
  return absl::OkStatus();
}

absl::Status TurnRunner::Answer(const std::string& text, Turn& t) {
  StoredSession& s = t.s;
  auto& interpret = *t.New<ttr::v1::InterpretRequest>();
  interpret.set_answer(text);
  auto& annotate = *t.New<ttr::v1::AnnotateRequest>();
  annotate.add_phrases(text);
  auto& annotated = *t.New<ttr::v1::AnnotateResponse>();
  TTR_RETURN_IF_ERROR(Call("language.Annotate", backends_->language.get(),
                           &LanguageBackend::Annotate, annotate, &annotated,
                           t.deadline));
  if (annotated.phrases_size() == 1) {
    interpret.mutable_annotated_answer()->Swap(annotated.mutable_phrases(0));
  }
  FillInterpretRequest(s, &interpret);
  auto& meaning = *t.New<ttr::v1::InterpretResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Interpret", backends_->dialogue.get(),
                           &DialogueBackend::Interpret, interpret, &meaning,
                           t.deadline));
  AnswerMeaning m;
  m.act = ActFromProto(meaning.act());
  m.choice = meaning.has_choice() ? meaning.choice() : -1;
  m.has_new_description = !meaning.new_description().empty();
  const Step step = AfterAnswer(PendingOf(s), m);
  if (step.kind == StepKind::kGroundDescription) s.set_description(meaning.new_description());
  return Carry(step, t);
}

absl::Status TurnRunner::Carry(const Step& step, Turn& t) {
  StoredSession& s = t.s;
  if (step.counts_denial) s.set_denials(s.denials() + 1);
  switch (step.kind) {
    case StepKind::kGroundTo: return GroundTo(step.candidate, t);
    case StepKind::kGroundDescription:
      // Described before any scene came ("bring me that", then "the red cup"):
      // re-plan with the description and look for it.
      if (!s.has_scene_regions()) {
        TTR_RETURN_IF_ERROR(Replan(StartLocation::kElsewhere, t));
        return LookFor(t);
      }
      return GroundDescription(t);
    case StepKind::kAskForDescription:
      return AskForDescription(0, ttr::v1::SAYING_ASK_DESCRIPTION, t);
    case StepKind::kAskQuestionAgain:
      s.set_unclear_answers(1);
      return AskQuestion(1, t);
    case StepKind::kAskForDescriptionAgain:
      s.set_unclear_answers(1);
      return AskForDescription(1, ttr::v1::SAYING_ASK_DESCRIPTION_AGAIN, t);
    case StepKind::kAbort: return Abort(step.cause, "", t);
  }
  return absl::InternalError("conversation: unknown step");
}

absl::Status TurnRunner::Abort(AbortCause cause, const std::string& detail, Turn& t) {
  t.s.set_session_state(ttr::v1::SESSION_STATE_ABORTED);
  t.s.set_abort_reason(AbortReason(cause, detail));
  t.s.clear_pending_question();
  t.s.set_pending_is_description_request(false);
  t.s.clear_plan();
  auto& say = *t.New<ttr::v1::SayRequest>();
  say.set_saying(AbortSaying(cause));
  if (cause == AbortCause::kCannotPlan) say.set_reason(detail);
  return Say(say, t).status();
}

absl::StatusOr<const ttr::v1::SayResponse*> TurnRunner::Say(const ttr::v1::SayRequest& request,
                                                            Turn& t) {
  auto* said = t.New<ttr::v1::SayResponse>();
  TTR_RETURN_IF_ERROR(Call("dialogue.Say", backends_->dialogue.get(),
                           &DialogueBackend::Say, request, said, t.deadline));
  if (said->text().empty()) {
    return absl::InternalError(absl::StrCat("dialogue.Say: nothing to say for ",
                                            ttr::v1::Saying_Name(request.saying())));
  }
  t.say = said->text();
  return said;
}

absl::Status TurnRunner::Replan(StartLocation start, Turn& t) {
  TTR_ASSIGN_OR_RETURN(ttr::v1::Plan plan, BuildPlan(t.s, start, *map_, options_.planner));
  t.s.mutable_plan()->Swap(&plan);
  return absl::OkStatus();
}

}  // namespace session
