#include "tools/eval/jsonl.h"

#include <fstream>
#include <iostream>

#include "absl/strings/str_cat.h"

namespace eval {

absl::StatusOr<JsonlStats> ReadJsonLines(
    const std::string& path,
    const std::function<absl::Status(int, const nlohmann::json&)>& on_item) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  JsonlStats stats;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++stats.lines;
    nlohmann::json item = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    absl::Status s = item.is_discarded() ? absl::InvalidArgumentError("malformed JSON")
                     : !item.is_object() ? absl::InvalidArgumentError("not a JSON object")
                                         : on_item(number, item);
    if (s.ok()) {
      ++stats.ok;
    } else {
      ++stats.skipped;
      std::cerr << path << ":" << number << ": " << s.message() << " (skipped)\n";
    }
  }
  return stats;
}

}  // namespace eval
