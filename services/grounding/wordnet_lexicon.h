// Lexicon backed by WordNet on top of the hand-written BuiltinLexicon. Nouns are
// the same object when they share a synset among the first `max_senses` + 1
// senses of both (tv ~ television, couch ~ sofa, washer ~ washing machine; not
// wheel ~ bicycle, the seventh sense of "wheel", nor behind ~ can, the fourth of
// "can"), or when one is a hypernym of the
// other within `hypernym_depth` levels of those senses AND the hyponym's name
// ends with the hypernym's (armchair ~ chair, teacup ~ cup). Rare senses and
// bare hypernymy are left out on purpose: WordNet makes a candle a lamp and,
// through a dental sense, a cap a jacket. wn.h is called under the language
// library's WordNetLibraryMutex(); answers are memoised. Thread-safe.
#ifndef TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_
#define TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/synchronization/mutex.h"
#include "services/grounding/lexicon.h"
#include "lexicon/wordnet.h"

namespace grounding {

class WordNetLexicon : public Lexicon {
 public:
  // `wordnet` must outlive the lexicon.
  explicit WordNetLexicon(const lexicon::WordNet* wordnet, int hypernym_depth = 2,
                          int max_senses = 2);
  // Owns `wordnet`.
  explicit WordNetLexicon(std::unique_ptr<lexicon::WordNet> wordnet, int hypernym_depth = 2,
                          int max_senses = 2);
  bool SameObject(const std::string& a, const std::string& b) const override;
  bool Synonyms(const std::string& a, const std::string& b) const override;
  std::string Stem(const std::string& word) const override;
  bool KnowsCompound(const std::string& compound) const override;
  // Also true when `a` and `b` share their first (most frequent) WordNet noun
  // sense: "suv" and "sport utility vehicle". Lower senses do not count ("purse"
  // is in bag's fourth sense).
  bool SameName(const std::string& a, const std::string& b) const override;

 private:
  struct NounSenses {
    std::vector<std::string> first;      // Words of the first sense's synset ('_'-joined).
    std::vector<long> offsets;           // Offsets of the first max_senses + 1 synsets.
    std::vector<std::string> hypernyms;  // Words of their hypernyms up to the depth.
  };
  bool Uncached(const std::string& a, const std::string& b, bool nouns_only) const;
  const NounSenses& SensesOf(const std::string& noun) const;

  std::unique_ptr<lexicon::WordNet> owned_;
  const lexicon::WordNet* wordnet_;
  int hypernym_depth_;
  int max_senses_;
  BuiltinLexicon builtin_;
  mutable absl::Mutex mu_;
  mutable absl::flat_hash_map<std::string, bool> memo_ ABSL_GUARDED_BY(mu_);
  mutable absl::flat_hash_map<std::string, std::unique_ptr<NounSenses>> senses_ ABSL_GUARDED_BY(mu_);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_WORDNET_LEXICON_H_
