// ttr-eval answers --data F [--answers_split test|dev|all] [--answers_id_prefix P]
//   [--answers_errors] [--json]
// Answer interpretation on the DESIGN.md answers format. For every item the
// dialogue library renders the question for the item's state (so the options
// and their order are what a person would have heard), then reads the answer.
// Systems side by side:
//   ttr           the dialogue service's own reading of the raw text;
//   ttr-no-typos  the same with typo correction off (ablation);
//   ttr+language  the answer also annotated by the language library (as the
//                 session does through LanguageService.Annotate); shown when
//                 the models under --models load.
// Reports act accuracy, per-act P/R/F1 and choice_accuracy: over the items with
// a gold "choice", the share whose predicted choice equals it.
#include <iostream>
#include <memory>

#include "absl/flags/flag.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "services/language/analyzer.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/jsonl.h"
#include "tools/eval/metrics.h"

ABSL_FLAG(std::string, answers_split, "test",
          "answers: keep only items whose \"split\" is this (\"all\" = every item)");
ABSL_FLAG(std::string, answers_id_prefix, "",
          "answers: keep only items whose id starts with this (\"h-\" = the hand-written ones)");
ABSL_FLAG(bool, answers_errors, false,
          "answers: print each item the ttr system gets wrong (gold, predicted, answer)");

