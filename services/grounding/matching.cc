#include "services/grounding/matching.h"

#include "absl/strings/ascii.h"
#include "absl/strings/str_join.h"
#include "lexicon/lexicon.h"

namespace grounding {

using common::AttributeKind;
using common::SemanticClass;

ObjectTerm ObjectOf(const common::AnnotatedPhrase& phrase) {
  ObjectTerm term;
  int head_index = -1;
  for (int i = static_cast<int>(phrase.tokens.size()) - 1; i >= 0; --i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class != SemanticClass::kObject) continue;
    const std::string& lemma = t.lemma.empty() ? t.text : t.lemma;
    if (phrase.object_head.empty() || lemma == phrase.object_head || t.text == phrase.object_head) {
      head_index = i;
      break;
    }
  }
  term.head = phrase.object_head;
  if (head_index >= 0) {
    const auto& t = phrase.tokens[head_index];
    if (term.head.empty()) term.head = t.lemma.empty() ? t.text : t.lemma;
    std::vector<std::string> mods;
    for (int i = head_index - 1; i >= 0; --i) {
      const auto& m = phrase.tokens[i];
      if (m.semantic_class != SemanticClass::kObject) break;
      // "wicker basket" labelled object object: wicker is a material, not part of the name.
      if (KindOf({m.text, AttributeKind::kUnspecified}) != AttributeKind::kUnspecified) break;
      // "left headlight", "side window": a position among look-alikes, not a kind.
      if (lexicon::Lexicon::Get().IsPositionWord(absl::AsciiStrToLower(m.text))) break;
      mods.insert(mods.begin(), m.text);  // As said: "washing" machine, not "wash".
    }
    term.modifier = absl::StrJoin(mods, "_");
  }
  // A plural-only noun is named as said: "pants", not WordNet's "pant".
  term.head = NormaliseCompound(lexicon::Lexicon::Get().OneThingForm(term.head));
  return term;
}

bool NamesObject(const ObjectTerm& argument, const ObjectTerm& caption, const Lexicon& lexicon) {
  if (argument.empty() || caption.empty()) return false;
  const std::string arg_full =
      argument.modifier.empty() ? argument.head : argument.modifier + "_" + argument.head;
  const std::string cap_full =
      caption.modifier.empty() ? caption.head : caption.modifier + "_" + caption.head;
  // Whole compounds first: "toilet paper" ~ "toilet roll", "tv set" ~ "television".
  if (lexicon.SameObject(arg_full, cap_full)) return true;
  if (!argument.modifier.empty() && lexicon.SameObject(arg_full, caption.head)) return true;
  if (!caption.modifier.empty() && lexicon.SameObject(argument.head, cap_full)) return true;
  // Same head: "coffee table" and "dining table" are both tables; their
  // modifiers are attributes of kind type (describe.h) that the state reads.
  return lexicon.SameObject(argument.head, caption.head);
}

int NameLevel(const ObjectTerm& arg, const ObjectTerm& cap, const Lexicon& lexicon) {
  if (!NamesObject(arg, cap, lexicon)) return 0;
  if (lexicon.SameName(arg.head, cap.head)) return 2;
  // A whole compound may be the argument's name: "sport utility vehicle" for "the suv".
  const std::string arg_full = arg.modifier.empty() ? arg.head : arg.modifier + "_" + arg.head;
  const std::string cap_full = cap.modifier.empty() ? cap.head : cap.modifier + "_" + cap.head;
  if (cap_full != cap.head && lexicon.SameName(arg.head, cap_full)) return 2;
  if (arg_full != arg.head && lexicon.SameName(arg_full, cap_full)) return 2;
  return 1;
}

std::vector<std::string> AttributeWords(const std::string& text) {
  return lexicon::Lexicon::Get().AttributeWords(text);
}

common::AttributeKind KindOf(const common::Attribute& attribute) {
  if (attribute.kind != AttributeKind::kUnspecified) return attribute.kind;
  return lexicon::Lexicon::Get().KindOf(attribute.text);
}

bool AttributeMatches(const common::Attribute& argument, const common::Attribute& candidate) {
  return lexicon::Lexicon::Get().AttributeMatches(argument.text, candidate.text);
}

std::string AttributeSetKey(const std::vector<common::Attribute>& attributes) {
  return lexicon::Lexicon::Get().AttributeSetKey(attributes);
}

}  // namespace grounding
