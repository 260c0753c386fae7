#include "common/grpc_status.h"

#include <chrono>

#include <string>

namespace common {

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()),
                      std::string(status.message()));
}

absl::Status FromGrpcStatus(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()),
                      status.error_message());
}

grpc::ServerUnaryReactor* FinishUnary(grpc::CallbackServerContext* context,
                                      const grpc::Status& status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(status);
  return reactor;
}

Stop StopOfCall(const grpc::ServerContextBase* context, std::string what) {
  return Stop([context, what = std::move(what)]() -> absl::Status {
    if (context->IsCancelled()) {
      return absl::CancelledError(what + ": cancelled by the caller");
    }
    if (std::chrono::system_clock::now() > context->deadline()) {
      return absl::DeadlineExceededError(what + ": the caller's deadline passed");
    }
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* RunUnary(grpc::CallbackServerContext* context, std::string what,
                                   int retry_after_ms,
                                   const std::function<void(Stop, UnaryDone)>& handler) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  handler(StopOfCall(context, std::move(what)),
          [context, reactor, retry_after_ms](absl::Status status) {
            if (retry_after_ms > 0 && absl::IsResourceExhausted(status)) {
              context->AddTrailingMetadata("retry-after-ms", std::to_string(retry_after_ms));
            }
            reactor->Finish(ToGrpcStatus(status));
          });
  return reactor;
}

}  // namespace common
