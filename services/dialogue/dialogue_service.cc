#include "services/dialogue/dialogue_service.h"

#include <chrono>
#include <memory>

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/status_macros.h"
#include "common/validation.h"
#include "services/dialogue/proto_convert.h"
#include "services/dialogue/sayings.h"

namespace dialogue {

absl::Status DialogueServiceImpl::AskNow(const ttr::v1::AskRequest& request,
                                         ttr::v1::AskResponse* response) {
  absl::StatusOr<AskInput> input = AskInputFromProto(request, options_.ask);
  if (!input.ok()) return input.status();
  absl::StatusOr<AskResult> result = dialogue::Ask(*input, options_.ask);
  if (result.ok()) ToProto(*result, response);
  return result.status();
}

void DialogueServiceImpl::Ask(common::Stop stop, const ttr::v1::AskRequest& request,
                              ttr::v1::AskResponse* response, common::UnaryDone done) {
  if (request.scene_regions_size() <= options_.inline_scene_regions) {
    done(AskNow(request, response));
    return;
  }
  common::RunOnPool(
      large_pool_,
      [this, stop, &request, response] {
        // The caller may have given up while this waited for the thread.
        if (!stop.Check().ok()) {
          return absl::DeadlineExceededError("Ask: the caller's deadline passed before it started");
        }
        return AskNow(request, response);
      },
      std::move(done), [this] {
        return absl::ResourceExhaustedError(absl::StrCat(
            "Ask: busy: ", options_.max_queued_large, " requests of more than ",
            options_.inline_scene_regions,
            " scene regions are already waiting; retry after 200 ms"));
      });
}

grpc::ServerUnaryReactor* DialogueServiceImpl::Ask(grpc::CallbackServerContext* context,
                                                   const ttr::v1::AskRequest* request,
                                                   ttr::v1::AskResponse* response) {
  return common::RunUnary(context, "Ask", /*retry_after_ms=*/200,
                          [&](common::Stop stop, common::UnaryDone done) {
                            Ask(std::move(stop), *request, response, std::move(done));
                          });
}

absl::Status DialogueServiceImpl::InterpretNow(const ttr::v1::InterpretRequest& request,
                                               ttr::v1::InterpretResponse* response) {
  absl::StatusOr<InterpretInput> input =
      InterpretInputFromProto(request, options_.ask.max_candidates);
  if (!input.ok()) return input.status();
  ToProto(dialogue::Interpret(*input, options_.interpret), response);
  return absl::OkStatus();
}

grpc::ServerUnaryReactor* DialogueServiceImpl::Interpret(
    grpc::CallbackServerContext* context, const ttr::v1::InterpretRequest* request,
    ttr::v1::InterpretResponse* response) {
  return common::FinishUnary(context, InterpretNow(*request, response));
}

namespace {

// SayRequest as sayings.h takes it (kept here, beside its one user, while
// proto_convert.cc is being rewritten; it belongs there).
absl::StatusOr<SayingInput> SayingInputFromProto(const ttr::v1::SayRequest& r) {
  static constexpr SayingKind kKinds[] = {
      SayingKind::kWillDo,          SayingKind::kWillLook,          SayingKind::kAskDescription,
      SayingKind::kAskDescriptionAgain, SayingKind::kAskObject,     SayingKind::kNotUnderstood,
      SayingKind::kCannotPlan,      SayingKind::kTooManyQuestions,  SayingKind::kDeclined,
      SayingKind::kStopped,         SayingKind::kStillUnclear,      SayingKind::kCancelled};
  const int saying = static_cast<int>(r.saying());
  if (saying < 1 || saying > static_cast<int>(sizeof(kKinds) / sizeof(kKinds[0]))) {
    return absl::InvalidArgumentError("saying: set one of the SAYING_* values");
  }
  const std::pair<const char*, const std::string*> slots[] = {
      {"task_text", &r.task_text()}, {"goal", &r.goal()},   {"object", &r.object()},
      {"area", &r.area()},           {"place", &r.place()}, {"reason", &r.reason()}};
  for (const auto& [field, text] : slots) {
    TTR_RETURN_IF_ERROR(common::ValidateText(field, *text, 2000, /*allow_empty=*/true));
  }
  SayingInput in;
  in.kind = kKinds[saying - 1];
  in.task_text = r.task_text();
  in.goal = r.goal();
  in.object = r.object();
  in.area = r.area();
  in.place = r.place();
  in.reason = r.reason();
  in.seed = r.seed();
  return in;
}

}  // namespace

absl::Status DialogueServiceImpl::SayNow(const ttr::v1::SayRequest& request,
                                         ttr::v1::SayResponse* response) {
  absl::StatusOr<SayingInput> input = SayingInputFromProto(request);
  if (!input.ok()) return input.status();
  absl::StatusOr<Saying> said = dialogue::Say(*input);
  if (said.ok()) {
    response->set_text(said->text);
    response->set_phrasing(said->phrasing);
  }
  return said.status();
}

grpc::ServerUnaryReactor* DialogueServiceImpl::Say(grpc::CallbackServerContext* context,
                                                   const ttr::v1::SayRequest* request,
                                                   ttr::v1::SayResponse* response) {
  return common::FinishUnary(context, SayNow(*request, response));
}

}  // namespace dialogue
