#include "services/dialogue/dialogue_service.h"

#include "common/grpc_status.h"
#include "services/dialogue/proto_convert.h"

namespace dialogue {

grpc::ServerUnaryReactor* DialogueServiceImpl::Ask(grpc::CallbackServerContext* context,
                                                   const ttr::v1::AskRequest* request,
                                                   ttr::v1::AskResponse* response) {
  absl::StatusOr<AskInput> input = AskInputFromProto(*request, options_.ask);
  if (!input.ok()) return common::FinishUnary(context, input.status());
  absl::StatusOr<AskResult> result = dialogue::Ask(*input, options_.ask);
  if (result.ok()) ToProto(*result, response);
  return common::FinishUnary(context, result.status());
}

grpc::ServerUnaryReactor* DialogueServiceImpl::Interpret(
    grpc::CallbackServerContext* context, const ttr::v1::InterpretRequest* request,
    ttr::v1::InterpretResponse* response) {
  absl::StatusOr<InterpretInput> input =
      InterpretInputFromProto(*request, options_.ask.max_candidates);
  if (!input.ok()) return common::FinishUnary(context, input.status());
  ToProto(dialogue::Interpret(*input, options_.interpret), response);
  return common::FinishUnary(context, absl::OkStatus());
}

}  // namespace dialogue
