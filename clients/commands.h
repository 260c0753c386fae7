// Subcommands of ttr-client beyond health/services/wait. Each lives in its own
// clients/cmd_<name>.cc, listed in the ttr-client SRCS, and registers itself:
//   const bool kCaptionRegistered = clients::RegisterCommand("caption", &RunCaption);
// (a name of its own: ttr-client compiles as one unity translation unit)
// The function gets the positional arguments (args[0] = program, args[1] = command);
// flags (--address and the command's own) are parsed already. Shared flags below
// live in clients/client_flags.cc; reuse them rather than defining a duplicate.
#ifndef TTR_CLIENTS_COMMANDS_H_
#define TTR_CLIENTS_COMMANDS_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <google/protobuf/message.h>
#include <grpcpp/grpcpp.h>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "clients/robot_client.h"

ABSL_DECLARE_FLAG(std::string, address);        // Server HOST:PORT.
ABSL_DECLARE_FLAG(std::string, robot_id);       // Robot id for session turns.
ABSL_DECLARE_FLAG(std::string, scene);          // Scene file (image or regions JSON).
ABSL_DECLARE_FLAG(std::string, annotate);       // Output PNG of the annotated scene.
ABSL_DECLARE_FLAG(absl::Duration, deadline);    // Per-RPC deadline.

namespace clients {

using CommandFn = std::function<int(const std::vector<char*>& args)>;
bool RegisterCommand(const std::string& name, CommandFn fn);
const std::map<std::string, CommandFn>& Commands();

// The channel that --address, --tls, --tls_ca, --tls_server_name and --token_file
// describe.
absl::StatusOr<ChannelOptions> ChannelOptionsFromFlags();
// Same, built; prints the problem and exits with status 2 on bad flags.
std::shared_ptr<grpc::Channel> ChannelFromFlagsOrExit();

// Prints "<command>: CODE: message" to stderr and returns 1 (the command's exit status).
int FailWithStatus(const char* command, const absl::Status& status);

// Protobuf JSON (lowerCamel field names) of `message`, one line.
std::string ToJson(const google::protobuf::Message& message);
// Parses protobuf JSON given inline or as "@path" into `message`.
absl::Status FromJsonArgument(const std::string& argument, google::protobuf::Message* message);

}  // namespace clients

#endif  // TTR_CLIENTS_COMMANDS_H_
