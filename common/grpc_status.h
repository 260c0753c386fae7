// The one place where absl::Status and grpc::Status are converted. The canonical
// codes map one-to-one; messages are kept.
#ifndef TTR_COMMON_GRPC_STATUS_H_
#define TTR_COMMON_GRPC_STATUS_H_

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"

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

}  // namespace common

#endif  // TTR_COMMON_GRPC_STATUS_H_
