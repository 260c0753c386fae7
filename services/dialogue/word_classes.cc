#include "services/dialogue/word_classes.h"

#include <cctype>

#include "lexicon/lexicon.h"
#include "services/dialogue/answer_context.h"
#include "services/dialogue/cues.h"
#include "services/dialogue/text.h"

namespace dialogue {

using common::AttributeKind;

bool IsAttributeWord(const std::string& t) {
  return AttributeKindOf(t) != AttributeKind::kUnspecified;
}

bool KnownNoun(const std::string& w) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  return lex.SynonymGroup(w) >= 0 || lex.KnowsCompound(w) || CueLexicon::Get().IsKnownWord(w);
}

bool LexiconNoun(const std::string& w) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  return lex.SynonymGroup(w) >= 0 || lex.KnowsCompound(w);
}

bool IsPossessive(const std::string& w) {
  return w == "my" || w == "your" || w == "his" || w == "her" || w == "our" || w == "their";
}

bool CanBeLandmark(const std::string& w) {
  if (KnownNoun(w)) return true;
  const Nameable nameable = WordNetNameable(w);
  if (nameable == Nameable::kUnknown) return true;
  return nameable == Nameable::kThing && !WordNetFirstSenseIsAbstract(w);
}

bool NamesAttributeKind(const std::string& w) {
  return w == "colour" || w == "color" || w == "size" || w == "shape" || w == "material" ||
         w == "pattern" || w == "type" || w == "kind" || w == "brand" || w == "style";
}

bool MarkedAsNoun(const std::vector<std::string>& tokens, size_t i, AnswerKind expected) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& t = tokens[i];
  const std::string s_word = Singular(t);
  bool marked = false;
  size_t k = i;
  while (k > 0 && IsAttributeWord(tokens[k - 1])) {
    marked = true;
    --k;
  }
  // A compound's modifier stands between the determiner and a noun the lists
  // know: "the allen key", "the power bank" (up to two words). Not for a word
  // that may be a verb's -s form ("my mom wants it").
  if (KnownNoun(s_word) && s_word == t) {
    size_t m = k;
    auto modifier = [&](const std::string& w) {
      return !IsPunct(w) && !IsFunctionWord(w) && !cues.IsCueWord(w) && !cues.IsDeterminer(w) &&
             !cues.IsFiller(w) && !cues.IsGlue(w) && !cues.IsOneWord(w) &&
             !cues.IsFetchVerb(w) && !std::isdigit(static_cast<unsigned char>(w[0]));
    };
    while (m > 0 && k - m < 2 && modifier(tokens[m - 1])) --m;
    if (m < k && m > 0 && cues.IsDeterminer(tokens[m - 1])) k = m;
  }
  if (k > 0 && cues.IsDeterminer(tokens[k - 1]) && tokens[k - 1] != "that" &&
      tokens[k - 1] != "this" &&
      (KnownNoun(s_word) ||
       // Not answering "which one?", where a brand or nickname ("the mac") may name a
       // candidate: a noun whose first WordNet sense is concrete ("the dishwasher").
       (expected != AnswerKind::kChoice && WordNetFirstSenseIsThing(s_word)))) {
    marked = true;
  }
  return marked;
}

// A word of some candidate's caption or some scene region's caption.
bool InScene(const AnswerContext& ctx, const std::string& w) {
  for (const std::set<std::string>& words : ctx.caption_words) {
    if (words.count(w)) return true;
  }
  for (const Region& r : ctx.scene) {
    for (const std::string& t : ReadCaption(r.caption)->singular_tokens) {
      if (t == w) return true;
    }
  }
  return false;
}

bool IsRelation(const std::vector<std::string>& tokens, size_t i) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& t = tokens[i];
  const RelationWord* relation = cues.RelationOf(t);
  if (relation == nullptr) return false;
  size_t k = i + 1;
  if (relation->needs_of && (k >= tokens.size() || tokens[k] != "of")) return false;
  bool saw_link = false;
  while (k < tokens.size() && (tokens[k] == "to" || tokens[k] == "of" ||
                               (relation->extreme != 0 && tokens[k] == "from") ||
                               cues.IsDeterminer(tokens[k]) || IsAttributeWord(tokens[k]))) {
    saw_link = true;
    ++k;
  }
  Position p;
  const bool position_like = cues.PositionOf(t, &p) || t == "next";
  if (position_like && !saw_link && k < tokens.size() && cues.IsOneWord(tokens[k])) {
    return false;  // "the near one", "the next one".
  }
  if (k >= tokens.size()) return false;
  const std::string& head = tokens[k];
  return !(head == "left" || head == "right" || cues.PositionOf(head, &p) || IsPunct(head) ||
           cues.IsOneWord(head) || cues.IsFiller(head) || cues.OrdinalOf(head) != -1);
}

}  // namespace dialogue
