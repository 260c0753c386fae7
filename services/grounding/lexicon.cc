#include "services/grounding/lexicon.h"

namespace grounding {

namespace {
const lexicon::Lexicon& Words() { return lexicon::Lexicon::Get(); }
}  // namespace

std::string BuiltinLexicon::Stem(const std::string& word) const {
  return Words().Singular(NormaliseCompound(word));
}

int BuiltinLexicon::GroupOf(const std::string& word) const { return Words().SynonymGroup(word); }

bool BuiltinLexicon::SameObject(const std::string& a, const std::string& b) const {
  return Words().SameObject(a, b);
}

bool BuiltinLexicon::KnowsCompound(const std::string& compound) const {
  return Words().KnowsCompound(compound);
}

bool Lexicon::SameName(const std::string& a, const std::string& b) const {
  const std::string sa = Stem(a), sb = Stem(b);
  if (sa == sb) return true;
  const int g = Words().SynonymGroup(sa);
  return g >= 0 && g == Words().SynonymGroup(sb);
}

bool BuiltinLexicon::Synonyms(const std::string& a, const std::string& b) const {
  return SameObject(a, b);
}

}  // namespace grounding
