// What the labels and instructions tasks of ttr-eval share: reading a labelled
// dataset (malformed lines reported and skipped) and opening WordNet with the two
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
#include "tools/eval/jsonl.h"

namespace eval {

struct Extractors {
  std::unique_ptr<lexicon::WordNet> wordnet;
  std::unique_ptr<language::FeatureExtractor> plain;   // The shipped features.
  std::unique_ptr<language::FeatureExtractor> parsed;  // Plus link-grammar features.
};

absl::StatusOr<Extractors> OpenExtractors();

// Lowercases ASCII letters (datasets may carry capitals; the models never see any).
std::vector<std::string> Lowercase(std::vector<std::string> words);

// Every item of the JSON Lines file at `path` that `parse` accepts.
template <typename T>
absl::StatusOr<std::vector<T>> ReadDataset(const std::string& path,
                                           absl::StatusOr<T> (*parse)(const nlohmann::json&)) {
  std::vector<T> items;
  auto stats = ReadJsonLines(path, [&](int, const nlohmann::json& j) -> absl::Status {
    absl::StatusOr<T> item = parse(j);
    if (!item.ok()) return item.status();
    items.push_back(*std::move(item));
    return absl::OkStatus();
  });
  if (!stats.ok()) return stats.status();
  return items;
}

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_LANGUAGE_EVAL_H_
