// ttr-eval instructions --data F [--cv K] [--json]: task type and argument
// spans. "accuracy" is the task-type accuracy, "span_f1" the exact-span micro
// F1 of the arguments (role, first and last token must all match) and
// per_class is keyed by role. "clause_accuracy" is the per-clause argument
// accuracy over the items with 2+ clauses (kClauseDefinition, tools/eval/clauses.h). Systems as in `labels`: "crf", "crf+parse" and
// the link-grammar "grammar" baseline; --cv K trains in-process (item i in fold
// i % K), otherwise the models in --models are evaluated.
#include <iostream>
#include <map>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "common/jsonl_reader.h"
#include "services/language/corpus.h"
#include "tools/eval/clauses.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/language_eval.h"
#include "tools/eval/metrics.h"
#include "tools/language/grammar_baseline.h"

ABSL_DECLARE_FLAG(int, cv);  // Defined in eval_labels.cc.

namespace eval {
namespace {

constexpr char kClauseDefinition[] =
    "clause_accuracy: items with 2+ clauses, split at words outside the gold spans: \"then\" "
    "(\", then\", \"and then\"), \"after that/this\", \"afterwards\", or \"and\"/\",\" "
    "before an imperative verb; a clause is right when the predicted argument spans starting "
    "in it equal its gold spans exactly (role, first and last token; none = none). "
    "clause_accuracy_with_args: the same over the clauses with at least one gold span.";

std::vector<ArgSpan> ToArgSpans(const std::vector<language::Span>& spans) {
  std::vector<ArgSpan> out;
  for (const language::Span& s : spans) out.push_back({s.role, s.begin, s.end});
  return out;
}

struct SpanCounts {
  std::map<std::string, int> tp, fp, fn;
  int tasks = 0, tasks_correct = 0;
  int multi_clause_items = 0;
  ClauseScore clauses;
  ConfusionCounter task_counter{language::TaskTypes()};

  void Add(const language::LabelledInstruction& gold, const std::string& task,
           const std::vector<std::string>& tags) {
    ++tasks;
    if (task == gold.task) ++tasks_correct;
    task_counter.Add(gold.task, task.empty() ? "none" : task);
    const std::vector<language::Span> g = language::SpansFromTags(gold.tags);
    const std::vector<language::Span> p = language::SpansFromTags(tags);
    for (const auto& s : p) {
      bool hit = false;
      for (const auto& x : g) hit = hit || x == s;
      ++(hit ? tp : fp)[s.role];
    }
    for (const auto& s : g) {
      bool hit = false;
      for (const auto& x : p) hit = hit || x == s;
      if (!hit) ++fn[s.role];
    }
    const std::vector<TokenRange> parts = SplitClauses(Lowercase(gold.tokens), gold.tags);
    if (parts.size() >= 2) {
      ++multi_clause_items;
      const ClauseScore c = ScoreClauses(parts, ToArgSpans(g), ToArgSpans(p));
      clauses.clauses += c.clauses;
      clauses.correct += c.correct;
      clauses.clauses_with_args += c.clauses_with_args;
      clauses.correct_with_args += c.correct_with_args;
    }
  }

