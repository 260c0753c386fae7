#include "services/dialogue/dialogue_service.h"

#include "common/grpc_status.h"
#include "common/validation.h"

namespace dialogue {

grpc::ServerUnaryReactor* DialogueServiceImpl::Ask(grpc::CallbackServerContext* context,
                                                   const ttr::v1::AskRequest* request,
                                                   ttr::v1::AskResponse*) {
  if (request->state() == ttr::v1::AMBIGUITY_STATE_UNSPECIFIED) {
    return common::FinishUnary(
        context, absl::InvalidArgumentError("state: must be one of NQ AA IMA AM ANF AOA NF"));
  }
  return common::FinishUnary(
      context, absl::UnimplementedError("Ask: question templates are not built yet"));
}

grpc::ServerUnaryReactor* DialogueServiceImpl::Interpret(
    grpc::CallbackServerContext* context, const ttr::v1::InterpretRequest* request,
    ttr::v1::InterpretResponse*) {
  absl::Status s = common::ValidateText("answer", request->answer(),
                                        common::DefaultLimits().max_text_bytes);
  if (!s.ok()) return common::FinishUnary(context, s);
  return common::FinishUnary(
      context, absl::UnimplementedError("Interpret: answer interpretation is not built yet"));
}

}  // namespace dialogue
