// ttr-eval labels --data F [--cv K [--cv_by_scene] [--cv_train_extra E]] [--json]:
// semantic classes per token. Systems: "crf" (the shipped features, no parse),
// "crf+parse" (plus link-grammar features) and "grammar" (the link-grammar
// baseline). Without --cv the models in --models are evaluated (crf+parse only
// when its -lg files exist); with --cv K the CRFs are trained in-process on K-1
// folds of F and tested on the remaining fold. Item i is in fold i % K; with
// --cv_by_scene an item with a "scene" is in fold (index of its scene among F's
// sorted distinct scenes) % K, so one scene's captions never straddle train and
// test (items without a scene keep i % K). --cv_train_extra E adds E's items to
// every fold's training set, leaving out each one whose token sequence is a test
// item of that fold, or already a training item from F (no double weight: E may
// contain F, as phrases.jsonl contains vg_phrases.jsonl); with --cv_by_scene
// also each one whose "scene" is a test scene of that fold (another caption of
// the same picture), so F may be a subset of the scenes' captions in E.
// --labels_errors prints to stderr the crf system's confusion matrix and every
// item it gets wrong (in --cv: as predicted by the fold that held it out), one
// line each: wrong tokens as word/gold>predicted, the rest as word/gold
// (o object, a attribute, l spatial_landmark, - other).
#include <iostream>

#include "absl/flags/flag.h"
#include "common/jsonl_reader.h"
#include "services/language/corpus.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/folds.h"
#include "tools/eval/language_eval.h"
#include "tools/eval/metrics.h"
#include "tools/language/grammar_baseline.h"

ABSL_FLAG(int, cv, 0, "labels/instructions: K-fold cross-validation on --data (0 = off)");
ABSL_FLAG(bool, cv_by_scene, false,
          "labels: with --cv, fold = index of the item's \"scene\" among the sorted distinct "
          "scenes, mod K (items without a scene: index mod K)");
ABSL_FLAG(std::string, cv_train_extra, "",
          "labels: with --cv, also train every fold on this file's items, except those whose "
          "token sequence is in the fold's test items or already in its training items, and "
          "(with --cv_by_scene) those whose \"scene\" is one of the fold's test scenes");

ABSL_FLAG(bool, cv_parse, true,
          "labels: with --cv, also train and report the crf+parse system (about half the time)");
ABSL_FLAG(double, cv_l2, -1,
          "labels: with --cv, the L2 penalty of the class CRFs (< 0: the shipped value)");
ABSL_FLAG(bool, labels_errors, false,
          "labels: print the crf system's confusion matrix and wrong items to stderr");

