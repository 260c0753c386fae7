// ttr-eval questions --data F [--split S] [--no_hints] [--questions_check]:
// the question the deployed path would ask for every item of an ambiguity
// dataset (issue 11). Each item is grounded with the ttr variant, the result
// goes through the same proto conversions the session uses into the dialogue
// library's Ask, and the text is printed with the gold and predicted states.
// With --questions_check the text properties a person expects are checked
// (QuestionTextProblems) and the run exits 1 when any question has one.
#include <iostream>
#include <set>

#include "absl/flags/flag.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/phrase_proto.h"
#include "lexicon/lexicon.h"
#include "lexicon/tokenizer.h"
#include "services/dialogue/proto_convert.h"
#include "services/dialogue/question.h"
#include "services/grounding/params.h"
#include "services/grounding/proto_convert.h"
#include "services/grounding/wordnet_lexicon.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"
#include "tools/grounding/ambiguity_data.h"

ABSL_FLAG(bool, questions_check, false,
          "questions: check the text properties and exit 1 when a question breaks one");
ABSL_FLAG(std::string, questions_grounding_params, "data/params/grounding.json",
          "questions: tuned grounding parameters");

namespace eval {
namespace {

const char* const kNumberWords[] = {"2", "3", "4", "5", "6", "7", "8", "9", "10", "two", "three",
                                    "four", "five", "six", "seven", "eight", "nine", "ten"};

bool IsNumber(const std::string& w) {
  for (const char* n : kNumberWords) {
    if (w == n) return true;
  }
  return false;
}

// What a careful reader would flag in a question: a word twice in a row, "1
// others" or "one others", a number above one before a singular noun, an empty
// slot ("if it's ."), or one option naming two colour sets ("white red and
// white chair").
std::vector<std::string> QuestionTextProblems(const std::string& text,
                                              const std::vector<std::string>& options) {
  std::vector<std::string> problems;
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  const std::vector<std::string> words = lexicon::Tokenize(text);
  for (size_t i = 1; i < words.size(); ++i) {
    const bool punct = words[i].size() == 1 && !absl::ascii_isalnum(words[i][0]);
    if (!punct && words[i] == words[i - 1]) problems.push_back("repeated word '" + words[i] + "'");
    // An empty slot: "I can't tell if it's ." or "the ?" (a possessive, "whether it's
    // grandma's.", is not one: "'s" is "is" only after it/that/there/what).
    const bool is_clitic = words[i - 1] == "'s" && i >= 2 &&
                           (words[i - 2] == "it" || words[i - 2] == "that" ||
                            words[i - 2] == "there" || words[i - 2] == "what");
    if (punct && (is_clitic || words[i - 1] == "the" || words[i - 1] == "a" ||
                  words[i - 1] == "an" || words[i - 1] == "of" || words[i - 1] == "with")) {
      problems.push_back("empty slot before '" + words[i] + "'");
    }
    if ((words[i - 1] == "1" || words[i - 1] == "one") && words[i] == "others") {
      problems.push_back("'" + words[i - 1] + " others'");
    }
    // "2 red cup": a count above one before a noun phrase whose last word (its
    // head: "2 palm trees") is singular.
    if (IsNumber(words[i - 1])) {
      size_t j = i;
      while (j < words.size() && !lex.IsFunctionWord(words[j]) && !lex.IsSpatialWord(words[j]) &&
             absl::ascii_isalnum(words[j][0])) {
        ++j;
      }
      const std::string& head = words[j - 1];
      if (j > i && lex.KindOf(head) == common::AttributeKind::kUnspecified &&
          lex.Plural(head) != head && lex.Singular(head) == head && head.size() > 2) {
        problems.push_back("number agreement '" + words[i - 1] + " ... " + head + "'");
      }
    }
  }
  for (const std::string& option : options) {
    int colour_sets = 0;
    bool in_set = false;
    for (const std::string& w : lexicon::Tokenize(option)) {
      const bool colour = lex.KindOf(w) == common::AttributeKind::kColour;
      const bool joins = w == "and" || w == "-";
      if (colour && !in_set) ++colour_sets;
      in_set = colour || (in_set && joins);
    }
    if (colour_sets > 1) problems.push_back("two colour sets in option '" + option + "'");
  }
  return problems;
}

ttr::v1::AskRequest AskRequestFor(const grounding_tools::AmbiguityItem& item,
                                  const grounding::GroundResult& r) {
  ttr::v1::GroundResponse grounded;
  grounding::ToProto(r, &grounded);
  ttr::v1::AskRequest ask;
  ask.set_state(grounded.state());
  common::ToProto(item.annotated_argument, ask.mutable_argument());
  *ask.mutable_candidates() = grounded.candidates();
  ask.set_seed(std::hash<std::string>()(item.id));
  for (const grounding::Region& region : item.regions) {
    ttr::v1::Region* out = ask.add_scene_regions();
    grounding::ToProto(region.box, out->mutable_box());
    out->set_caption(region.caption.text);
    out->set_score(region.score);
  }
  return ask;
}

int RunQuestions() {
  const std::string data = absl::GetFlag(FLAGS_data);
  if (data.empty()) {
    std::cerr << "ttr-eval questions: --data is required\n";
    return 2;
  }
  auto params = grounding::LoadParams(absl::GetFlag(FLAGS_questions_grounding_params));
  language::AnalyzerOptions aopt;
  aopt.models_dir = absl::GetFlag(FLAGS_models);
  auto analyzer = language::Analyzer::Load(aopt);
  if (!params.ok() || !analyzer.ok()) {
    std::cerr << "ttr-eval questions: " << (params.ok() ? analyzer.status() : params.status()) << "\n";
    return 1;
  }
  grounding_tools::LoadOptions lopt;
  lopt.no_hints = absl::GetFlag(FLAGS_no_hints);
  lopt.split = absl::GetFlag(FLAGS_split);
  auto items = grounding_tools::LoadAmbiguityItems(data, **analyzer, lopt);
  if (!items.ok()) {
    std::cerr << "ttr-eval questions: " << items.status() << "\n";
    return 1;
  }
  grounding::WordNetLexicon lexicon(&(*analyzer)->wordnet());
  grounding::Grounder grounder(&lexicon, *params);
  const dialogue::AskOptions ask_options;
  int asked = 0, with_problems = 0;
  for (const auto& item : *items) {
    if (!item.has_argument) continue;
    auto r = grounder.Ground(item.annotated_argument, item.regions, grounding::Variant::kTtr);
    if (!r.ok()) continue;
    auto input = dialogue::AskInputFromProto(AskRequestFor(item, *r), ask_options);
    if (!input.ok()) {
      std::cout << item.id << " | gold " << item.gold << " | ask failed: " << input.status() << "\n";
      ++with_problems;
      continue;
    }
    auto result = dialogue::Ask(*input, ask_options);
    if (!result.ok()) {
      std::cout << item.id << " | gold " << item.gold << " | ask failed: " << result.status() << "\n";
      ++with_problems;
      continue;
    }
    const std::string text = result->question ? result->question->text : result->acknowledgement;
    std::vector<std::string> options;
    if (result->question) {
      for (const auto& o : result->question->options) options.push_back(o.label);
    }
    ++asked;
    std::cout << item.id << " | gold " << item.gold << " | ttr " << grounding::StateName(r->state)
              << " | " << item.argument << " | " << text << "\n";
    const std::vector<std::string> problems = QuestionTextProblems(text, options);
    if (!problems.empty()) ++with_problems;
    for (const std::string& p : problems) std::cout << "    problem: " << p << "\n";
  }
  std::cout << asked << " questions, " << with_problems << " with a problem\n";
  return absl::GetFlag(FLAGS_questions_check) && with_problems > 0 ? 1 : 0;
}

const bool kQuestionsRegistered = RegisterTask("questions", &RunQuestions);

}  // namespace
}  // namespace eval
