#include "tools/grounding/ambiguity_data.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "services/grounding/types.h"
#include "tools/eval/jsonl.h"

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

absl::Status ParseRegions(const nlohmann::json& j, const language::Analyzer& analyzer,
                          std::vector<grounding::Region>* out) {
  if (!j.contains("regions") || !j["regions"].is_array()) {
    return absl::InvalidArgumentError("regions: missing or not an array");
  }
  for (const auto& r : j["regions"]) {
    if (!r.contains("box") || !r["box"].is_array() || r["box"].size() != 4) {
      return absl::InvalidArgumentError("regions[].box: needs [x, y, w, h]");
    }
    grounding::Region region;
    region.box = {r["box"][0].get<float>(), r["box"][1].get<float>(), r["box"][2].get<float>(),
                  r["box"][3].get<float>()};
    region.score = r.value("score", 0.0f);
    const std::string caption = r.value("caption", "");
    auto annotated = analyzer.Annotate(caption, /*with_vectors=*/true);
    if (annotated.ok()) {
      region.caption = *std::move(annotated);
    } else {
      region.caption.text = caption;  // No tokens: the grounding skips it.
    }
    out->push_back(std::move(region));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<AmbiguityItem>> LoadAmbiguityItems(const std::string& path,
                                                              const language::Analyzer& analyzer,
                                                              const LoadOptions& options) {
  std::vector<AmbiguityItem> items;
  auto stats = eval::ReadJsonLines(path, [&](int, const nlohmann::json& j) -> absl::Status {
    if (!j.is_object()) return absl::InvalidArgumentError("not a JSON object");
    AmbiguityItem item;
    item.id = j.value("id", "");
    item.gold = j.value("state", "");
    grounding::AmbiguityState state;
    if (!grounding::ParseState(item.gold, &state)) {
      return absl::InvalidArgumentError(absl::StrCat("state: '", item.gold, "' is not a state"));
    }
    item.split = j.value("split", "");
    if (!options.split.empty() && item.split != options.split) return absl::OkStatus();
    const std::string instruction = j.value("instruction", "");
    if (options.no_hints || !j.contains("argument")) {
      auto parsed = analyzer.ParseInstruction(instruction);
      if (!parsed.ok()) return parsed.status();
      item.task = parsed->task;
      if (const language::ArgumentSpan* a = PickArgument(*parsed)) item.argument = a->text;
    } else {
      item.task = j.value("task", "");
      item.argument = j.value("argument", "");
    }
    if (!item.argument.empty()) {
      auto annotated = analyzer.Annotate(item.argument, /*with_vectors=*/true);
      if (annotated.ok()) {
        item.annotated_argument = *std::move(annotated);
        item.has_argument = true;
      }
    }
    try {
      absl::Status s = ParseRegions(j, analyzer, &item.regions);
      if (!s.ok()) return s;
    } catch (const nlohmann::json::exception& e) {  // Wrong JSON types in a region.
      return absl::InvalidArgumentError(absl::StrCat("regions: ", e.what()));
    }
    items.push_back(std::move(item));
    return absl::OkStatus();
  });
  if (!stats.ok()) return stats.status();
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
