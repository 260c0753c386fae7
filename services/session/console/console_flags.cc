#include "services/session/console/console_flags.h"

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/token_file.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(bool, console, false,
          "Serve the operator console at http://METRICS_ADDRESS/console/ (needs "
          "--metrics_address). Env: TTR_CONSOLE");
ABSL_FLAG(std::string, console_tokens_file, "",
          "Operator tokens for the console, one 'TOKEN [NAME]' per line; required when TLS is "
          "on. Env: TTR_CONSOLE_TOKENS_FILE");

namespace session {

absl::StatusOr<std::unique_ptr<Console>> NewConsoleFromFlags(const SessionServiceImpl* service,
                                                             const common::ServerOptions& server) {
  if (!absl::GetFlag(FLAGS_console)) return nullptr;
  if (server.metrics_address.empty()) {
    return absl::InvalidArgumentError(
        "--console: needs --metrics_address (the console is served on the metrics listener)");
  }
  ConsoleOptions options;
  const std::string tokens_file = absl::GetFlag(FLAGS_console_tokens_file);
  if (tokens_file.empty() && !server.tls_cert_file.empty()) {
    return absl::InvalidArgumentError(
        "--console: with TLS on, the console needs --console_tokens_file (operator tokens)");
  }
  if (!tokens_file.empty()) {
    absl::StatusOr<std::map<std::string, std::string>> tokens =
        common::ReadTokenFile(tokens_file, "--console_tokens_file");
    if (!tokens.ok()) return tokens.status();
    options.tokens = std::move(*tokens);
  }
  return std::make_unique<Console>(
      std::move(options), [service] { return service->resolver(); }, common::RealClock::Get());
}

void AttachConsole(const Console* console, common::GrpcServer& server) {
  common::MetricsEndpoint* endpoint = server.metrics_endpoint();
  if (endpoint == nullptr) return;  // NewConsoleFromFlags checked --metrics_address.
  endpoint->Handle("/console",
                   [console](const common::HttpRequest& request) { return console->Handle(request); });
  spdlog::info("console at /console/ on the metrics listener, port {}", endpoint->port());
}

}  // namespace session
