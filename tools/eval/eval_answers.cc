// ttr-eval answers --data F [--split test|dev|all] [--answers_id_prefix P]
//   [--answers_errors [--answers_errors_system ttr-raw]] [--json]
// Answer interpretation on the DESIGN.md answers format. For every item the
// dialogue library renders the question for the item's state (so the options
// and their order are what a person would have heard), then reads the answer.
// Systems side by side:
//   ttr           the deployed path (the default measure): the argument is
//                 annotated as language's ParseInstruction(describe_arguments)
//                 does (ArgumentDescription, then Annotate), Ask and Interpret
//                 get that annotation as the session passes it, and the answer
//                 is annotated as the session's LanguageService.Annotate call
//                 does (no vectors) and passed as annotated_answer;
//   ttr-raw       the dialogue library on the raw text alone (no annotation);
//   ttr-no-typos  the deployed path with typo correction off (ablation).
// Candidates are the items' captions and boxes in both paths (the session's
// come from grounding with heads and attributes; dialogue reads them from the
// caption when empty). The scene regions are the candidates plus an item's
// optional "regions" or "scene_objects" (other objects in view, landmarks).
// Soft matching gets the language models' word vectors, as ttr-stack hands them to dialogue. The
// deployed path needs the models under --models.
// Reports act accuracy, per-act P/R/F1 and choice_accuracy: over the items with
// a gold "choice", the share whose predicted choice equals it. --split keeps
// the items whose "split" is S ("all" = every item; --answers_split is the
// older spelling, used when --split is empty; default "test").
#include <iostream>
#include <memory>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "common/json_fields.h"
#include "common/jsonl_reader.h"
#include "common/region_json.h"
#include "common/status_macros.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "services/grounding/matching.h"
#include "services/grounding/wordnet_lexicon.h"
#include "services/language/analyzer.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/eval/metrics.h"

ABSL_FLAG(std::string, answers_split, "test",
          "answers: keep only items whose \"split\" is this (\"all\" = every item); --split wins");
ABSL_FLAG(std::string, answers_id_prefix, "",
          "answers: keep only items whose id starts with this (\"h-\" = the hand-written ones)");
ABSL_FLAG(std::string, answers_errors_system, "ttr",
          "with --answers_errors, the system whose errors are listed (ttr, ttr-raw, ttr-no-typos)");
ABSL_FLAG(bool, answers_errors, false,
          "answers: print each item the ttr system gets wrong (gold, predicted, answer)");

