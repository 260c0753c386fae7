#include "services/dialogue/proto_convert.h"

#include "absl/strings/str_cat.h"
#include "common/phrase_proto.h"
#include "common/status_macros.h"
#include "common/validation.h"

namespace dialogue {
namespace {

absl::Status ValidateCandidates(
    const google::protobuf::RepeatedPtrField<ttr::v1::Candidate>& candidates,
    int max_candidates) {
  if (candidates.size() > max_candidates) {
    return absl::InvalidArgumentError(absl::StrCat("candidates: ", candidates.size(),
                                                   " exceeds the limit of ", max_candidates));
  }
  const common::Limits& limits = common::DefaultLimits();
  for (int i = 0; i < candidates.size(); ++i) {
    const std::string field = absl::StrCat("candidates[", i, "]");
    const ttr::v1::Candidate& c = candidates[i];
    TTR_RETURN_IF_ERROR(common::ValidateBox(field + ".box", c.box()));
    TTR_RETURN_IF_ERROR(common::ValidateText(field + ".caption", c.caption(),
                                             limits.max_caption_bytes, /*allow_empty=*/true));
    TTR_RETURN_IF_ERROR(common::ValidateText(field + ".object_head", c.object_head(),
                                             limits.max_caption_bytes, /*allow_empty=*/true));
    for (int a = 0; a < c.attributes_size(); ++a) {
      TTR_RETURN_IF_ERROR(common::ValidateText(absl::StrCat(field, ".attributes[", a, "].text"),
                                               c.attributes(a).text(), limits.max_caption_bytes,
                                               /*allow_empty=*/true));
    }
  }
  return absl::OkStatus();
}

// scene_regions: at most Limits::max_regions, boxes and captions as every
// region list; candidates' region_indices must index them when they are given.
absl::Status ValidateSceneRegions(
    const google::protobuf::RepeatedPtrField<ttr::v1::Region>& scene,
    const google::protobuf::RepeatedPtrField<ttr::v1::Candidate>& candidates) {
  TTR_RETURN_IF_ERROR(common::ValidateRegions("scene_regions", scene));
  if (scene.empty()) return absl::OkStatus();
  for (int i = 0; i < candidates.size(); ++i) {
    for (int k = 0; k < candidates[i].region_indices_size(); ++k) {
      const int r = candidates[i].region_indices(k);
      if (r < 0 || r >= scene.size()) {
        return absl::InvalidArgumentError(
            absl::StrCat("candidates[", i, "].region_indices[", k, "]: ", r, " is outside the ",
                         scene.size(), " scene_regions"));
      }
    }
  }
  return absl::OkStatus();
}

std::vector<Region> SceneFromProto(
    const google::protobuf::RepeatedPtrField<ttr::v1::Region>& scene) {
  std::vector<Region> out;
  out.reserve(scene.size());
  for (const ttr::v1::Region& r : scene) {
    out.push_back({{r.box().x(), r.box().y(), r.box().w(), r.box().h()}, r.caption()});
  }
  return out;
}

absl::Status ValidatePhrase(const std::string& field, const ttr::v1::AnnotatedPhrase& phrase) {
  const common::Limits& limits = common::DefaultLimits();
  TTR_RETURN_IF_ERROR(common::ValidateText(field + ".text", phrase.text(), limits.max_text_bytes,
                                           /*allow_empty=*/true));
  TTR_RETURN_IF_ERROR(common::ValidateText(field + ".object_head", phrase.object_head(),
                                           limits.max_text_bytes, /*allow_empty=*/true));
  TTR_RETURN_IF_ERROR(common::ValidateText(field + ".landmark", phrase.landmark(),
                                           limits.max_text_bytes, /*allow_empty=*/true));
  for (int i = 0; i < phrase.tokens_size(); ++i) {
    TTR_RETURN_IF_ERROR(common::ValidateText(absl::StrCat(field, ".tokens[", i, "].text"),
                                             phrase.tokens(i).text(), limits.max_text_bytes,
                                             /*allow_empty=*/true));
  }
  for (int i = 0; i < phrase.attributes_size(); ++i) {
    TTR_RETURN_IF_ERROR(common::ValidateText(absl::StrCat(field, ".attributes[", i, "].text"),
                                             phrase.attributes(i).text(), limits.max_text_bytes,
                                             /*allow_empty=*/true));
  }
  return absl::OkStatus();
}

}  // namespace

State FromProto(ttr::v1::AmbiguityState state) {
  switch (state) {
    case ttr::v1::AMBIGUITY_STATE_NQ: return State::kNQ;
    case ttr::v1::AMBIGUITY_STATE_AA: return State::kAA;
    case ttr::v1::AMBIGUITY_STATE_IMA: return State::kIMA;
    case ttr::v1::AMBIGUITY_STATE_AM: return State::kAM;
    case ttr::v1::AMBIGUITY_STATE_ANF: return State::kANF;
    case ttr::v1::AMBIGUITY_STATE_AOA: return State::kAOA;
    case ttr::v1::AMBIGUITY_STATE_NF: return State::kNF;
    default: return State::kUnspecified;
  }
}

ttr::v1::AmbiguityState ToProto(State state) {
  switch (state) {
    case State::kNQ: return ttr::v1::AMBIGUITY_STATE_NQ;
    case State::kAA: return ttr::v1::AMBIGUITY_STATE_AA;
    case State::kIMA: return ttr::v1::AMBIGUITY_STATE_IMA;
    case State::kAM: return ttr::v1::AMBIGUITY_STATE_AM;
    case State::kANF: return ttr::v1::AMBIGUITY_STATE_ANF;
    case State::kAOA: return ttr::v1::AMBIGUITY_STATE_AOA;
    case State::kNF: return ttr::v1::AMBIGUITY_STATE_NF;
    case State::kUnspecified: break;
  }
  return ttr::v1::AMBIGUITY_STATE_UNSPECIFIED;
}

TaskType FromProto(ttr::v1::TaskType task) {
  switch (task) {
    case ttr::v1::TASK_TYPE_BRINGING: return TaskType::kBringing;
    case ttr::v1::TASK_TYPE_CHANGE_STATE: return TaskType::kChangeState;
    case ttr::v1::TASK_TYPE_CHECK_STATE: return TaskType::kCheckState;
    case ttr::v1::TASK_TYPE_MOTION: return TaskType::kMotion;
    case ttr::v1::TASK_TYPE_PLACING: return TaskType::kPlacing;
    case ttr::v1::TASK_TYPE_SEARCHING: return TaskType::kSearching;
    case ttr::v1::TASK_TYPE_TAKING: return TaskType::kTaking;
    default: return TaskType::kUnspecified;
  }
}

AnswerKind FromProto(ttr::v1::AnswerKind kind) {
  switch (kind) {
    case ttr::v1::ANSWER_KIND_YES_NO: return AnswerKind::kYesNo;
    case ttr::v1::ANSWER_KIND_CHOICE: return AnswerKind::kChoice;
    case ttr::v1::ANSWER_KIND_DESCRIPTION: return AnswerKind::kDescription;
    default: return AnswerKind::kUnspecified;
  }
}

ttr::v1::AnswerKind ToProto(AnswerKind kind) {
  switch (kind) {
    case AnswerKind::kYesNo: return ttr::v1::ANSWER_KIND_YES_NO;
    case AnswerKind::kChoice: return ttr::v1::ANSWER_KIND_CHOICE;
    case AnswerKind::kDescription: return ttr::v1::ANSWER_KIND_DESCRIPTION;
    case AnswerKind::kUnspecified: break;
  }
  return ttr::v1::ANSWER_KIND_UNSPECIFIED;
}

ttr::v1::AnswerAct ToProto(Act act) {
  switch (act) {
    case Act::kAffirm: return ttr::v1::ANSWER_ACT_AFFIRM;
    case Act::kDeny: return ttr::v1::ANSWER_ACT_DENY;
    case Act::kSelect: return ttr::v1::ANSWER_ACT_SELECT;
    case Act::kAny: return ttr::v1::ANSWER_ACT_ANY;
    case Act::kRephrase: return ttr::v1::ANSWER_ACT_REPHRASE;
    case Act::kAbort: return ttr::v1::ANSWER_ACT_ABORT;
    case Act::kUnclear: return ttr::v1::ANSWER_ACT_UNCLEAR;
    case Act::kUnspecified: break;
  }
  return ttr::v1::ANSWER_ACT_UNSPECIFIED;
}

Candidate FromProto(const ttr::v1::Candidate& proto) {
  Candidate c;
  c.box = {proto.box().x(), proto.box().y(), proto.box().w(), proto.box().h()};
  c.caption = proto.caption();
  c.object_head = proto.object_head();
  for (const ttr::v1::Attribute& a : proto.attributes()) {
    c.attributes.push_back({a.text(), common::FromProto(a.kind())});
  }
  c.matches_argument = !proto.has_matches_argument() || proto.matches_argument();
  c.region_indices.assign(proto.region_indices().begin(), proto.region_indices().end());
  return c;
}

Question FromProto(const ttr::v1::Question& proto) {
  Question q;
  q.text = proto.text();
  q.expected_answer = FromProto(proto.expected_answer());
  for (const ttr::v1::Option& o : proto.options()) q.options.push_back({o.candidate_index(), o.label()});
  q.state = FromProto(proto.state());
  q.phrasing = proto.phrasing();
  return q;
}

void ToProto(const Question& question, ttr::v1::Question* out) {
  out->set_text(question.text);
  out->set_expected_answer(ToProto(question.expected_answer));
  for (const Option& o : question.options) {
    ttr::v1::Option* p = out->add_options();
    p->set_candidate_index(o.candidate_index);
    p->set_label(o.label);
  }
  out->set_state(ToProto(question.state));
  out->set_phrasing(question.phrasing);
}

absl::StatusOr<AskInput> AskInputFromProto(const ttr::v1::AskRequest& request,
                                           const AskOptions& options) {
  if (request.state() == ttr::v1::AMBIGUITY_STATE_UNSPECIFIED ||
      FromProto(request.state()) == State::kUnspecified) {
    return absl::InvalidArgumentError("state: must be one of NQ AA IMA AM ANF AOA NF");
  }
  const common::Limits& limits = common::DefaultLimits();
  TTR_RETURN_IF_ERROR(ValidatePhrase("argument", request.argument()));
  TTR_RETURN_IF_ERROR(common::ValidateText("task_text", request.task_text(),
                                           limits.max_text_bytes, /*allow_empty=*/true));
  TTR_RETURN_IF_ERROR(ValidateCandidates(request.candidates(), options.max_candidates));
  TTR_RETURN_IF_ERROR(ValidateSceneRegions(request.scene_regions(), request.candidates()));
  if (request.attempt() < 0) {
    return absl::InvalidArgumentError("attempt: must be >= 0");
  }
  if (request.image_size().width() < 0) {
    return absl::InvalidArgumentError("image_size.width: must be >= 0");
  }
  AskInput in;
  in.state = FromProto(request.state());
  in.argument = common::FromProto(request.argument());
  for (const ttr::v1::Candidate& c : request.candidates()) in.candidates.push_back(FromProto(c));
  in.task = FromProto(request.task());
  in.task_text = request.task_text();
  in.seed = request.seed();
  in.attempt = request.attempt();
  in.image_width = request.image_size().width();
  in.scene_regions = SceneFromProto(request.scene_regions());
  return in;
}

void ToProto(const AskResult& result, ttr::v1::AskResponse* out) {
  if (result.question.has_value()) ToProto(*result.question, out->mutable_question());
  if (!result.acknowledgement.empty()) out->set_acknowledgement(result.acknowledgement);
}

absl::StatusOr<InterpretInput> InterpretInputFromProto(const ttr::v1::InterpretRequest& request,
                                                       int max_candidates) {
  const common::Limits& limits = common::DefaultLimits();
  TTR_RETURN_IF_ERROR(common::ValidateText("answer", request.answer(), limits.max_text_bytes));
  TTR_RETURN_IF_ERROR(ValidateCandidates(request.candidates(), max_candidates));
  TTR_RETURN_IF_ERROR(ValidateSceneRegions(request.scene_regions(), request.candidates()));
  TTR_RETURN_IF_ERROR(ValidatePhrase("argument", request.argument()));
  if (request.has_annotated_answer()) {
    TTR_RETURN_IF_ERROR(ValidatePhrase("annotated_answer", request.annotated_answer()));
  }
  TTR_RETURN_IF_ERROR(common::ValidateText("question.text", request.question().text(),
                                           limits.max_text_bytes, /*allow_empty=*/true));
  for (int i = 0; i < request.question().options_size(); ++i) {
    const ttr::v1::Option& o = request.question().options(i);
    if (o.candidate_index() < 0 || o.candidate_index() >= request.candidates_size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "question.options[", i, "].candidate_index: ", o.candidate_index(),
          " is outside the ", request.candidates_size(), " candidates"));
    }
    TTR_RETURN_IF_ERROR(common::ValidateText(absl::StrCat("question.options[", i, "].label"),
                                             o.label(), limits.max_text_bytes,
                                             /*allow_empty=*/true));
  }
  if (request.image_size().width() < 0) {
    return absl::InvalidArgumentError("image_size.width: must be >= 0");
  }
  InterpretInput in;
  in.answer = request.answer();
  if (request.has_annotated_answer()) in.annotated = common::FromProto(request.annotated_answer());
  in.question = FromProto(request.question());
  for (const ttr::v1::Candidate& c : request.candidates()) in.candidates.push_back(FromProto(c));
  in.argument = common::FromProto(request.argument());
  in.image_width = request.image_size().width();
  in.scene_regions = SceneFromProto(request.scene_regions());
  return in;
}

void ToProto(const Interpretation& result, ttr::v1::InterpretResponse* out) {
  out->set_act(ToProto(result.act));
  out->set_choice(result.choice);
  if (!result.new_description.empty()) out->set_new_description(result.new_description);
  out->set_confidence(result.confidence);
}

}  // namespace dialogue
