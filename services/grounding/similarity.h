// Phrase similarity functions f(A, c) of the variants: SWI (class-weighted sum of
// word vectors, cosine), uniform averaged embeddings, and METEOR unigram
// alignment (exact, stem and synonym stages with a fragmentation penalty).
// Pure functions; thread-safe when the Lexicon is.
#ifndef TTR_SERVICES_GROUNDING_SIMILARITY_H_
#define TTR_SERVICES_GROUNDING_SIMILARITY_H_

#include <array>
#include <vector>

#include "common/phrase.h"
#include "services/grounding/lexicon.h"

namespace grounding {

// V = sum_c weights[c] * phrase.class_vectors[c]; empty when the phrase has no vectors.
std::vector<float> SwiVector(const common::AnnotatedPhrase& phrase,
                             const std::array<float, common::kNumSemanticClasses>& weights);

// Scales `v` to unit length in place; leaves a zero vector as is.
void Normalise(std::vector<float>* v);

// Cosine of two vectors; 0 when either is empty, zero or the sizes differ.
float Cosine(const std::vector<float>& a, const std::vector<float>& b);

// Dot product of two unit vectors (cosine); 0 when either is empty or sizes differ.
float Dot(const std::vector<float>& a, const std::vector<float>& b);

// METEOR (Banerjee & Lavie 2005) of `candidate` against `reference` over the
// token texts (punctuation skipped): unigram alignment by exact, then stem, then
// synonym match; Fmean = 10PR / (R + 9P); penalty = 0.5 (chunks / matches)^3;
// score = Fmean (1 - penalty), in [0, 1]; 0 when nothing aligns.
float MeteorScore(const common::AnnotatedPhrase& reference, const common::AnnotatedPhrase& candidate,
                  const Lexicon& lexicon);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_SIMILARITY_H_
