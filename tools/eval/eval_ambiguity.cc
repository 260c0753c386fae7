// ttr-eval ambiguity --data F [--no_hints] [--split S] [--variant V] [--json]
//   [--grounding_params P]: ambiguity-state identification (the paper's Table 6).
// Every variant (meteor, avg, swi, ttr) runs the same pipeline with its own tuned
// parameters from P; the table shows per-state P/R/F1 side by side plus macro F1
// and accuracy, then the confusion matrix of --variant. With --no_hints the
// instruction is parsed by the language library (task type, argument, role).
// An item whose argument cannot be found or grounded counts as predicted "ERR".
#include "absl/algorithm/container.h"
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <random>

#include "absl/flags/flag.h"
#include "services/grounding/params.h"
#include "services/grounding/wordnet_lexicon.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/metrics.h"
#include "tools/grounding/ambiguity_data.h"

ABSL_FLAG(std::string, variant, "ttr", "ambiguity: variant whose confusion matrix is printed");
ABSL_FLAG(bool, ambiguity_errors, false,
          "ambiguity: print each item --variant gets wrong (argument, prediction, state reason) to stderr");
ABSL_FLAG(std::vector<std::string>, ambiguity_trace, {},
          "ambiguity: item ids whose whole grounding trace (every region's fate) --variant prints to stderr");
ABSL_FLAG(std::string, eval_grounding_params, "data/params/grounding.json",
          "ambiguity: tuned grounding parameters");
ABSL_FLAG(double, ambiguity_box_jitter, 0,
          "ambiguity: move and resize every region box by up to this fraction of its size "
          "(uniform, per side), as a detector's boxes differ from people's: a robustness check");
ABSL_FLAG(uint32_t, ambiguity_jitter_seed, 1, "ambiguity: seed of --ambiguity_box_jitter");

