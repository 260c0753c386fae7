#include "tools/grounding/ambiguity_data.h"

#include "absl/strings/str_cat.h"
#include "common/json_fields.h"
#include "common/jsonl_reader.h"
#include "common/region_json.h"
#include "common/status_macros.h"
#include "services/grounding/types.h"

namespace grounding_tools {

std::string VisualRole(const std::string& task) {
  if (task == "change_state") return "device";
  if (task == "motion") return "goal";
  return "object";
}

namespace {

// The argument span that is grounded visually: the task's visual role first,
// then any of object/device/goal/area in sentence order.
const language::ArgumentSpan* PickArgument(const language::ParsedInstruction& parsed) {
  const std::string role = VisualRole(parsed.task);
  for (const auto& a : parsed.arguments) {
    if (a.role == role) return &a;
  }
  for (const char* r : {"object", "device", "goal", "area"}) {
    for (const auto& a : parsed.arguments) {
      if (a.role == r) return &a;
    }
  }
  return nullptr;
}

// The regions with their captions annotated (with class vectors).
std::vector<grounding::Region> AnnotateRegions(std::vector<common::JsonRegion> regions,
                                               const language::Analyzer& analyzer) {
  std::vector<grounding::Region> out;
  for (common::JsonRegion& r : regions) {
    grounding::Region region;
    region.box = {r.box.x, r.box.y, r.box.w, r.box.h};
    region.score = r.score.value_or(0.0f);
    auto annotated = analyzer.Annotate(r.caption, /*with_vectors=*/true);
    if (annotated.ok()) {
      region.caption = *std::move(annotated);
    } else {
      region.caption.text = std::move(r.caption);  // No tokens: the grounding skips it.
    }
    out.push_back(std::move(region));
  }
  return out;
}

// One dataset line as an item; "<field>: <why>" when a field is missing or mistyped.
absl::Status ParseItem(const nlohmann::json& j, const language::Analyzer& analyzer,
                       const LoadOptions& options, AmbiguityItem* item, bool* keep) {
  *keep = false;
  TTR_ASSIGN_OR_RETURN(item->id, common::OptionalString(j, "id"));
  TTR_ASSIGN_OR_RETURN(item->gold, common::RequiredString(j, "state"));
  grounding::AmbiguityState state;
  if (!grounding::ParseState(item->gold, &state)) {
    return common::FieldError("state", absl::StrCat("'", item->gold, "' is not a state"));
  }
  TTR_ASSIGN_OR_RETURN(item->split, common::OptionalString(j, "split"));
  TTR_ASSIGN_OR_RETURN(const std::string instruction, common::RequiredString(j, "instruction"));
  TTR_ASSIGN_OR_RETURN(const std::string task, common::OptionalString(j, "task"));
  TTR_ASSIGN_OR_RETURN(const std::string argument, common::OptionalString(j, "argument"));
  TTR_RETURN_IF_ERROR(common::OptionalString(j, "role").status());
  // Regions are checked before the split filter so a bad line is reported in every run.
  TTR_ASSIGN_OR_RETURN(std::vector<common::JsonRegion> regions, common::RegionsField(j));
  if (!options.split.empty() && item->split != options.split) return absl::OkStatus();
  item->regions = AnnotateRegions(std::move(regions), analyzer);
  if (options.no_hints || !j.contains("argument")) {
    auto parsed = analyzer.ParseInstruction(instruction);
    if (!parsed.ok()) return common::FieldError("instruction", parsed.status().message());
    item->task = parsed->task;
    if (const language::ArgumentSpan* a = PickArgument(*parsed)) item->argument = a->text;
  } else {
    item->task = task;
    item->argument = argument;
  }
  if (!item->argument.empty()) {
    auto annotated = analyzer.Annotate(item->argument, /*with_vectors=*/true);
    if (annotated.ok()) {
      item->annotated_argument = *std::move(annotated);
      item->has_argument = true;
    }
  }
  *keep = true;
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<AmbiguityItem>> LoadAmbiguityItems(const std::string& path,
                                                              const language::Analyzer& analyzer,
                                                              const LoadOptions& options,
                                                              int* skipped) {
  std::vector<AmbiguityItem> items;
  absl::StatusOr<common::JsonlStats> stats =
      common::ReadJsonl(path, [&](const nlohmann::json& j) -> absl::Status {
        AmbiguityItem item;
        bool keep = false;
        TTR_RETURN_IF_ERROR(ParseItem(j, analyzer, options, &item, &keep));
        if (keep) items.push_back(std::move(item));
        return absl::OkStatus();
      });
  if (!stats.ok()) return stats.status();
  if (options.report != nullptr) common::PrintReports(path, *stats, *options.report);
  if (skipped != nullptr) *skipped = stats->skipped;
  return items;
}

std::string Predict(const grounding::Grounder& grounder, const AmbiguityItem& item,
                    grounding::Variant variant, const grounding::GroundingParams* params) {
  if (!item.has_argument) return "ERR";
  auto result = grounder.Ground(item.annotated_argument, item.regions, variant, params);
  if (!result.ok()) return "ERR";
  return grounding::StateName(result->state);
}

const std::vector<std::string>& StateNames() {
  static const auto* names =
      new std::vector<std::string>{"NQ", "AA", "IMA", "AM", "ANF", "AOA", "NF"};
  return *names;
}

}  // namespace grounding_tools