namespace eval {
namespace {

struct AnswerItem {
  std::string id;
  std::string split;
  dialogue::State state = dialogue::State::kUnspecified;
  std::string argument;
  std::vector<dialogue::Candidate> candidates;
  int image_width = 0;
  std::string answer;
  std::string gold_act;
  int gold_choice = -1;  // -1 when the item gives none.
  std::vector<dialogue::Region> regions;  // "regions": other objects in the scene, optional.
};

// One line as an item; "<field>: <why>" when a field is missing, mistyped or unknown.
absl::StatusOr<AnswerItem> ParseItem(const nlohmann::json& j) {
  AnswerItem item;
  TTR_ASSIGN_OR_RETURN(item.id, common::OptionalString(j, "id"));
  TTR_ASSIGN_OR_RETURN(item.split, common::OptionalString(j, "split"));
  TTR_ASSIGN_OR_RETURN(const std::string state, common::RequiredString(j, "state"));
  if (!dialogue::ParseState(state, &item.state)) {
    return common::FieldError("state", absl::StrCat("unknown \"", state, "\""));
  }
  TTR_ASSIGN_OR_RETURN(item.answer, common::RequiredString(j, "answer"));
  TTR_ASSIGN_OR_RETURN(item.gold_act, common::RequiredString(j, "act"));
  dialogue::Act act;
  if (!dialogue::ParseAct(item.gold_act, &act)) {
    return common::FieldError("act", absl::StrCat("unknown \"", item.gold_act, "\""));
  }
  TTR_ASSIGN_OR_RETURN(item.argument, common::OptionalString(j, "argument"));
  TTR_RETURN_IF_ERROR(common::OptionalString(j, "question").status());
  if (j.contains("candidates")) {
    TTR_ASSIGN_OR_RETURN(std::vector<common::JsonRegion> regions,
                         common::RegionListFromJson(j["candidates"], "candidates"));
    for (const common::JsonRegion& r : regions) {
      dialogue::Candidate c;
      c.caption = r.caption;
      c.box = {r.box.x, r.box.y, r.box.w, r.box.h};
      item.candidates.push_back(std::move(c));
    }
  }
  // Optional: the scene's other regions (a window, a shelf), landmarks as the
  // session would send them beside the candidates; "scene_objects" (dev7's
  // name for the same list) is read alike.
  for (const char* field : {"regions", "scene_objects"}) {
    if (!j.contains(field)) continue;
    TTR_ASSIGN_OR_RETURN(std::vector<common::JsonRegion> regions,
                         common::RegionListFromJson(j[field], field));
    for (const common::JsonRegion& r : regions) {
      item.regions.push_back({{r.box.x, r.box.y, r.box.w, r.box.h}, r.caption});
    }
  }
  TTR_ASSIGN_OR_RETURN(item.gold_choice, common::OptionalInt(j, "choice", -1));
  if (j.contains("choice") &&
      (item.gold_choice < 0 || item.gold_choice >= static_cast<int>(item.candidates.size()))) {
    return common::FieldError("choice", absl::StrCat(item.gold_choice, " is outside the ",
                                                     item.candidates.size(), " candidates"));
  }
  TTR_ASSIGN_OR_RETURN(const common::JsonImageSize image, common::ImageSizeField(j));
  item.image_width = image.width;
  return item;
}

// matches_argument of each candidate as grounding would set it: its caption's
// object names the argument's object (grounding::NamesObject).
void MarkArgumentMatches(const language::Analyzer& analyzer, const grounding::Lexicon& lexicon,
                         AnswerItem* item) {
  if (item->argument.empty()) return;
  auto argument = analyzer.Annotate(language::ArgumentDescription(item->argument), false);
  if (!argument.ok()) return;
  const grounding::ObjectTerm wanted = grounding::ObjectOf(*argument);
  if (wanted.empty()) return;
  for (dialogue::Candidate& c : item->candidates) {
    auto caption = analyzer.Annotate(c.caption, false);
    if (caption.ok()) c.matches_argument = grounding::NamesObject(wanted, grounding::ObjectOf(*caption), lexicon);
  }
}

// What Interpret gets for `item`: with `analyzer` the deployed path's
// annotations, without it the raw text. Fails when Ask fails.
absl::StatusOr<dialogue::InterpretInput> BuildInput(const AnswerItem& item,
                                                    const language::Analyzer* analyzer) {
  dialogue::AskInput ask;
  ask.state = item.state;
  ask.argument.text = item.argument;
  if (analyzer != nullptr && !item.argument.empty()) {
    // language.ParseInstruction(describe_arguments) -> grounding -> session: the
    // description annotated with vectors; the session clears them before Ask/Interpret.
    auto annotated = analyzer->Annotate(language::ArgumentDescription(item.argument),
                                        /*with_vectors=*/true);
    if (annotated.ok()) {
      ask.argument = *std::move(annotated);
      for (std::vector<float>& v : ask.argument.class_vectors) v.clear();
    }
  }
  ask.candidates = item.candidates;
  ask.image_width = item.image_width;
  // What the robot sees is the item's candidates: they are the scene's regions too
  // (landmarks for "the one by the laptop"), as the session sends them.
  for (const dialogue::Candidate& c : item.candidates) ask.scene_regions.push_back({c.box, c.caption});
  for (const dialogue::Region& r : item.regions) ask.scene_regions.push_back(r);
  TTR_ASSIGN_OR_RETURN(dialogue::AskResult asked, dialogue::Ask(ask, dialogue::AskOptions()));
  dialogue::InterpretInput in;
  in.answer = item.answer;
  if (asked.question.has_value()) in.question = *asked.question;
  in.candidates = item.candidates;
  in.argument = ask.argument;
  in.image_width = item.image_width;
  in.scene_regions = ask.scene_regions;
  if (analyzer != nullptr) {
    // The session's LanguageService.Annotate call (with_vectors unset = false).
    auto annotated = analyzer->Annotate(item.answer, /*with_vectors=*/false);
    if (annotated.ok()) in.annotated = *std::move(annotated);
  }
  return in;
}

// One reader measured side by side.
struct System {
  std::string name;
  dialogue::InterpretOptions options;
  const language::Analyzer* analyzer;  // Null = raw text.
};

// ttr (deployed path), ttr-raw and ttr-no-typos; soft matching reads the
// language models' word vectors, as ttr-stack hands them to dialogue.
std::vector<System> Systems(const language::Analyzer& analyzer) {
  std::vector<System> systems = {
      {"ttr", {}, &analyzer}, {"ttr-raw", {}, nullptr}, {"ttr-no-typos", {}, &analyzer}};
  systems[2].options.correct_typos = false;
  if (analyzer.has_embeddings()) {
    for (System& sys : systems) sys.options.similarity = &analyzer.embeddings();
  }
  return systems;
}

// --split, else the older --answers_split.
std::string SplitFlag() {
  return absl::GetFlag(FLAGS_split).empty() ? absl::GetFlag(FLAGS_answers_split)
                                            : absl::GetFlag(FLAGS_split);
}

// The items of --data in --split with --answers_id_prefix; false (reported)
// when unreadable. *skipped counts the bad lines reported and skipped.
bool LoadItems(const std::string& data, std::vector<AnswerItem>* items, int* skipped) {
  const std::string split = SplitFlag();
  const std::string prefix = absl::GetFlag(FLAGS_answers_id_prefix);
  absl::StatusOr<std::vector<AnswerItem>> all =
      common::ReadJsonlItems(data, &ParseItem, &std::cerr, skipped);
  if (!all.ok()) {
    std::cerr << "ttr-eval answers: " << all.status() << "\n";
    return false;
  }
  for (AnswerItem& item : *all) {
    if (split != "all" && item.split != split) continue;
    if (!prefix.empty() && item.id.rfind(prefix, 0) != 0) continue;
    items->push_back(std::move(item));
  }
  return true;
}

int RunAnswers() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval answers: --data is required\n";
    return 2;
  }
  const std::string split = SplitFlag();
  const std::string prefix = absl::GetFlag(FLAGS_answers_id_prefix);
  int skipped = 0;
  std::vector<AnswerItem> items;
  if (!LoadItems(data, &items, &skipped)) return 1;
  language::AnalyzerOptions aopt;
  aopt.models_dir = absl::GetFlag(FLAGS_models);
  auto analyzer = language::Analyzer::Load(aopt);
  if (!analyzer.ok()) {
    std::cerr << "ttr-eval answers: the deployed path needs the language models: "
              << analyzer.status() << "\n";
    return 1;
  }
  {
    // The session sends Ask and Interpret every candidate with grounding's
    // matches_argument flag (the laptop beside two mugs is a landmark, not a mug):
    // set it the way grounding does, from the annotated captions.
    grounding::WordNetLexicon lexicon(&(*analyzer)->wordnet());
    for (AnswerItem& item : items) MarkArgumentMatches(**analyzer, lexicon, &item);
  }
  const std::vector<std::string> acts = {"affirm", "deny", "select", "any",
                                         "rephrase", "abort", "unclear"};
  const std::vector<System> systems = Systems(**analyzer);
  std::vector<SystemReport> reports;
  int ask_failures = 0;
  for (const System& sys : systems) {
    ConfusionCounter counter(acts);
    int choice_items = 0, choice_correct = 0;
    for (const AnswerItem& item : items) {
      absl::StatusOr<dialogue::InterpretInput> in = BuildInput(item, sys.analyzer);
      dialogue::Interpretation r;  // Act::kUnclear when the question cannot be asked.
      if (in.ok()) {
        r = dialogue::Interpret(*in, sys.options);
      } else if (sys.name == "ttr") {
        ++ask_failures;
        std::cerr << data << ": item " << item.id << ": Ask failed: " << in.status() << "\n";
      }
      const std::string predicted = dialogue::ActName(r.act);
      counter.Add(item.gold_act, predicted);
      if (item.gold_choice >= 0) {
        ++choice_items;
        choice_correct += r.choice == item.gold_choice;
      }
      if (sys.name == absl::GetFlag(FLAGS_answers_errors_system) &&
          absl::GetFlag(FLAGS_answers_errors) &&
          (predicted != item.gold_act || (item.gold_choice >= 0 && r.choice != item.gold_choice))) {
        std::cerr << item.id << " [" << dialogue::StateName(item.state) << "] gold "
                  << item.gold_act << "/" << item.gold_choice << " got " << predicted << "/"
                  << r.choice << " \"" << item.answer << "\" -> \"" << r.new_description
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
    nlohmann::json j = ToJson("answers", label, n, reports);
    j["skipped_lines"] = skipped;
    j["ask_failures"] = ask_failures;
    std::cout << j.dump(2) << "\n";
  } else {
    PrintTable(std::cout, "answers", label, n, reports);
    std::cout << "lines skipped (reported on stderr): " << skipped << "\n";
  }
  return 0;
}

const bool kAnswersRegistered = RegisterTask("answers", &RunAnswers);

}  // namespace
}  // namespace eval
