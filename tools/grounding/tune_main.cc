// ttr-tune: grid search of the grounding parameters on the validation split of
// an ambiguity dataset, for every variant alike (each over the parameters it
// uses: alpha for all; the SWI class weights for swi and ttr; beta for ttr).
// Maximises macro F1 (then accuracy; among ties, the setting nearest the centre
// of the tied plateau); writes the params file the service loads.
//   ttr-tune --tune_data data/grounding/dev.jsonl --tune_split val
//            --tune_models build/models --tune_out data/params/grounding.json
#include <cstdio>
#include <fstream>
#include <iostream>

#include "absl/flags/flag.h"
#include "common/flags.h"
#include "services/grounding/params.h"
#include "services/grounding/wordnet_lexicon.h"
#include "tools/eval/metrics.h"
#include "tools/grounding/ambiguity_data.h"

ABSL_FLAG(std::string, tune_data, "data/grounding/dev.jsonl", "Ambiguity dataset (JSONL)");
ABSL_FLAG(std::string, tune_split, "val", "Split to tune on; never the test split");
ABSL_FLAG(std::string, tune_models, "build/models", "Language models directory");
ABSL_FLAG(std::string, tune_out, "data/params/grounding.json", "Params file to write");
ABSL_FLAG(bool, tune_no_hints, true, "Parse the instructions (as the test run does)");

namespace {

using grounding::GroundingParams;
using grounding::Variant;

struct Score {
  double macro_f1 = -1, accuracy = -1;
  bool operator>(const Score& o) const {
    return macro_f1 > o.macro_f1 + 1e-9 || (std::abs(macro_f1 - o.macro_f1) <= 1e-9 && accuracy > o.accuracy + 1e-9);
  }
};

Score Evaluate(const grounding::Grounder& grounder,
               const std::vector<grounding_tools::AmbiguityItem>& items, Variant v,
               const GroundingParams& p) {
  eval::ConfusionCounter counter(grounding_tools::StateNames());
  for (const auto& item : items) counter.Add(item.gold, grounding_tools::Predict(grounder, item, v, &p));
  return Score{counter.MacroF1(), counter.Accuracy()};
}

std::vector<float> AsVector(const GroundingParams& p) {
  return {p.alpha, p.beta, p.weights[0], p.weights[1], p.weights[2], p.weights[3]};
}

GroundingParams CentreOf(const std::vector<GroundingParams>& tied) {
  if (tied.empty()) return GroundingParams{};
  std::vector<float> mean(6, 0.0f);
  for (const auto& p : tied) {
    const std::vector<float> x = AsVector(p);
    for (size_t i = 0; i < x.size(); ++i) mean[i] += x[i] / tied.size();
  }
  size_t best = 0;
  float best_d = 1e30f;
  for (size_t k = 0; k < tied.size(); ++k) {
    const std::vector<float> x = AsVector(tied[k]);
    float d = 0;
    for (size_t i = 0; i < x.size(); ++i) d += (x[i] - mean[i]) * (x[i] - mean[i]);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return tied[best];
}

std::vector<float> Range(float lo, float hi, float step) {
  std::vector<float> out;
  for (float x = lo; x <= hi + 1e-6f; x += step) out.push_back(x);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  common::ParseFlagsWithEnvironment(argc, argv, "ttr-tune: grid search of grounding params");
  if (absl::GetFlag(FLAGS_tune_split) == "test") {
    std::cerr << "ttr-tune: refusing to tune on the test split\n";
    return 2;
  }
  language::AnalyzerOptions aopt;
  aopt.models_dir = absl::GetFlag(FLAGS_tune_models);
  auto analyzer = language::Analyzer::Load(aopt);
  if (!analyzer.ok()) {
    std::cerr << "ttr-tune: " << analyzer.status() << "\n";
    return 1;
  }
  grounding_tools::LoadOptions lopt;
  lopt.no_hints = absl::GetFlag(FLAGS_tune_no_hints);
  lopt.split = absl::GetFlag(FLAGS_tune_split);
  auto items = grounding_tools::LoadAmbiguityItems(absl::GetFlag(FLAGS_tune_data), **analyzer, lopt);
  if (!items.ok()) {
    std::cerr << "ttr-tune: " << items.status() << "\n";
    return 1;
  }
  std::cerr << "ttr-tune: " << items->size() << " items in split '" << lopt.split << "'\n";
  grounding::WordNetLexicon lexicon(&(*analyzer)->wordnet());
  grounding::ParamsByVariant best_params;
  grounding::Grounder grounder(&lexicon, best_params);
  const std::vector<float> alphas = Range(0.0f, 0.95f, 0.05f);
  const std::vector<float> betas = {0.05f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f};
  const std::vector<float> attribute_w = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
  const std::vector<float> landmark_w = {0.0f, 0.1f, 0.3f};
  const std::vector<float> other_w = {0.0f, 0.05f, 0.2f};
  for (Variant v : grounding::kAllVariants) {
    Score best;
    std::vector<GroundingParams> tied;  // Every setting with the best score.
    const bool weighted = v == Variant::kSwi || v == Variant::kTtr;
    const std::vector<float> bs = v == Variant::kTtr ? betas : std::vector<float>{0.5f};
    for (float aw : weighted ? attribute_w : std::vector<float>{1.0f}) {
      for (float lw : weighted ? landmark_w : std::vector<float>{1.0f}) {
        for (float ow : weighted ? other_w : std::vector<float>{1.0f}) {
          for (float beta : bs) {
            for (float alpha : alphas) {
              GroundingParams p;
              p.alpha = alpha;
              p.beta = beta;
              p.weights = {1.0f, aw, lw, ow};
              const Score s = Evaluate(grounder, *items, v, p);
              if (s > best) {
                best = s;
                tied.clear();
              }
              if (!(best > s)) tied.push_back(p);
            }
          }
        }
      }
    }
    // A small validation split leaves plateaus of equally good settings; take the
    // one nearest the plateau's centre rather than its first corner.
    const GroundingParams chosen = CentreOf(tied);
    best_params[static_cast<int>(v)] = chosen;
    std::printf("%-7s alpha=%.2f beta=%.2f weights=[%.2f %.2f %.2f %.2f] val macro_f1=%.3f "
                "accuracy=%.3f (%zu settings tie)\n",
                grounding::VariantName(v), chosen.alpha, chosen.beta, chosen.weights[0],
                chosen.weights[1], chosen.weights[2], chosen.weights[3], best.macro_f1,
                best.accuracy, tied.size());
  }
  std::ofstream out(absl::GetFlag(FLAGS_tune_out));
  out << grounding::ParamsToJson(best_params);
  if (!out) {
    std::cerr << "ttr-tune: cannot write " << absl::GetFlag(FLAGS_tune_out) << "\n";
    return 1;
  }
  std::cerr << "ttr-tune: wrote " << absl::GetFlag(FLAGS_tune_out) << "\n";
  return 0;
}
