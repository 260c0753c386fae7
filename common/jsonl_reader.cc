#include "common/jsonl_reader.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace common {
namespace {

// The status of one line: its parse, then the callback. Never throws.
absl::Status ReadLine(const std::string& line, const JsonlLineFn& on_line) {
  nlohmann::json object;
  try {
    object = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 1, column 7: ...".
    std::string why = e.what();
    const size_t cut = why.find("] ");
    if (cut != std::string::npos) why = why.substr(cut + 2);
    return absl::InvalidArgumentError(absl::StrCat("json: malformed (", why, ")"));
  }
  if (!object.is_object()) return absl::InvalidArgumentError("json: not an object");
  try {
    return on_line(object);
  } catch (const nlohmann::json::exception& e) {  // A reader that used get<>() unchecked.
    return absl::InvalidArgumentError(absl::StrCat("json: ", e.what()));
  }
}

}  // namespace

JsonlStats ReadJsonlText(const std::string& name, const std::string& text,
                         const JsonlLineFn& on_line) {
  JsonlStats stats;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++stats.lines;
    const absl::Status s = ReadLine(line, on_line);
    if (s.ok()) {
      ++stats.ok;
    } else {
      ++stats.skipped;
      stats.reports.push_back(absl::StrCat(name, ":", number, ": ", s.message()));
    }
  }
  return stats;
}

absl::StatusOr<JsonlStats> ReadJsonl(const std::string& path, const JsonlLineFn& on_line) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ReadJsonlText(path, buffer.str(), on_line);
}

void PrintReports(const std::string& path, const JsonlStats& stats, std::ostream& out) {
  for (const std::string& r : stats.reports) out << r << "\n";
  if (stats.skipped > 0) {
    out << path << ": " << stats.ok << " of " << stats.lines << " lines read, " << stats.skipped
        << " skipped\n";
  }
}

}  // namespace common
