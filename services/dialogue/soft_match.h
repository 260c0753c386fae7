// Stage 3b of answer reading: words the captions do not use, matched by
// meaning. People name what they see in their own words: "the one on the
// couch" beside "a pillow on the sofa", "the purse" for "a leather handbag",
// "the jean one" for "a denim jacket", "the massive one" for the biggest box.
// A content word of the reply that no offered caption contains is replaced by
// the caption word it means when the word similarity (the language service's
// word vectors) puts the two at least `min_similarity` apart at most; a size
// word the lists lack ("massive", "teeny") becomes a size reference. Two
// values of one attribute kind are never matched ("green" is not "blue",
// however close their vectors are): the lexicon's kinds decide there. Without
// a similarity the references are left as they are. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_SOFT_MATCH_H_
#define TTR_SERVICES_DIALOGUE_SOFT_MATCH_H_

#include <set>
#include <string>

#include "lexicon/word_similarity.h"
#include "services/dialogue/answer_context.h"
#include "services/dialogue/references.h"

namespace dialogue {

struct SoftMatchOptions {
  const lexicon::WordSimilarity* similarity = nullptr;  // Null: no soft matching.
  float min_similarity = 0.7f;  // Cosine at which two words mean the same thing.
};

// The word of `pool` closest in meaning to `word` (at least min_similarity,
// not a different value of the same attribute kind); "" when none is.
std::string ClosestWord(const std::string& word, const std::set<std::string>& pool,
                        const SoftMatchOptions& options);

// Rewrites the reply's novel objects, unmatched attributes (negated ones too)
// and landmark words to the caption or scene words they mean.
void SoftMatch(const AnswerContext& ctx, const SoftMatchOptions& options, References* refs);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_SOFT_MATCH_H_
