#include "services/dialogue/service_factory.h"

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(int, dialogue_max_candidates, 64,
          "Most candidates one Ask/Interpret request may carry (1..10000).");
ABSL_FLAG(int, dialogue_max_listed, 3,
          "Candidates an AA question names one by one before summarising the rest (1..64).");
ABSL_FLAG(bool, dialogue_correct_typos, true,
          "Correct misspelt words in answers against the words in play.");

namespace dialogue {

absl::StatusOr<DialogueOptions> DialogueOptionsFromFlags() {
  DialogueOptions options;
  options.ask.max_candidates = absl::GetFlag(FLAGS_dialogue_max_candidates);
  options.ask.max_listed = absl::GetFlag(FLAGS_dialogue_max_listed);
  options.interpret.correct_typos = absl::GetFlag(FLAGS_dialogue_correct_typos);
  if (options.ask.max_candidates < 1 || options.ask.max_candidates > 10000) {
    return absl::InvalidArgumentError(absl::StrCat("--dialogue_max_candidates: ",
                                                   options.ask.max_candidates,
                                                   " is outside 1..10000"));
  }
  if (options.ask.max_listed < 1 || options.ask.max_listed > 64) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--dialogue_max_listed: ", options.ask.max_listed, " is outside 1..64"));
  }
  return options;
}

absl::StatusOr<std::unique_ptr<DialogueServiceImpl>> NewServiceFromFlags(
    const lexicon::WordSimilarity* similarity) {
  absl::StatusOr<DialogueOptions> options = DialogueOptionsFromFlags();
  if (!options.ok()) return options.status();
  options->interpret.similarity = similarity;
  return std::make_unique<DialogueServiceImpl>(*options);
}

}  // namespace dialogue
