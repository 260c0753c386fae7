#include "services/session/console/console_flags.h"

#include <algorithm>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/authorization.h"
#include "common/clock.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(bool, console, false,
          "Serve the operator console at http://METRICS_ADDRESS/console/ (needs "
          "--metrics_address). Env: TTR_CONSOLE");

namespace session {

absl::StatusOr<std::unique_ptr<Console>> NewConsoleFromFlags(const SessionServiceImpl* service,
                                                             const common::ServerOptions& server) {
  if (!absl::GetFlag(FLAGS_console)) return nullptr;
  if (server.metrics_address.empty()) {
    return absl::InvalidArgumentError(
        "--console: needs --metrics_address (the console is served on the metrics listener)");
  }
  // The console opens for the operator grants of the tokens file the token check
  // reads (common/authorization.h); without one (plaintext) it has no check.
  ConsoleOptions options;
  if (!server.auth_tokens_file.empty()) {
    absl::StatusOr<std::map<std::string, common::Grant>> grants =
        common::ReadTokensFile(server.auth_tokens_file);
    if (!grants.ok()) return grants.status();
    if (std::none_of(grants->begin(), grants->end(),
                     [](const auto& entry) { return entry.second.operator_scope; })) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--console: --auth_tokens_file ('", server.auth_tokens_file,
          "') has no operator token, so nobody could open the console; add 'TOKEN NAME operator'"));
    }
    options.grants = std::move(*grants);
  } else if (!server.tls_cert_file.empty()) {
    return absl::InvalidArgumentError(
        "--console: with TLS on, the console needs operator tokens: --auth_tokens_file with a "
        "'TOKEN NAME operator' line");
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