namespace eval {
namespace {

struct AnswerItem {
  std::string id;
  dialogue::InterpretInput input;
  std::string gold_act;
  int gold_choice = -1;  // -1 when the item gives none.
};

absl::Status ParseItem(const nlohmann::json& j, AnswerItem* item) {
  if (!j.is_object()) return absl::InvalidArgumentError("item is not a JSON object");
  for (const char* key : {"state", "answer", "act"}) {
    if (!j.contains(key) || !j[key].is_string()) {
      return absl::InvalidArgumentError(std::string("missing string field \"") + key + "\"");
    }
  }
  item->id = j.value("id", "");
  dialogue::State state;
  if (!dialogue::ParseState(j["state"].get<std::string>(), &state)) {
    return absl::InvalidArgumentError("state: unknown \"" + j["state"].get<std::string>() + "\"");
  }
  dialogue::Act act;
  item->gold_act = j["act"].get<std::string>();
  if (!dialogue::ParseAct(item->gold_act, &act)) {
    return absl::InvalidArgumentError("act: unknown \"" + item->gold_act + "\"");
  }
  std::vector<dialogue::Candidate> candidates;
  if (j.contains("candidates")) {
    if (!j["candidates"].is_array()) return absl::InvalidArgumentError("candidates: not a list");
    for (const auto& c : j["candidates"]) {
      dialogue::Candidate cand;
      cand.caption = c.value("caption", "");
      const auto& b = c.value("box", nlohmann::json::array());
      if (!b.is_array() || b.size() != 4) {
        return absl::InvalidArgumentError("candidates[].box: must be [x, y, w, h]");
      }
      cand.box = {b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>()};
      candidates.push_back(cand);
    }
  }
  if (j.contains("choice")) {
    if (!j["choice"].is_number_integer()) return absl::InvalidArgumentError("choice: not an int");
    item->gold_choice = j["choice"].get<int>();
    if (item->gold_choice < 0 || item->gold_choice >= static_cast<int>(candidates.size())) {
      return absl::InvalidArgumentError("choice: outside the candidates");
    }
  }
  dialogue::AskInput ask;
  ask.state = state;
  ask.argument.text = j.value("argument", "");
  ask.candidates = candidates;
  int width = 0;
  if (j.contains("image") && j["image"].is_object()) width = j["image"].value("width", 0);
  ask.image_width = width;
  absl::StatusOr<dialogue::AskResult> asked = dialogue::Ask(ask, dialogue::AskOptions());
  if (!asked.ok()) return asked.status();
  item->input.answer = j["answer"].get<std::string>();
  if (asked->question.has_value()) item->input.question = *asked->question;
  item->input.candidates = candidates;
  item->input.argument = ask.argument;
  item->input.image_width = width;
  return absl::OkStatus();
}

int RunAnswers() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval answers: --data is required\n";
    return 2;
  }
  const std::string split = absl::GetFlag(FLAGS_answers_split);
  const std::string prefix = absl::GetFlag(FLAGS_answers_id_prefix);
  std::vector<AnswerItem> items;
  auto stats = ReadJsonLines(data, [&](int, const nlohmann::json& j) -> absl::Status {
    if (split != "all" && j.is_object() && j.value("split", "") != split) return absl::OkStatus();
    if (!prefix.empty() && j.is_object() && j.value("id", "").rfind(prefix, 0) != 0) {
      return absl::OkStatus();
    }
    AnswerItem item;
    absl::Status s = ParseItem(j, &item);
    if (s.ok()) items.push_back(std::move(item));
    return s;
  });
  if (!stats.ok()) {
    std::cerr << "ttr-eval answers: " << stats.status() << "\n";
    return 1;
  }
  language::AnalyzerOptions aopt;
  aopt.models_dir = absl::GetFlag(FLAGS_models);
  auto analyzer = language::Analyzer::Load(aopt);
  if (!analyzer.ok()) {
    std::cerr << "ttr-eval answers: ttr+language skipped: " << analyzer.status() << "\n";
  }
  const std::vector<std::string> acts = {"affirm", "deny", "select", "any",
                                         "rephrase", "abort", "unclear"};
  struct System {
    std::string name;
    dialogue::InterpretOptions options;
    bool annotate;
  };
  std::vector<System> systems = {{"ttr", {}, false}, {"ttr-no-typos", {}, false}};
  systems[1].options.correct_typos = false;
  if (analyzer.ok()) systems.push_back({"ttr+language", {}, true});
  std::vector<SystemReport> reports;
  for (const System& sys : systems) {
    ConfusionCounter counter(acts);
    int choice_items = 0, choice_correct = 0;
    for (const AnswerItem& item : items) {
      dialogue::InterpretInput in = item.input;
      if (sys.annotate) {
        auto annotated = (*analyzer)->Annotate(in.answer, /*with_vectors=*/false);
        if (annotated.ok()) in.annotated = *annotated;
        auto arg = (*analyzer)->Annotate(in.argument.text, /*with_vectors=*/false);
        if (arg.ok()) in.argument = *arg;
      }
      dialogue::Interpretation r = dialogue::Interpret(in, sys.options);
      const std::string predicted = dialogue::ActName(r.act);
      counter.Add(item.gold_act, predicted);
      if (item.gold_choice >= 0) {
        ++choice_items;
        choice_correct += r.choice == item.gold_choice;
      }
      if (sys.name == "ttr" && absl::GetFlag(FLAGS_answers_errors) &&
          (predicted != item.gold_act || (item.gold_choice >= 0 && r.choice != item.gold_choice))) {
        std::cerr << item.id << " [" << dialogue::StateName(item.input.question.state) << "] gold "
                  << item.gold_act << "/" << item.gold_choice << " got " << predicted << "/"
                  << r.choice << " \"" << item.input.answer << "\" -> \"" << r.new_description
                  << "\"\n";
      }
    }
    SystemReport report = ReportFrom(sys.name, counter);
    report.extra["choice_accuracy"] =
        choice_items == 0 ? 0.0 : static_cast<double>(choice_correct) / choice_items;
    report.extra["choice_items"] = choice_items;
    reports.push_back(report);
  }
  const std::string label =
      data + " (split " + split + (prefix.empty() ? "" : ", ids " + prefix + "*") + ")";
  const int n = static_cast<int>(items.size());
  if (absl::GetFlag(FLAGS_json)) {
    std::cout << ToJson("answers", label, n, reports).dump(2) << "\n";
  } else {
    PrintTable(std::cout, "answers", label, n, reports);
  }
  return 0;
}

const bool kRegistered = RegisterTask("answers", &RunAnswers);

}  // namespace
}  // namespace eval
