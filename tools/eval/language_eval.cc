#include "tools/eval/language_eval.h"

#include "common/status_macros.h"

namespace eval {

absl::StatusOr<Extractors> OpenExtractors() {
  Extractors x;
  TTR_ASSIGN_OR_RETURN(x.wordnet, lexicon::WordNet::Open());
  TTR_ASSIGN_OR_RETURN(x.plain, language::FeatureExtractor::Create(x.wordnet.get(), false));
  TTR_ASSIGN_OR_RETURN(x.parsed, language::FeatureExtractor::Create(x.wordnet.get(), true));
  return x;
}

std::vector<std::string> Lowercase(std::vector<std::string> words) {
  for (std::string& w : words) {
    for (char& c : w) {
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return words;
}

}  // namespace eval
