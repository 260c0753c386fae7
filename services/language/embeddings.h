// Word embeddings read from a GloVe-format text file ("word v1 v2 ... vd" per
// line, any dimension, words may contain underscores for multi-word lemmas).
// Stored compactly: one contiguous float array plus a word -> row index.
// Lookup is by surface form, then by lemma; an out-of-vocabulary word has no
// vector (Find returns nullptr) and contributes nothing to SWI sums.
// Immutable after Load; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_EMBEDDINGS_H_
#define TTR_SERVICES_LANGUAGE_EMBEDDINGS_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/phrase.h"
#include "lexicon/word_similarity.h"

namespace language {

class Embeddings : public lexicon::WordSimilarity {
 public:
  // Reads `path`. Fails with kNotFound when the file is missing and
  // kInvalidArgument (naming the line) when a row has a different dimension
  // than the first, a non-finite value, or no values. An optional word2vec-style
  // header line "<count> <dimension>" is skipped.
  static absl::StatusOr<std::unique_ptr<Embeddings>> Load(const std::string& path);
  // Builds from rows in memory (tests, tools). All rows must have `dimension` values.
  static absl::StatusOr<std::unique_ptr<Embeddings>> FromRows(
      int dimension, const std::vector<std::pair<std::string, std::vector<float>>>& rows);

  int dimension() const { return dimension_; }
  size_t size() const { return words_.size(); }
  // The vector of `word` (spaces are looked up as underscores), or nullptr when OOV.
  const float* Find(absl::string_view word) const;
  // Find(surface), else Find(lemma), else nullptr.
  const float* Lookup(absl::string_view surface, absl::string_view lemma) const;
  // The class vectors of a phrase: per semantic class, the sum of Lookup(text,
  // lemma) over its tokens of that class, in token order; every class gets
  // dimension() values (zeros when none of its tokens has a vector). SWI for
  // class weights lambda is sum_c lambda_c * (*out)[c]. The language analyzer
  // and the grounding service (from the tokens of a GroundRequest) both use it,
  // so their vectors are the same bits.
  void ClassVectors(const std::vector<common::Token>& tokens,
                    std::array<std::vector<float>, common::kNumSemanticClasses>* out) const;
  // Cosine of two vectors of this dimension; 0 when either is all zero.
  float Cosine(const float* a, const float* b) const;
  // Cosine of the two words' vectors (Find); kUnknownSimilarity when either is OOV.
  float Similarity(absl::string_view a, absl::string_view b) const override;

 private:
  Embeddings() = default;
  int dimension_ = 0;
  std::vector<float> data_;                       // size() * dimension_ floats.
  std::vector<std::string> words_;                // Row order.
  absl::flat_hash_map<std::string, int> index_;   // word -> row.
};

// The language service's vectors, for another service that reads words by
// meaning (grounding's class vectors, dialogue's soft matching): the file at
// `path`, or when `path` is "" $TTR_LANGUAGE_MODELS_DIR/vectors.txt, else
// build/models/vectors.txt; nullptr when `path` is "none". Errors name `flag`.
absl::StatusOr<std::shared_ptr<const Embeddings>> LoadServiceVectors(const std::string& path,
                                                                     const std::string& flag);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_EMBEDDINGS_H_
