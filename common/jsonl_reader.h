// Reading JSON Lines datasets (DESIGN.md section 4) for the tools and clients.
// Each non-blank line must be one JSON object; the caller's callback turns it
// into an item. A bad line (malformed JSON, not an object, or a callback error
// "<field>: <why>", see json_fields.h) is reported as
//   <file>:<line>: <field>: <why>
// and skipped: never thrown, never silently dropped. Thread-compatible.
//
//   std::vector<Item> items;
//   TTR_ASSIGN_OR_RETURN(common::JsonlStats stats, common::ReadJsonl(path,
//       [&](const nlohmann::json& j) -> absl::Status {
//         TTR_ASSIGN_OR_RETURN(std::string text, common::RequiredString(j, "text"));
//         items.push_back({text});
//         return absl::OkStatus();
//       }));
//   common::PrintReports(stats, std::cerr);
#ifndef TTR_COMMON_JSONL_READER_H_
#define TTR_COMMON_JSONL_READER_H_

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace common {

struct JsonlStats {
  int lines = 0;                     // Non-blank lines.
  int ok = 0;                        // Lines the callback accepted (kept or filtered out).
  int skipped = 0;                   // Bad lines; one report each.
  std::vector<std::string> reports;  // "<file>:<line>: <field>: <why>", in line order.
};

// Called once per non-blank line with its JSON object. A non-OK status marks the
// line bad; its message should read "<field>: <why>".
using JsonlLineFn = std::function<absl::Status(const nlohmann::json& object)>;

// Reads `path` line by line. Malformed JSON is reported as "json: malformed
// (<parser's reason>)", a non-object as "json: not an object"; a JSON type error
// escaping the callback as "json: <what>". NOT_FOUND only when the file cannot be
// opened; every other problem is a report.
absl::StatusOr<JsonlStats> ReadJsonl(const std::string& path, const JsonlLineFn& on_line);

// The same over text already in memory; `name` stands for the file in reports.
JsonlStats ReadJsonlText(const std::string& name, const std::string& text,
                         const JsonlLineFn& on_line);

// Writes each report on its own line, then "<file>: <ok> of <lines> lines read,
// <skipped> skipped" when anything was skipped.
void PrintReports(const std::string& path, const JsonlStats& stats, std::ostream& out);

// Every item of `path` that `parse` accepts, in file order; the bad lines are
// written to `report` (may be null) as PrintReports does, and counted in
// `skipped` (may be null). NOT_FOUND only when the file cannot be opened.
template <typename T>
absl::StatusOr<std::vector<T>> ReadJsonlItems(const std::string& path,
                                              absl::StatusOr<T> (*parse)(const nlohmann::json&),
                                              std::ostream* report, int* skipped = nullptr) {
  std::vector<T> items;
  absl::StatusOr<JsonlStats> stats = ReadJsonl(path, [&](const nlohmann::json& j) -> absl::Status {
    absl::StatusOr<T> item = parse(j);
    if (!item.ok()) return item.status();
    items.push_back(*std::move(item));
    return absl::OkStatus();
  });
  if (!stats.ok()) return stats.status();
  if (report != nullptr) PrintReports(path, *stats, *report);
  if (skipped != nullptr) *skipped = stats->skipped;
  return items;
}

}  // namespace common

#endif  // TTR_COMMON_JSONL_READER_H_
