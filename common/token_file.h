// Bearer-token files: one "TOKEN [NAME]" per line, '#' starts a comment line,
// blank lines skipped; a token without a name is named by its first 4 characters.
// The format of --auth_tokens_file (common/server.cc) and --console_tokens_file.
// Pure functions; thread-safe.
#ifndef TTR_COMMON_TOKEN_FILE_H_
#define TTR_COMMON_TOKEN_FILE_H_

#include <map>
#include <string>

#include "absl/status/statusor.h"

namespace common {

// Token -> name, from a token file's text. INVALID_ARGUMENT when it holds no token.
absl::StatusOr<std::map<std::string, std::string>> ParseTokens(const std::string& text);

// Reads and parses the file at `path`; `flag` (e.g. "--console_tokens_file") names it
// in errors. INVALID_ARGUMENT when it cannot be read or holds no token.
absl::StatusOr<std::map<std::string, std::string>> ReadTokenFile(const std::string& path,
                                                                 const std::string& flag);

}  // namespace common

#endif  // TTR_COMMON_TOKEN_FILE_H_
