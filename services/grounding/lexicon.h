// Word knowledge the grounding needs: whether two nouns name the same kind of
// object (synonyms, close hypernyms, plural/singular), synonymy and stems for
// METEOR. `Lexicon` is the seam; `BuiltinLexicon` reads the shared word lists
// (lexicon/lexicon.h: household near-synonyms WordNet does not link, e.g. cup ~
// mug, close hypernyms, plurals); `WordNetLexicon` (wordnet_lexicon.h) adds
// WordNet on top of it.
// Implementations must be thread-safe for const calls.
#ifndef TTR_SERVICES_GROUNDING_LEXICON_H_
#define TTR_SERVICES_GROUNDING_LEXICON_H_

#include <string>

#include "lexicon/lexicon.h"

namespace grounding {

class Lexicon {
 public:
  virtual ~Lexicon() = default;
  // True when nouns `a` and `b` (lemmas; compounds joined with '_' or ' ') name
  // the same kind of object: equal, synonyms, or one a close hypernym of the other.
  virtual bool SameObject(const std::string& a, const std::string& b) const = 0;
  // True when `a` and `b` are synonyms in any part of speech (METEOR's third stage).
  virtual bool Synonyms(const std::string& a, const std::string& b) const = 0;
  // Base form of a word (METEOR's stem stage): "cups" -> "cup".
  virtual std::string Stem(const std::string& word) const = 0;
  // True when `compound` ('_'-joined, e.g. "mobile_phone") is a known noun, so a
  // modifier labelled attribute belongs to the object's name.
  virtual bool KnowsCompound(const std::string& compound) const = 0;
  // True when nouns `a` and `b` are two names of one thing, not merely related:
  // equal stems or one synonym group of the shared lexicon (cup ~ mug). A
  // hypernym (bag for a purse) is not the same name.
  virtual bool SameName(const std::string& a, const std::string& b) const;
};

// The shared lexicon's synonym groups, hypernyms and plurals; no external data.
// Thread-safe.
class BuiltinLexicon : public Lexicon {
 public:
  bool SameObject(const std::string& a, const std::string& b) const override;
  bool Synonyms(const std::string& a, const std::string& b) const override;
  std::string Stem(const std::string& word) const override;
  bool KnowsCompound(const std::string& compound) const override;
  // Synonym group of a word in the shared lexicon; -1 when absent.
  int GroupOf(const std::string& word) const;
};

using lexicon::NormaliseCompound;

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_LEXICON_H_
