// Flags every server shares (--address, --max_message_bytes, --internal_max_message_bytes, --shutdown_deadline,
// --metrics_address, --tls_cert, --tls_key, --auth_tokens_file, --log_json, --log_level) and the environment-variable fallback that deploy files
// use: a flag --foo_bar can also be set as TTR_FOO_BAR; the command line wins.
#ifndef TTR_COMMON_SERVER_FLAGS_H_
#define TTR_COMMON_SERVER_FLAGS_H_

#include <string>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "common/flags.h"
#include "common/logging.h"
#include "common/server.h"

ABSL_DECLARE_FLAG(std::string, address);
ABSL_DECLARE_FLAG(int, max_message_bytes);
ABSL_DECLARE_FLAG(int, internal_max_message_bytes);
ABSL_DECLARE_FLAG(absl::Duration, shutdown_deadline);
ABSL_DECLARE_FLAG(bool, log_json);
ABSL_DECLARE_FLAG(std::string, log_level);

namespace common {

// ServerOptions from --address, --max_message_bytes, --shutdown_deadline,
// --metrics_address, --tls_cert, --tls_key and --auth_tokens_file.
absl::StatusOr<ServerOptions> ServerOptionsFromFlags();

// LoggingOptions from --log_json and --log_level, named `component`.
LoggingOptions LoggingOptionsFromFlags(const std::string& component);

// The usual start of a server main: parse flags (with environment), install the
// shutdown signal handlers and set up logging. Exits with status 2 on bad flags.
ServerOptions InitServerProcess(int argc, char** argv, const char* component,
                                const char* usage);

}  // namespace common

#endif  // TTR_COMMON_SERVER_FLAGS_H_