namespace eval {
namespace {

const std::vector<std::string> kClasses = {"object", "attribute", "spatial_landmark", "other"};

const char* Short(const std::string& label) {
  if (label == "object") return "o";
  if (label == "attribute") return "a";
  if (label == "spatial_landmark") return "l";
  return "-";
}

// Counts the item's tokens; returns the item in the --labels_errors line format
// when a token is wrong, else "".
std::string Count(ConfusionCounter* counter, const language::CrfModel& model,
                  const language::FeatureExtractor& fx,
                  const std::vector<language::TokenInfo>& info,
                  const language::LabelledPhrase& gold) {
  const language::CrfDecoding d = language::PredictClasses(fx, model, info);
  std::string line;
  bool wrong = false;
  for (size_t i = 0; i < gold.labels.size(); ++i) {
    const std::string& predicted = model.label_name(d.labels[i]);
    counter->Add(gold.labels[i], predicted);
    line += (i > 0 ? " " : "") + gold.tokens[i] + "/" + Short(gold.labels[i]);
    if (predicted != gold.labels[i]) {
      wrong = true;
      line += std::string(">") + Short(predicted);
    }
  }
  return wrong ? line : std::string();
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
  std::vector<std::string> errors(items.size());  // crf system, "" when right.
  bool have_parse_model = false;
  std::vector<std::vector<language::TokenInfo>> info;
  for (const auto& item : items) info.push_back((*parsed)->Analyze(Lowercase(item.tokens)));
  for (size_t i = 0; i < items.size(); ++i) {
    const std::vector<std::string> g = language::GrammarClasses(info[i]);
    for (size_t k = 0; k < g.size(); ++k) grammar.Add(items[i].labels[k], g[k]);
  }
  const int folds = absl::GetFlag(FLAGS_cv);
  if (folds > 1) {
    have_parse_model = absl::GetFlag(FLAGS_cv_parse);
    language::CrfTrainOptions options = language::ClassModelOptions();
    if (absl::GetFlag(FLAGS_cv_l2) >= 0) options.l2 = absl::GetFlag(FLAGS_cv_l2);
    std::vector<language::LabelledPhrase> extra;
    const std::string extra_path = absl::GetFlag(FLAGS_cv_train_extra);
    if (!extra_path.empty()) {
      auto read_extra =
          common::ReadJsonlItems(extra_path, &language::PhraseFromJson, &std::cerr);
      if (!read_extra.ok()) {
        std::cerr << "ttr-eval labels: " << read_extra.status() << "\n";
        return 1;
      }
      extra = *std::move(read_extra);
    }
    std::vector<int> scenes;
    for (const auto& item : items) scenes.push_back(item.scene);
    const std::vector<int> fold_of = AssignFolds(scenes, folds, absl::GetFlag(FLAGS_cv_by_scene));
    std::vector<Tokens> extra_tokens;
    std::vector<int> extra_scenes;  // -1 each unless scene-split: then their scenes.
    const bool by_scene = absl::GetFlag(FLAGS_cv_by_scene);
    for (const auto& e : extra) {
      extra_tokens.push_back(e.tokens);
      extra_scenes.push_back(by_scene ? e.scene : -1);
    }
    for (int f = 0; f < folds; ++f) {
      std::vector<language::LabelledPhrase> train;
      std::vector<Tokens> test_tokens, train_tokens;
      std::vector<int> test_scenes;
      std::vector<size_t> test;
      for (size_t i = 0; i < items.size(); ++i) {
        if (fold_of[i] == f) {
          test.push_back(i);
          test_tokens.push_back(items[i].tokens);
          test_scenes.push_back(items[i].scene);
        } else {
          train.push_back(items[i]);
          train_tokens.push_back(items[i].tokens);
        }
      }
      const ExtraSelection chosen =
          SelectExtra(extra_tokens, extra_scenes, test_tokens, test_scenes, train_tokens);
      for (size_t e : chosen.keep) train.push_back(extra[e]);
      std::cerr << "ttr-eval labels: fold " << f << ": " << test.size() << " test items, "
                << train.size() << " training items";
      if (!extra.empty()) {
        std::cerr << " (" << chosen.keep.size() << " from " << extra_path << "; left out "
                  << chosen.in_test << " in the test fold, " << chosen.in_test_scene
                  << " of its scenes, " << chosen.in_train << " already training)";
      }
      std::cerr << "\n";
      auto m_plain = language::TrainClassModel(**plain, train, options);
      if (!m_plain.ok()) {
        std::cerr << "ttr-eval labels: training failed: " << m_plain.status() << "\n";
        return 1;
      }
      for (size_t i : test) errors[i] = Count(&crf, *m_plain, **plain, info[i], items[i]);
      if (!have_parse_model) continue;
      auto m_parse = language::TrainClassModel(**parsed, train, options);
      if (!m_parse.ok()) {
        std::cerr << "ttr-eval labels: training failed: " << m_parse.status() << "\n";
        return 1;
      }
      for (size_t i : test) Count(&crf_parse, *m_parse, **parsed, info[i], items[i]);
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
      errors[i] = Count(&crf, *m_plain, **plain, info[i], items[i]);
      if (have_parse_model) Count(&crf_parse, *m_parse, **parsed, info[i], items[i]);
    }
  }
  if (absl::GetFlag(FLAGS_labels_errors)) {
    crf.PrintConfusion(std::cerr, "crf confusion");
    int wrong = 0;
    for (size_t i = 0; i < items.size(); ++i) {
      if (errors[i].empty()) continue;
      ++wrong;
      std::cerr << "error " << i + 1 << " scene " << items[i].scene << ": " << errors[i] << "\n";
    }
    std::cerr << wrong << " of " << items.size() << " items have a crf error\n";
  }
  std::vector<SystemReport> systems = {ReportFrom("crf", crf)};
  if (have_parse_model) systems.push_back(ReportFrom("crf+parse", crf_parse));
  systems.push_back(ReportFrom("grammar", grammar));
  std::string title = data;
  if (folds > 1) {
    title += " (" + std::to_string(folds) + "-fold cv" +
             (absl::GetFlag(FLAGS_cv_by_scene) ? " by scene" : "") +
             (absl::GetFlag(FLAGS_cv_train_extra).empty()
                  ? ""
                  : ", training also on " + absl::GetFlag(FLAGS_cv_train_extra)) +
             ")";
  }
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json j = ToJson("labels", data, static_cast<int>(items.size()), systems);
    if (folds > 1) {
      j["cv_folds"] = folds;
      j["cv_by_scene"] = absl::GetFlag(FLAGS_cv_by_scene);
      j["cv_train_extra"] = absl::GetFlag(FLAGS_cv_train_extra);
    }
    j["skipped_lines"] = skipped;
    std::cout << j.dump() << "\n";
  } else {
    PrintTable(std::cout, "labels", title, static_cast<int>(items.size()), systems);
  }
  return 0;
}

const bool kLabelsRegistered = RegisterTask("labels", &RunLabels);

}  // namespace
}  // namespace eval
