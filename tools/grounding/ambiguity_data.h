// Loading of an ambiguity dataset (DESIGN.md section 4) into grounding inputs,
// shared by `ttr-eval ambiguity` and `ttr-tune`: every caption and the argument
// are annotated (with class vectors) by the language library; with `no_hints`
// the instruction is parsed instead of using the task/argument/role hints.
// Malformed lines are reported with their line numbers and skipped.
// Not thread-safe (one loader per tool run).
#ifndef TTR_TOOLS_GROUNDING_AMBIGUITY_DATA_H_
#define TTR_TOOLS_GROUNDING_AMBIGUITY_DATA_H_

#include <iostream>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "services/grounding/grounder.h"
#include "services/grounding/types.h"
#include "services/language/analyzer.h"

namespace grounding_tools {

struct AmbiguityItem {
  std::string id;
  std::string gold;         // "NQ", "AA", ...
  std::string split;        // "val", "test" or "" when the file has no split.
  std::string task;         // Hint, or the parsed task with no_hints.
  std::string argument;     // Hint, or the parsed argument span with no_hints; "" if none.
  bool has_argument = false;
  common::AnnotatedPhrase annotated_argument;
  std::vector<grounding::Region> regions;
};

struct LoadOptions {
  bool no_hints = false;  // Parse the instruction instead of reading the hints.
  std::string split;      // Keep only items of this split; "" keeps all.
  std::ostream* report = &std::cerr;  // Where bad lines are reported; null = nowhere.
};

// The visually grounded role of a task: device for change_state, goal for motion, else object.
std::string VisualRole(const std::string& task);

// Reads and annotates `path`. Each bad line ("<file>:<line>: <field>: <why>") goes to
// options.report and is counted in `skipped` (may be null). Fails only when the
// file cannot be read.
absl::StatusOr<std::vector<AmbiguityItem>> LoadAmbiguityItems(const std::string& path,
                                                              const language::Analyzer& analyzer,
                                                              const LoadOptions& options,
                                                              int* skipped = nullptr);

// The predicted state name of one item, or "ERR" when the item has no argument
// or Ground fails. `params` null = the grounder's own.
std::string Predict(const grounding::Grounder& grounder, const AmbiguityItem& item,
                    grounding::Variant variant, const grounding::GroundingParams* params = nullptr);

// The seven state names in report order.
const std::vector<std::string>& StateNames();

}  // namespace grounding_tools

#endif  // TTR_TOOLS_GROUNDING_AMBIGUITY_DATA_H_
