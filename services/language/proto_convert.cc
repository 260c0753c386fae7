#include "services/language/proto_convert.h"

#include "common/phrase_proto.h"

namespace language {

ttr::v1::TaskType TaskTypeToProto(const std::string& task) {
  if (task == "bringing") return ttr::v1::TASK_TYPE_BRINGING;
  if (task == "change_state") return ttr::v1::TASK_TYPE_CHANGE_STATE;
  if (task == "check_state") return ttr::v1::TASK_TYPE_CHECK_STATE;
  if (task == "motion") return ttr::v1::TASK_TYPE_MOTION;
  if (task == "placing") return ttr::v1::TASK_TYPE_PLACING;
  if (task == "searching") return ttr::v1::TASK_TYPE_SEARCHING;
  if (task == "taking") return ttr::v1::TASK_TYPE_TAKING;
  return ttr::v1::TASK_TYPE_UNSPECIFIED;
}

ttr::v1::Role RoleToProto(const std::string& role) {
  if (role == "object") return ttr::v1::ROLE_OBJECT;
  if (role == "beneficiary") return ttr::v1::ROLE_BENEFICIARY;
  if (role == "source") return ttr::v1::ROLE_SOURCE;
  if (role == "goal") return ttr::v1::ROLE_GOAL;
  if (role == "device") return ttr::v1::ROLE_DEVICE;
  if (role == "state") return ttr::v1::ROLE_STATE;
  if (role == "area") return ttr::v1::ROLE_AREA;
  return ttr::v1::ROLE_UNSPECIFIED;
}

void ToProto(const ParsedInstruction& parsed, ttr::v1::Task* out) {
  out->set_type(TaskTypeToProto(parsed.task));
  out->set_confidence(parsed.task_confidence);
  for (const ArgumentSpan& a : parsed.arguments) {
    ttr::v1::Argument* arg = out->add_arguments();
    arg->set_role(RoleToProto(a.role));
    arg->set_text(a.text);
    arg->set_begin_token(a.begin);
    arg->set_end_token(a.end);
    arg->set_confidence(a.confidence);
  }
  for (const common::Token& t : parsed.tokens) {
    ttr::v1::Token* token = out->add_tokens();
    token->set_text(t.text);
    token->set_lemma(t.lemma);
    token->set_pos(t.pos);
    token->set_semantic_class(common::ToProto(t.semantic_class));
    token->set_confidence(t.confidence);
  }
}

}  // namespace language
