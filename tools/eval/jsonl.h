// JSON Lines reading for datasets: each malformed line is reported on stderr
// with its line number and skipped, never silently dropped.
#ifndef TTR_TOOLS_EVAL_JSONL_H_
#define TTR_TOOLS_EVAL_JSONL_H_

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace eval {

struct JsonlStats {
  int lines = 0;    // Non-empty lines read.
  int ok = 0;       // Lines the callback accepted.
  int skipped = 0;  // Malformed JSON or rejected by the callback.
};

// Calls `on_item(line_number, json)` for every non-empty line. A JSON parse
// error or a non-OK status from the callback is printed as
// "<path>:<line>: <message> (skipped)" and counted as skipped. Fails only when
// the file cannot be opened.
absl::StatusOr<JsonlStats> ReadJsonLines(
    const std::string& path,
    const std::function<absl::Status(int line_number, const nlohmann::json& item)>& on_item);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_JSONL_H_
