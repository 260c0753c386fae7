// What the labels and instructions tasks of ttr-eval share: opening WordNet with the two
// feature extractors the CRF systems use (without and with link-grammar features).
#ifndef TTR_TOOLS_EVAL_LANGUAGE_EVAL_H_
#define TTR_TOOLS_EVAL_LANGUAGE_EVAL_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"
#include "services/language/features.h"
#include "lexicon/wordnet.h"

namespace eval {

struct Extractors {
  std::unique_ptr<lexicon::WordNet> wordnet;
  std::unique_ptr<language::FeatureExtractor> plain;   // The shipped features.
  std::unique_ptr<language::FeatureExtractor> parsed;  // Plus link-grammar features.
};

absl::StatusOr<Extractors> OpenExtractors();

// Lowercases ASCII letters (datasets may carry capitals; the models never see any).
std::vector<std::string> Lowercase(std::vector<std::string> words);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_LANGUAGE_EVAL_H_
