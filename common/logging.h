// Process-wide logging set-up on spdlog: human-readable text by default, one JSON
// object per line with `json = true` (for log shippers).
#ifndef TTR_COMMON_LOGGING_H_
#define TTR_COMMON_LOGGING_H_

#include <string>

#include "absl/status/status.h"

namespace common {

struct LoggingOptions {
  bool json = false;            // JSON lines instead of text. Default: text.
  std::string level = "info";   // trace, debug, info, warn, error, critical, off.
  std::string component = "ttr";  // Logger name, shown in every line.
};

// Installs the default spdlog logger (stderr). Fails on an unknown level.
absl::Status InitLogging(const LoggingOptions& options);

}  // namespace common

#endif  // TTR_COMMON_LOGGING_H_
