#include "common/server_flags.h"

#include <cstdio>
#include <cstdlib>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(std::string, address, "127.0.0.1:50051",
          "HOST:PORT to listen on; port 0 picks a free port. Env: TTR_ADDRESS");
ABSL_FLAG(int, max_message_bytes, 16 << 20,
          "Largest request or response, in bytes. Env: TTR_MAX_MESSAGE_BYTES");
ABSL_FLAG(int, internal_max_message_bytes, 128 << 20,
          "Largest message between the services (a server hosting an internal service, the "
          "session's backend channels). Env: TTR_INTERNAL_MAX_MESSAGE_BYTES");
ABSL_FLAG(absl::Duration, shutdown_deadline, absl::Seconds(5),
          "Grace period for in-flight calls on SIGTERM. Env: TTR_SHUTDOWN_DEADLINE");
ABSL_FLAG(std::string, metrics_address, "",
          "HOST:PORT serving Prometheus text metrics at /metrics; empty = off. "
          "Env: TTR_METRICS_ADDRESS");
ABSL_FLAG(std::string, tls_cert, "",
          "PEM certificate chain; with --tls_key serves TLS instead of plaintext. Env: TTR_TLS_CERT");
ABSL_FLAG(std::string, tls_key, "", "PEM private key for --tls_cert. Env: TTR_TLS_KEY");
ABSL_FLAG(std::string, auth_tokens_file, "",
          "Accepted bearer tokens, one 'TOKEN [NAME]' per line; needs TLS. "
          "Env: TTR_AUTH_TOKENS_FILE");
ABSL_FLAG(bool, log_json, false, "Log JSON lines instead of text. Env: TTR_LOG_JSON");
ABSL_FLAG(std::string, log_level, "info",
          "trace, debug, info, warn, error, critical or off. Env: TTR_LOG_LEVEL");

namespace common {

absl::StatusOr<ServerOptions> ServerOptionsFromFlags() {
  ServerOptions options;
  options.address = absl::GetFlag(FLAGS_address);
  if (options.address.rfind(':') == std::string::npos) {
    return absl::InvalidArgumentError(
        absl::StrCat("--address: '", options.address, "' is not HOST:PORT"));
  }
  options.max_message_bytes = absl::GetFlag(FLAGS_max_message_bytes);
  if (options.max_message_bytes < 4096) {
    return absl::InvalidArgumentError("--max_message_bytes: must be at least 4096");
  }
  options.internal_max_message_bytes = absl::GetFlag(FLAGS_internal_max_message_bytes);
  if (options.internal_max_message_bytes < 4096) {
    return absl::InvalidArgumentError("--internal_max_message_bytes: must be at least 4096");
  }
  options.shutdown_deadline = absl::GetFlag(FLAGS_shutdown_deadline);
  options.metrics_address = absl::GetFlag(FLAGS_metrics_address);
  options.tls_cert_file = absl::GetFlag(FLAGS_tls_cert);
  options.tls_key_file = absl::GetFlag(FLAGS_tls_key);
  options.auth_tokens_file = absl::GetFlag(FLAGS_auth_tokens_file);
  if (options.shutdown_deadline < absl::ZeroDuration()) {
    return absl::InvalidArgumentError("--shutdown_deadline: must not be negative");
  }
  return options;
}

LoggingOptions LoggingOptionsFromFlags(const std::string& component) {
  LoggingOptions options;
  options.json = absl::GetFlag(FLAGS_log_json);
  options.level = absl::GetFlag(FLAGS_log_level);
  options.component = component;
  return options;
}

ServerOptions InitServerProcess(int argc, char** argv, const char* component,
                                const char* usage) {
  InstallShutdownSignalHandlers();
  ParseFlagsWithEnvironment(argc, argv, usage);
  if (absl::Status s = InitLogging(LoggingOptionsFromFlags(component)); !s.ok()) {
    std::fprintf(stderr, "%s\n", std::string(s.message()).c_str());
    std::exit(2);
  }
  absl::StatusOr<ServerOptions> options = ServerOptionsFromFlags();
  if (!options.ok()) {
    std::fprintf(stderr, "%s\n", std::string(options.status().message()).c_str());
    std::exit(2);
  }
  return *options;
}

}  // namespace common
