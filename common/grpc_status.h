// The one place where absl::Status and grpc::Status are converted. The canonical
// codes map one-to-one; messages are kept.
#ifndef TTR_COMMON_GRPC_STATUS_H_
#define TTR_COMMON_GRPC_STATUS_H_

#include <grpcpp/grpcpp.h>

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "common/stop.h"

namespace common {

grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);

// Finishes a callback-API unary call with `status` and returns the reactor to
// hand back to gRPC: `return common::FinishUnary(context, ToGrpcStatus(s));`
grpc::ServerUnaryReactor* FinishUnary(grpc::CallbackServerContext* context,
                                      const grpc::Status& status);
inline grpc::ServerUnaryReactor* FinishUnary(grpc::CallbackServerContext* context,
                                             const absl::Status& status) {
  return FinishUnary(context, ToGrpcStatus(status));
}

// A Stop (stop.h) for the call of `context`, which must outlive it: CANCELLED
// when the caller cancelled, DEADLINE_EXCEEDED once its deadline passed, each
// message starting with `what` ("Ground").
Stop StopOfCall(const grpc::ServerContextBase* context, std::string what);

// Runs a handler written for both transports, handler(stop, done) (stop.h), as
// the callback-API unary call of `context`: `stop` is StopOfCall(context, what)
// and `done` finishes the call, adding the trailer retry-after-ms when it ends
// RESOURCE_EXHAUSTED and `retry_after_ms` > 0. Returns the reactor for gRPC.
grpc::ServerUnaryReactor* RunUnary(grpc::CallbackServerContext* context, std::string what,
                                   int retry_after_ms,
                                   const std::function<void(Stop, UnaryDone)>& handler);

}  // namespace common

#endif  // TTR_COMMON_GRPC_STATUS_H_
