// ttr-client: operator tool. Subcommands:
//   ttr-client health   --address A [--service S]   health status per service
//   ttr-client services --address A                 services and methods via reflection
//   ttr-client wait     --address A [--timeout 30s] until the server reports SERVING
// and the registered commands (clients/cmd_*.cc): resolve, parse, ground, call,
// interactive, ... Every command takes --tls, --tls_ca, --tls_server_name, --token_file.
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "absl/time/time.h"
#include "absl/strings/str_join.h"
#include "clients/grpc_tools.h"
#include "clients/commands.h"
#include "common/flags.h"


ABSL_FLAG(absl::Duration, timeout, absl::Seconds(30), "wait: how long to wait for SERVING");
ABSL_FLAG(std::string, service, "", "health: the service name to check (\"\" = all of ttr)");

namespace {

const std::vector<std::string> kServices = {
    "ttr.v1.CaptioningService", "ttr.v1.LanguageService", "ttr.v1.GroundingService",
    "ttr.v1.DialogueService", "ttr.v1.SessionService"};

int Health(grpc::Channel& channel) {
  std::vector<std::string> names = kServices;
  if (!absl::GetFlag(FLAGS_service).empty()) names = {absl::GetFlag(FLAGS_service)};
  int bad = 0;
  for (const std::string& name : names) {
    auto status = clients::CheckHealth(channel, name);
    std::printf("%-28s %s\n", name.c_str(),
                status.ok() ? status->c_str() : std::string(status.status().message()).c_str());
    if (!status.ok() || *status != "SERVING") ++bad;
  }
  return bad == 0 ? 0 : 1;
}

// Waits until every ttr service that the server hosts (or --service) is SERVING.
int Wait(grpc::Channel& channel) {
  std::vector<std::string> names = {""};
  if (!absl::GetFlag(FLAGS_service).empty()) names = {absl::GetFlag(FLAGS_service)};
  absl::Status s = clients::WaitUntilServing(channel, names, absl::GetFlag(FLAGS_timeout));
  if (!s.ok()) {
    std::fprintf(stderr, "wait: %s\n", s.ToString().c_str());
    return 1;
  }
  std::printf("SERVING\n");
  return 0;
}

int Services(grpc::Channel& channel) {
  auto names = clients::ListServicesByReflection(channel);
  if (!names.ok()) {
    std::fprintf(stderr, "reflection: %s\n", names.status().ToString().c_str());
    return 1;
  }
  for (const std::string& name : *names) {
    auto methods = clients::ListMethodsByReflection(channel, name);
    std::printf("%s%s%s\n", name.c_str(), methods.ok() ? "  " : "",
                methods.ok() ? absl::StrJoin(*methods, ", ").c_str() : "");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args = common::ParseFlagsWithEnvironment(
      argc, argv,
      "ttr-client <health|services|wait|resolve|parse|ground|call|interactive|...> "
      "--address=HOST:PORT [--tls --tls_ca=F --token_file=F]");
  if (args.size() < 2) {
    std::string names = "health, services, wait";
    for (const auto& [name, fn] : clients::Commands()) names += ", " + name;
    std::fprintf(stderr, "usage: ttr-client <command> --address=HOST:PORT (commands: %s)\n",
                 names.c_str());
    return 2;
  }
  const std::string command = args[1];
  auto channel = clients::ChannelFromFlagsOrExit();
  if (command == "health") return Health(*channel);
  if (command == "services") return Services(*channel);
  if (command == "wait") return Wait(*channel);
  auto it = clients::Commands().find(command);
  if (it != clients::Commands().end()) return it->second(args);
  std::string names = "health, services, wait";
  for (const auto& [name, fn] : clients::Commands()) names += ", " + name;
  std::fprintf(stderr, "ttr-client: unknown command '%s' (%s)\n", command.c_str(), names.c_str());
  return 2;
}