  SystemReport Report(const std::string& name) const {
    SystemReport r;
    r.name = name;
    int TP = 0, FP = 0, FN = 0, classes = 0;
    double f1_sum = 0;
    auto get = [](const std::map<std::string, int>& m, const std::string& k) {
      auto it = m.find(k);
      return it == m.end() ? 0 : it->second;
    };
    for (const std::string& role : language::Roles()) {
      const int t = get(tp, role), f = get(fp, role), n = get(fn, role);
      TP += t;
      FP += f;
      FN += n;
      if (t + f + n == 0) continue;
      ClassMetrics m;
      m.precision = t + f ? static_cast<double>(t) / (t + f) : 0;
      m.recall = t + n ? static_cast<double>(t) / (t + n) : 0;
      m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0;
      m.support = t + n;
      r.per_class[role] = m;
      f1_sum += m.f1;
      ++classes;
    }
    r.macro_f1 = classes ? f1_sum / classes : 0;
    r.accuracy = tasks ? static_cast<double>(tasks_correct) / tasks : 0;
    const double p = TP + FP ? static_cast<double>(TP) / (TP + FP) : 0;
    const double rc = TP + FN ? static_cast<double>(TP) / (TP + FN) : 0;
    r.extra["span_f1"] = p + rc > 0 ? 2 * p * rc / (p + rc) : 0;
    r.extra["task_macro_f1"] = task_counter.MacroF1();
    r.extra["multi_clause_items"] = multi_clause_items;
    r.extra["clauses"] = clauses.clauses;
    r.extra["clause_accuracy"] =
        clauses.clauses ? static_cast<double>(clauses.correct) / clauses.clauses : 0;
    r.extra["clauses_with_args"] = clauses.clauses_with_args;
    r.extra["clause_accuracy_with_args"] =
        clauses.clauses_with_args
            ? static_cast<double>(clauses.correct_with_args) / clauses.clauses_with_args
            : 0;
    return r;
  }
};

int RunInstructions() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval instructions: --data is required\n";
    return 2;
  }
  int skipped = 0;
  absl::StatusOr<std::vector<language::LabelledInstruction>> read =
      common::ReadJsonlItems(data, &language::InstructionFromJson, &std::cerr, &skipped);
  if (!read.ok()) {
    std::cerr << "ttr-eval instructions: " << read.status() << "\n";
    return 1;
  }
  const std::vector<language::LabelledInstruction>& items = *read;
  absl::StatusOr<Extractors> extractors = OpenExtractors();
  if (!extractors.ok()) {
    std::cerr << "ttr-eval instructions: " << extractors.status() << "\n";
    return 1;
  }
  std::unique_ptr<language::FeatureExtractor>* plain = &extractors->plain;
  std::unique_ptr<language::FeatureExtractor>* parsed = &extractors->parsed;
  std::vector<std::vector<language::TokenInfo>> info;
  for (const auto& item : items) info.push_back((*parsed)->Analyze(Lowercase(item.tokens)));
  SpanCounts crf, crf_parse, grammar;
  for (size_t i = 0; i < items.size(); ++i) {
    const language::GrammarInstruction g = language::GrammarParse(info[i]);
    grammar.Add(items[i], g.task, g.tags);
  }
  auto count = [&](SpanCounts* c, const language::FeatureExtractor& fx,
                   const language::CrfModel& task, const language::CrfModel& args, size_t i) {
    const language::InstructionPrediction p = language::PredictInstruction(fx, task, args, info[i]);
    c->Add(items[i], p.task, p.tags);
  };
  bool have_parse = false;
  const int folds = absl::GetFlag(FLAGS_cv);
  if (folds > 1) {
    have_parse = true;
    for (int f = 0; f < folds; ++f) {
      std::vector<language::LabelledInstruction> train;
      for (size_t i = 0; i < items.size(); ++i) {
        if (static_cast<int>(i % folds) != f) train.push_back(items[i]);
      }
      auto t_plain = language::TrainTaskModel(**plain, train);
      auto a_plain = language::TrainArgModel(**plain, train);
      auto t_parse = language::TrainTaskModel(**parsed, train);
      auto a_parse = language::TrainArgModel(**parsed, train);
      if (!t_plain.ok() || !a_plain.ok() || !t_parse.ok() || !a_parse.ok()) {
        std::cerr << "ttr-eval instructions: training failed\n";
        return 1;
      }
      for (size_t i = f; i < items.size(); i += folds) {
        count(&crf, **plain, *t_plain, *a_plain, i);
        count(&crf_parse, **parsed, *t_parse, *a_parse, i);
      }
    }
  } else {
    const std::string dir = absl::GetFlag(FLAGS_models);
    auto t_plain = language::CrfModel::Load(dir + "/task.crf");
    auto a_plain = language::CrfModel::Load(dir + "/args.crf");
    if (!t_plain.ok() || !a_plain.ok()) {
      std::cerr << "ttr-eval instructions: " << (t_plain.ok() ? a_plain.status() : t_plain.status())
                << "\n";
      return 1;
    }
    auto t_parse = language::CrfModel::Load(dir + "/task-lg.crf");
    auto a_parse = language::CrfModel::Load(dir + "/args-lg.crf");
    have_parse = t_parse.ok() && a_parse.ok();
    for (size_t i = 0; i < items.size(); ++i) {
      count(&crf, **plain, *t_plain, *a_plain, i);
      if (have_parse) count(&crf_parse, **parsed, *t_parse, *a_parse, i);
    }
  }
  std::vector<SystemReport> systems = {crf.Report("crf")};
  if (have_parse) systems.push_back(crf_parse.Report("crf+parse"));
  systems.push_back(grammar.Report("grammar"));
  const std::string title = folds > 1 ? data + " (" + std::to_string(folds) + "-fold cv)" : data;
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json j = ToJson("instructions", data, static_cast<int>(items.size()), systems);
    if (folds > 1) j["cv_folds"] = folds;
    j["skipped_lines"] = skipped;
    j["clause_definition"] = kClauseDefinition;
    std::cout << j.dump() << "\n";
  } else {
    PrintTable(std::cout, "instructions", title, static_cast<int>(items.size()), systems);
    std::cout << kClauseDefinition << "\n";
    crf.task_counter.PrintConfusion(std::cout, "task type, crf (rows gold, columns predicted)");
  }
  return 0;
}

const bool kInstructionsRegistered = RegisterTask("instructions", &RunInstructions);

}  // namespace
}  // namespace eval
