// How alike two words are in meaning: the interface answer reading uses for
// soft matching ("couch" ~ "sofa", "massive" ~ "big"), implemented by the
// language service's word vectors (language::Embeddings, their cosine). A
// pure interface so the dialogue library needs no model of its own: ttr-stack
// and ttr-eval hand it the vectors they already loaded. Implementations are
// immutable and thread-safe.
#ifndef TTR_LEXICON_WORD_SIMILARITY_H_
#define TTR_LEXICON_WORD_SIMILARITY_H_

#include "absl/strings/string_view.h"

namespace lexicon {

// Returned by WordSimilarity::Similarity when either word is unknown.
inline constexpr float kUnknownSimilarity = -2.0f;

class WordSimilarity {
 public:
  virtual ~WordSimilarity() = default;
  // In [-1, 1] (1 = same meaning); kUnknownSimilarity when either word has no entry.
  virtual float Similarity(absl::string_view a, absl::string_view b) const = 0;
};

}  // namespace lexicon

#endif  // TTR_LEXICON_WORD_SIMILARITY_H_
