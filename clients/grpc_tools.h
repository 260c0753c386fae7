// Client-side helpers shared by ttr-client, ttr-load and the tests: health
// checks and server reflection (v1alpha, what gRPC 1.51 serves). Thread-safe.
#ifndef TTR_CLIENTS_GRPC_TOOLS_H_
#define TTR_CLIENTS_GRPC_TOOLS_H_

#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace clients {

// An insecure channel to HOST:PORT with generous message limits.
std::shared_ptr<grpc::Channel> InsecureChannel(const std::string& address);

// grpc.health.v1.Health/Check for `service` ("" = whole server). Returns the
// status name: "SERVING", "NOT_SERVING", "UNKNOWN", or the RPC error.
absl::StatusOr<std::string> CheckHealth(grpc::Channel& channel, const std::string& service,
                                        absl::Duration timeout = absl::Seconds(2));

// Polls health until every name in `services` is SERVING or `timeout` passes.
absl::Status WaitUntilServing(grpc::Channel& channel, const std::vector<std::string>& services,
                              absl::Duration timeout);

// Lists the services the server exposes, through the reflection service.
absl::StatusOr<std::vector<std::string>> ListServicesByReflection(
    grpc::Channel& channel, absl::Duration timeout = absl::Seconds(5));

// Names of the RPC methods of `service` ("ttr.v1.SessionService" ->
// {"Resolve", ...}), read from the file descriptors that reflection returns.
absl::StatusOr<std::vector<std::string>> ListMethodsByReflection(
    grpc::Channel& channel, const std::string& service,
    absl::Duration timeout = absl::Seconds(5));

// grpcurl-style call: resolves `full_method` ("ttr.v1.LanguageService/ParseInstruction"
// or with a leading '/') through reflection, builds the request from protobuf JSON
// with a DynamicMessageFactory, calls it and returns the response as protobuf JSON.
// INVALID_ARGUMENT for a malformed method name or request JSON (naming the field),
// NOT_FOUND for an unknown service or method, otherwise the RPC's own status.
absl::StatusOr<std::string> CallByReflection(grpc::Channel& channel,
                                             const std::string& full_method,
                                             const std::string& request_json,
                                             absl::Duration timeout = absl::Seconds(30));

}  // namespace clients

#endif  // TTR_CLIENTS_GRPC_TOOLS_H_
