// Flags shared by every ttr-client command, and the channel they describe.
#include <cstdio>
#include <string>

#include <google/protobuf/util/json_util.h>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "clients/commands.h"
#include "clients/scene_io.h"

ABSL_FLAG(std::string, address, "127.0.0.1:50051", "Server HOST:PORT. Env: TTR_ADDRESS");
ABSL_FLAG(bool, tls, false, "Connect with TLS. Env: TTR_TLS");
ABSL_FLAG(std::string, tls_ca, "", "PEM root certificates to trust with --tls; \"\" = system roots. Env: TTR_TLS_CA");
ABSL_FLAG(std::string, tls_server_name, "", "Name to check in the server certificate. Env: TTR_TLS_SERVER_NAME");
ABSL_FLAG(std::string, token_file, "",
          "File holding this client's bearer token (needs --tls). Env: TTR_TOKEN_FILE");
ABSL_FLAG(std::string, robot_id, "operator", "resolve/interactive: the robot's id. Env: TTR_ROBOT_ID");
ABSL_FLAG(std::string, scene, "",
          "resolve/interactive: scene file, a PNG/JPEG image or regions JSON. Env: TTR_SCENE");
ABSL_FLAG(std::string, annotate, "",
          "resolve/interactive: write the scene with candidates and the chosen object to this PNG");
ABSL_FLAG(absl::Duration, deadline, absl::Seconds(30), "Deadline of each RPC. Env: TTR_DEADLINE");

namespace clients {

absl::StatusOr<ChannelOptions> ChannelOptionsFromFlags() {
  ChannelOptions options;
  options.address = absl::GetFlag(FLAGS_address);
  options.tls = absl::GetFlag(FLAGS_tls);
  options.tls_server_name = absl::GetFlag(FLAGS_tls_server_name);
  if (!absl::GetFlag(FLAGS_tls_ca).empty()) {
    absl::StatusOr<std::string> pem = ReadFileBytes(absl::GetFlag(FLAGS_tls_ca));
    if (!pem.ok()) return absl::InvalidArgumentError(absl::StrCat("--tls_ca: ", pem.status().message()));
    options.tls_root_certs_pem = *pem;
  }
  if (!absl::GetFlag(FLAGS_token_file).empty()) {
    absl::StatusOr<std::string> token = ReadFileBytes(absl::GetFlag(FLAGS_token_file));
    if (!token.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("--token_file: ", token.status().message()));
    }
    std::string t = *token;
    while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ')) t.pop_back();
    if (t.empty()) return absl::InvalidArgumentError("--token_file: empty");
    options.token = t;
  }
  return options;
}

std::shared_ptr<grpc::Channel> ChannelFromFlagsOrExit() {
  absl::StatusOr<ChannelOptions> options = ChannelOptionsFromFlags();
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
      options.ok() ? NewChannel(*options) : options.status();
  if (!channel.ok()) {
    std::fprintf(stderr, "ttr-client: %s\n", std::string(channel.status().message()).c_str());
    std::exit(2);
  }
  return *channel;
}

int FailWithStatus(const char* command, const absl::Status& status) {
  std::fprintf(stderr, "%s: %s: %s\n", command, absl::StatusCodeToString(status.code()).c_str(),
               std::string(status.message()).c_str());
  return 1;
}

std::string ToJson(const google::protobuf::Message& message) {
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

absl::Status FromJsonArgument(const std::string& argument, google::protobuf::Message* message) {
  std::string text = argument;
  if (!argument.empty() && argument[0] == '@') {
    absl::StatusOr<std::string> bytes = ReadFileBytes(argument.substr(1));
    if (!bytes.ok()) return bytes.status();
    text = *bytes;
  }
  google::protobuf::util::Status s = google::protobuf::util::JsonStringToMessage(text, message);
  if (!s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(message->GetTypeName(), " JSON: ",
                                                   std::string(s.message())));
  }
  return absl::OkStatus();
}

}  // namespace clients