namespace eval {
namespace {

// Moves each box by up to `fraction` of its width/height and scales each side by
// 1 +- `fraction` (uniform), from a mt19937 seeded with `seed`: the same boxes on
// every platform (the engine's output is standardised; no std distribution).
void JitterBoxes(double fraction, uint32_t seed, std::vector<grounding_tools::AmbiguityItem>* items) {
  std::mt19937 rng(seed);
  auto u = [&] { return fraction * (2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0); };
  for (auto& item : *items) {
    for (grounding::Region& r : item.regions) {
      grounding::Box& b = r.box;
      b.x += static_cast<float>(u() * b.w);
      b.y += static_cast<float>(u() * b.h);
      b.w = std::max(1.0f, static_cast<float>(b.w * (1 + u())));
      b.h = std::max(1.0f, static_cast<float>(b.h * (1 + u())));
    }
  }
}

int RunAmbiguity() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval ambiguity: --data is required\n";
    return 2;
  }
  grounding::Variant shown;
  if (!grounding::ParseVariant(absl::GetFlag(FLAGS_variant), &shown)) {
    std::cerr << "ttr-eval ambiguity: --variant must be meteor, avg, swi or ttr\n";
    return 2;
  }
  auto params = grounding::LoadParams(absl::GetFlag(FLAGS_eval_grounding_params));
  if (!params.ok()) {
    std::cerr << "ttr-eval ambiguity: " << params.status() << "\n";
    return 1;
  }
  language::AnalyzerOptions aopt;
  aopt.models_dir = absl::GetFlag(FLAGS_models);
  auto analyzer = language::Analyzer::Load(aopt);
  if (!analyzer.ok()) {
    std::cerr << "ttr-eval ambiguity: " << analyzer.status() << "\n";
    return 1;
  }
  grounding_tools::LoadOptions lopt;
  lopt.no_hints = absl::GetFlag(FLAGS_no_hints);
  lopt.split = absl::GetFlag(FLAGS_split);
  int skipped = 0;
  auto items = grounding_tools::LoadAmbiguityItems(data, **analyzer, lopt, &skipped);
  if (!items.ok()) {
    std::cerr << "ttr-eval ambiguity: " << items.status() << "\n";
    return 1;
  }
  if (const double f = absl::GetFlag(FLAGS_ambiguity_box_jitter); f > 0) {
    JitterBoxes(f, absl::GetFlag(FLAGS_ambiguity_jitter_seed), &*items);
  }
  grounding::WordNetLexicon lexicon(&(*analyzer)->wordnet());
  grounding::Grounder grounder(&lexicon, *params);
  std::vector<SystemReport> reports;
  std::vector<ConfusionCounter> counters;
  for (grounding::Variant v : grounding::kAllVariants) {
    ConfusionCounter counter(grounding_tools::StateNames());
    for (const auto& item : *items) counter.Add(item.gold, grounding_tools::Predict(grounder, item, v));
    reports.push_back(ReportFrom(grounding::VariantName(v), counter));
    counters.push_back(std::move(counter));
  }
  if (absl::GetFlag(FLAGS_ambiguity_errors)) {
    for (const auto& item : *items) {
      const std::string predicted = grounding_tools::Predict(grounder, item, shown);
      const bool traced = absl::c_linear_search(absl::GetFlag(FLAGS_ambiguity_trace), item.id);
      if (predicted == item.gold && !traced) continue;
      std::string reason;
      if (item.has_argument) {
        auto r = grounder.Ground(item.annotated_argument, item.regions, shown);
        reason = r.ok() ? r->trace.back().note : std::string(r.status().message());
      }
      std::cerr << item.id << ": gold " << item.gold << " predicted " << predicted << " task '"
                << item.task << "' argument '" << item.argument << "' object '"
                << item.annotated_argument.object_head << "': " << reason << "\n";
      if (!item.has_argument) continue;
      auto r = grounder.Ground(item.annotated_argument, item.regions, shown);
      if (!r.ok()) continue;
      if (traced) {
        std::cerr << "    argument [";
        for (const auto& tok : item.annotated_argument.tokens) {
          std::cerr << " " << tok.text << "/" << common::SemanticClassName(tok.semantic_class)[0];
        }
        std::cerr << " ]\n";
        for (const auto& t : r->trace) {
          std::cerr << "    trace " << t.action << " region " << t.region_index;
          if (t.region_index >= 0) {
            const auto& cap = item.regions[t.region_index].caption;
            std::cerr << " '" << cap.text << "' [";
            for (const auto& tok : cap.tokens) {
              std::cerr << " " << tok.text << "/" << common::SemanticClassName(tok.semantic_class)[0];
            }
            std::cerr << " ]";
          }
          std::cerr << " -> " << t.into_candidate << " f=" << t.similarity << " iou=" << t.iou << " " << t.note
                    << "\n";
        }
      }
      for (const auto& c : r->candidates) {
        if (!c.matches_argument) continue;
        std::cerr << "    candidate '" << c.caption << "' score " << c.score << " regions";
        for (int i : c.region_indices) std::cerr << " " << i << ":'" << item.regions[i].caption.text << "'";
        std::cerr << "\n";
      }
    }
  }
  const int n = static_cast<int>(items->size());
  const std::string label = lopt.split.empty() ? data : data + " (split " + lopt.split + ")";
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json j = ToJson("ambiguity", label, n, reports);
    j["skipped_lines"] = skipped;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  PrintTable(std::cout, lopt.no_hints ? "ambiguity (no hints)" : "ambiguity (hints)", label, n, reports);
  std::cout << "lines skipped (reported on stderr): " << skipped << "\n\n";
  counters[static_cast<int>(shown)].PrintConfusion(
      std::cout, std::string("confusion matrix, ") + grounding::VariantName(shown));
  return 0;
}

const bool kAmbiguityRegistered = RegisterTask("ambiguity", &RunAmbiguity);

}  // namespace
}  // namespace eval
