// Lexicon backed by WordNet (through the language library's thread-safe
// wrapper) on top of the hand-written BuiltinLexicon: nouns are the same object
// when they share a synset or one is a hypernym of the other within
// `hypernym_depth` levels (tv ~ television, couch ~ sofa, armchair ~ chair).
// Answers are memoised under a mutex. Thread-safe.
#ifndef TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_
#define TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_

#include <memory>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/synchronization/mutex.h"
#include "services/grounding/lexicon.h"
#include "services/language/wordnet.h"

namespace grounding {

class WordNetLexicon : public Lexicon {
 public:
  // `wordnet` must outlive the lexicon.
  explicit WordNetLexicon(const language::WordNet* wordnet, int hypernym_depth = 2);
  // Owns `wordnet`.
  explicit WordNetLexicon(std::unique_ptr<language::WordNet> wordnet, int hypernym_depth = 2);
  bool SameObject(const std::string& a, const std::string& b) const override;
  bool Synonyms(const std::string& a, const std::string& b) const override;
  std::string Stem(const std::string& word) const override;
  bool KnowsCompound(const std::string& compound) const override;

 private:
  bool Uncached(const std::string& a, const std::string& b, bool nouns_only) const;

  std::unique_ptr<language::WordNet> owned_;
  const language::WordNet* wordnet_;
  int hypernym_depth_;
  BuiltinLexicon builtin_;
  mutable absl::Mutex mu_;
  mutable absl::flat_hash_map<std::string, bool> memo_ ABSL_GUARDED_BY(mu_);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_
