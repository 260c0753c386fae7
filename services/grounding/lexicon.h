// Word knowledge the grounding needs: whether two nouns name the same kind of
// object (synonyms, close hypernyms, plural/singular), synonymy and stems for
// METEOR. `Lexicon` is the seam; `BuiltinLexicon` is a small hand-written table
// (household near-synonyms WordNet does not link, e.g. cup ~ mug) plus a plural
// stripper; `WordNetLexicon` (wordnet_lexicon.h) adds WordNet on top of it.
// Implementations must be thread-safe for const calls.
#ifndef TTR_SERVICES_GROUNDING_LEXICON_H_
#define TTR_SERVICES_GROUNDING_LEXICON_H_

#include <string>
#include <unordered_map>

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
};

// Hand-written synonym groups and suffix stripping; no external data. Thread-safe.
class BuiltinLexicon : public Lexicon {
 public:
  BuiltinLexicon();
  bool SameObject(const std::string& a, const std::string& b) const override;
  bool Synonyms(const std::string& a, const std::string& b) const override;
  std::string Stem(const std::string& word) const override;
  bool KnowsCompound(const std::string& compound) const override;
  // Group id of a (stemmed, '_'-joined) word in the hand-written table; -1 when absent.
  int GroupOf(const std::string& word) const;

 private:
  std::unordered_map<std::string, int> group_;
};

// Lowercases and joins the words of a compound with '_': "Coffee Table" -> "coffee_table".
std::string NormaliseCompound(const std::string& text);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_LEXICON_H_
