#include "services/grounding/matching.h"

#include <algorithm>
#include <map>
#include <set>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"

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
      mods.insert(mods.begin(), m.lemma.empty() ? m.text : m.lemma);
    }
    term.modifier = absl::StrJoin(mods, "_");
  }
  term.head = NormaliseCompound(term.head);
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
  if (!lexicon.SameObject(argument.head, caption.head)) return false;
  // Same head: two different compound modifiers name different objects.
  if (!argument.modifier.empty() && !caption.modifier.empty()) {
    return lexicon.SameObject(argument.modifier, caption.modifier);
  }
  return true;
}

namespace {

const std::map<std::string, AttributeKind>& KindTable() {
  static const auto* table = [] {
    auto* t = new std::map<std::string, AttributeKind>();
    for (const char* w : {"red", "blue", "green", "yellow", "orange", "purple", "pink", "brown",
                          "black", "white", "grey", "silver", "gold", "beige", "cream", "navy",
                          "maroon", "turquoise", "teal", "violet", "tan", "crimson", "scarlet"}) {
      (*t)[w] = AttributeKind::kColour;
    }
    for (const char* w : {"plastic", "wooden", "wood", "metal", "metallic", "glass", "ceramic",
                          "leather", "paper", "cardboard", "steel", "fabric", "cotton", "wool",
                          "woolen", "wicker", "porcelain", "stone", "marble", "rubber", "velvet",
                          "denim", "silk", "iron", "aluminium", "aluminum", "straw", "bamboo"}) {
      (*t)[w] = AttributeKind::kMaterial;
    }
    for (const char* w : {"big", "large", "small", "little", "tiny", "huge", "tall", "short",
                          "long", "giant", "mini", "medium"}) {
      (*t)[w] = AttributeKind::kSize;
    }
    for (const char* w : {"striped", "checkered", "checked", "plaid", "dotted", "floral",
                          "spotted", "polka", "patterned", "plain", "flowery", "printed"}) {
      (*t)[w] = AttributeKind::kPattern;
    }
    for (const char* w : {"round", "square", "rectangular", "oval", "circular", "triangular",
                          "flat", "curved"}) {
      (*t)[w] = AttributeKind::kShape;
    }
    for (const char* w : {"open", "closed", "empty", "full", "dirty", "clean", "broken", "folded",
                          "lit", "unlit", "wet", "dry", "used", "new", "old"}) {
      (*t)[w] = AttributeKind::kState;
    }
    return t;
  }();
  return *table;
}

std::string CanonicalWord(const std::string& w) {
  static const auto* synonyms = new std::map<std::string, std::string>{
      {"gray", "grey"},      {"golden", "gold"},    {"silvery", "silver"}, {"crimson", "red"},
      {"scarlet", "red"},    {"navy", "blue"},      {"violet", "purple"},  {"wood", "wooden"},
      {"metallic", "metal"}, {"steel", "metal"},    {"iron", "metal"},     {"large", "big"},
      {"huge", "big"},       {"giant", "big"},      {"little", "small"},   {"tiny", "small"},
      {"mini", "small"},     {"checked", "checkered"}, {"plaid", "checkered"},
      {"circular", "round"}, {"spotted", "dotted"}, {"flowery", "floral"}, {"woolen", "wool"},
      {"aluminum", "aluminium"}, {"porcelain", "ceramic"}};
  auto it = synonyms->find(w);
  return it == synonyms->end() ? w : it->second;
}

}  // namespace

std::vector<std::string> AttributeWords(const std::string& text) {
  std::vector<std::string> out;
  for (absl::string_view piece : absl::StrSplit(text, absl::ByAnyChar(" /,-"), absl::SkipEmpty())) {
    std::string w(piece);
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    if (w == "and" || w == "or" || w == "with" || w == "colored" || w == "coloured") continue;
    w = CanonicalWord(w);
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

common::AttributeKind KindOf(const common::Attribute& attribute) {
  if (attribute.kind != AttributeKind::kUnspecified) return attribute.kind;
  for (const std::string& w : AttributeWords(attribute.text)) {
    auto it = KindTable().find(w);
    if (it != KindTable().end()) return it->second;
  }
  return AttributeKind::kUnspecified;
}

bool AttributeMatches(const common::Attribute& argument, const common::Attribute& candidate) {
  const std::vector<std::string> a = AttributeWords(argument.text);
  const std::vector<std::string> c = AttributeWords(candidate.text);
  for (const auto& w : a) {
    if (std::find(c.begin(), c.end(), w) != c.end()) return true;
  }
  return false;
}

std::string AttributeSetKey(const std::vector<common::Attribute>& attributes) {
  std::set<std::string> words;
  for (const auto& a : attributes) {
    for (auto& w : AttributeWords(a.text)) words.insert(w);
  }
  return absl::StrJoin(words, ",");
}

}  // namespace grounding
