#include "lexicon/word_forms.h"

#include "absl/strings/match.h"

namespace lexicon {

bool IsCompoundPart(absl::string_view part, absl::string_view compound) {
  constexpr size_t kMinPart = 4, kMinRest = 3;
  if (part.size() < kMinPart || compound.size() < part.size() + kMinRest) return false;
  return absl::StartsWith(compound, part) || absl::EndsWith(compound, part);
}

std::vector<std::string> ComparativeBases(absl::string_view word) {
  std::vector<std::string> out;
  absl::string_view stem;
  if (absl::EndsWith(word, "est")) {
    stem = word.substr(0, word.size() - 3);
  } else if (absl::EndsWith(word, "er")) {
    stem = word.substr(0, word.size() - 2);
  } else {
    return out;
  }
  if (stem.size() < 2) return out;
  out.emplace_back(stem);
  const size_t n = stem.size();
  if (n >= 3 && stem[n - 1] == stem[n - 2]) out.emplace_back(stem.substr(0, n - 1));  // bigger
  if (stem[n - 1] == 'i') out.push_back(std::string(stem.substr(0, n - 1)) + "y");   // happier
  out.push_back(std::string(stem) + "e");                                            // nicer
  return out;
}

}  // namespace lexicon
