// ttr-eval labels --data F [--cv K] [--json]: semantic classes per token.
// Systems: "crf" (the shipped features, no parse), "crf+parse" (plus
// link-grammar features) and "grammar" (the link-grammar baseline). Without
// --cv the models in --models are evaluated (crf+parse only when its -lg files
// exist); with --cv K the CRFs are trained in-process on K-1 folds of F (item i
// is in fold i % K) and tested on the remaining fold.
#include <iostream>

#include "absl/flags/flag.h"
#include "services/language/corpus.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/language_eval.h"
#include "tools/eval/metrics.h"
#include "tools/language/grammar_baseline.h"

ABSL_FLAG(int, cv, 0, "labels/instructions: K-fold cross-validation on --data (0 = off)");

namespace eval {
namespace {

const std::vector<std::string> kClasses = {"object", "attribute", "spatial_landmark", "other"};

void Count(ConfusionCounter* counter, const language::CrfModel& model,
           const language::FeatureExtractor& fx, const std::vector<language::TokenInfo>& info,
           const language::LabelledPhrase& gold) {
  const language::CrfDecoding d = language::PredictClasses(fx, model, info);
  for (size_t i = 0; i < gold.labels.size(); ++i) {
    counter->Add(gold.labels[i], model.label_name(d.labels[i]));
  }
}

int RunLabels() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval labels: --data is required\n";
    return 2;
  }
  int skipped = 0;
  absl::StatusOr<std::vector<language::LabelledPhrase>> read =
      common::ReadJsonlItems(data, &language::PhraseFromJson, &std::cerr, &skipped);
  if (!read.ok()) {
    std::cerr << "ttr-eval labels: " << read.status() << "\n";
    return 1;
  }
  const std::vector<language::LabelledPhrase>& items = *read;
  absl::StatusOr<Extractors> extractors = OpenExtractors();
  if (!extractors.ok()) {
    std::cerr << "ttr-eval labels: " << extractors.status() << "\n";
    return 1;
  }
  std::unique_ptr<language::FeatureExtractor>* plain = &extractors->plain;
  std::unique_ptr<language::FeatureExtractor>* parsed = &extractors->parsed;
  ConfusionCounter crf(kClasses), crf_parse(kClasses), grammar(kClasses);
  bool have_parse_model = false;
  std::vector<std::vector<language::TokenInfo>> info;
  for (const auto& item : items) info.push_back((*parsed)->Analyze(Lowercase(item.tokens)));
  for (size_t i = 0; i < items.size(); ++i) {
    const std::vector<std::string> g = language::GrammarClasses(info[i]);
    for (size_t k = 0; k < g.size(); ++k) grammar.Add(items[i].labels[k], g[k]);
  }
  const int folds = absl::GetFlag(FLAGS_cv);
  if (folds > 1) {
    have_parse_model = true;
    for (int f = 0; f < folds; ++f) {
      std::vector<language::LabelledPhrase> train;
      for (size_t i = 0; i < items.size(); ++i) {
        if (static_cast<int>(i % folds) != f) train.push_back(items[i]);
      }
      auto m_plain = language::TrainClassModel(**plain, train);
      auto m_parse = language::TrainClassModel(**parsed, train);
      if (!m_plain.ok() || !m_parse.ok()) {
        std::cerr << "ttr-eval labels: training failed\n";
        return 1;
      }
      for (size_t i = f; i < items.size(); i += folds) {
        Count(&crf, *m_plain, **plain, info[i], items[i]);
        Count(&crf_parse, *m_parse, **parsed, info[i], items[i]);
      }
    }
  } else {
    const std::string dir = absl::GetFlag(FLAGS_models);
    auto m_plain = language::CrfModel::Load(dir + "/classes.crf");
    if (!m_plain.ok()) {
      std::cerr << "ttr-eval labels: " << m_plain.status() << "\n";
      return 1;
    }
    auto m_parse = language::CrfModel::Load(dir + "/classes-lg.crf");
    have_parse_model = m_parse.ok();
    for (size_t i = 0; i < items.size(); ++i) {
      Count(&crf, *m_plain, **plain, info[i], items[i]);
      if (have_parse_model) Count(&crf_parse, *m_parse, **parsed, info[i], items[i]);
    }
  }
  std::vector<SystemReport> systems = {ReportFrom("crf", crf)};
  if (have_parse_model) systems.push_back(ReportFrom("crf+parse", crf_parse));
  systems.push_back(ReportFrom("grammar", grammar));
  const std::string title = folds > 1 ? data + " (" + std::to_string(folds) + "-fold cv)" : data;
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json j = ToJson("labels", data, static_cast<int>(items.size()), systems);
    if (folds > 1) j["cv_folds"] = folds;
    j["skipped_lines"] = skipped;
    std::cout << j.dump() << "\n";
  } else {
    PrintTable(std::cout, "labels", title, static_cast<int>(items.size()), systems);
  }
  return 0;
}

const bool kRegistered = RegisterTask("labels", &RunLabels);

}  // namespace
}  // namespace eval
