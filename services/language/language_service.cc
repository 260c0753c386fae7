#include "services/language/language_service.h"

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/validation.h"

namespace language {
namespace {

absl::Status ValidatePhrases(const google::protobuf::RepeatedPtrField<std::string>& phrases) {
  const common::Limits& limits = common::DefaultLimits();
  if (phrases.empty()) return absl::InvalidArgumentError("phrases: must not be empty");
  if (static_cast<size_t>(phrases.size()) > limits.max_phrases) {
    return absl::InvalidArgumentError(absl::StrCat(
        "phrases: ", phrases.size(), " phrases exceeds the limit of ", limits.max_phrases));
  }
  for (int i = 0; i < phrases.size(); ++i) {
    absl::Status s = common::ValidateText(absl::StrCat("phrases[", i, "]"), phrases[i],
                                          limits.max_text_bytes);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

}  // namespace

grpc::ServerUnaryReactor* LanguageServiceImpl::ParseInstruction(
    grpc::CallbackServerContext* context, const ttr::v1::ParseInstructionRequest* request,
    ttr::v1::ParseInstructionResponse*) {
  absl::Status s =
      common::ValidateText("text", request->text(), common::DefaultLimits().max_text_bytes);
  if (!s.ok()) return common::FinishUnary(context, s);
  return common::FinishUnary(
      context, absl::UnimplementedError(
                   "ParseInstruction: the task and argument CRFs are not built yet"));
}

grpc::ServerUnaryReactor* LanguageServiceImpl::Annotate(grpc::CallbackServerContext* context,
                                                        const ttr::v1::AnnotateRequest* request,
                                                        ttr::v1::AnnotateResponse*) {
  if (absl::Status s = ValidatePhrases(request->phrases()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return common::FinishUnary(
      context, absl::UnimplementedError("Annotate: the semantic-class CRF is not built yet"));
}

grpc::ServerUnaryReactor* LanguageServiceImpl::Encode(grpc::CallbackServerContext* context,
                                                      const ttr::v1::EncodeRequest* request,
                                                      ttr::v1::EncodeResponse*) {
  if (absl::Status s = ValidatePhrases(request->phrases()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  return common::FinishUnary(
      context, absl::UnimplementedError("Encode: word embeddings and SWI are not built yet"));
}

}  // namespace language
