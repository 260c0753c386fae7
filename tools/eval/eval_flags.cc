#include "tools/eval/eval_flags.h"

#include "absl/flags/flag.h"

ABSL_FLAG(std::string, data, "", "Dataset file (JSON Lines, DESIGN.md section 4)");
ABSL_FLAG(std::string, pairs, "", "words: word pairs with a human score, tab-separated");
ABSL_FLAG(bool, json, false, "Print one JSON object instead of the table");
ABSL_FLAG(bool, no_hints, false, "ambiguity: ignore task/argument/role hints; parse the instruction");
ABSL_FLAG(std::string, models, "build/models", "Directory with the trained models and vectors");
ABSL_FLAG(std::string, split, "",
          "ambiguity, answers: keep only items whose \"split\" is this (ambiguity: \"\" = all)");
