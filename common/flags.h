// Command-line parsing with an environment fallback for deploy files: a flag
// --foo_bar can also be set as TTR_FOO_BAR; the command line wins.
#ifndef TTR_COMMON_FLAGS_H_
#define TTR_COMMON_FLAGS_H_

#include <string>
#include "absl/strings/string_view.h"
#include <vector>

namespace common {

// Applies TTR_* environment variables to the registered flags, then parses the
// command line. Exits with status 2 and a message on a bad value. Returns the
// positional arguments (argv[0] first). In release builds (NDEBUG) it also turns
// off Abseil's Mutex deadlock detection, which costs CPU on every lock.
std::vector<char*> ParseFlagsWithEnvironment(int argc, char** argv, const char* usage);

// The environment variable for a flag name: "language_address" -> "TTR_LANGUAGE_ADDRESS".
std::string EnvironmentNameForFlag(absl::string_view flag_name);

}  // namespace common

#endif  // TTR_COMMON_FLAGS_H_
