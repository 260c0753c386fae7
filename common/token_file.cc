#include "common/token_file.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace common {

absl::StatusOr<std::map<std::string, std::string>> ParseTokens(const std::string& text) {
  std::map<std::string, std::string> tokens;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string token, name;
    if (!(words >> token) || token[0] == '#') continue;
    words >> name;
    tokens[token] = name.empty() ? token.substr(0, 4) + "..." : name;
  }
  if (tokens.empty()) return absl::InvalidArgumentError("the file has no token");
  return tokens;
}

absl::StatusOr<std::map<std::string, std::string>> ReadTokenFile(const std::string& path,
                                                                 const std::string& flag) {
  std::ifstream in(path);
  if (!in) return absl::InvalidArgumentError(absl::StrCat(flag, ": cannot read '", path, "'"));
  std::stringstream text;
  text << in.rdbuf();
  absl::StatusOr<std::map<std::string, std::string>> tokens = ParseTokens(text.str());
  if (!tokens.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(flag, ": '", path, "' has no token"));
  }
  return tokens;
}

}  // namespace common
