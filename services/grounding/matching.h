// Object and attribute matching between an argument and a caption, robust to the
// captioner's vocabulary: synonyms and close hypernyms (through a Lexicon),
// plural/singular, noun compounds ("coffee table"), colour synonyms and
// multi-token attributes ("red and white" matches "red"). Pure functions;
// thread-safe when the Lexicon is.
#ifndef TTR_SERVICES_GROUNDING_MATCHING_H_
#define TTR_SERVICES_GROUNDING_MATCHING_H_

#include <string>
#include <vector>

#include "common/phrase.h"
#include "services/grounding/lexicon.h"

namespace grounding {

// The object a phrase names: its head lemma and, for a noun compound, the
// modifier noun(s) before it ("coffee table" -> head "table", modifier "coffee").
struct ObjectTerm {
  std::string head;      // "" when the phrase names no object.
  std::string modifier;  // "" when not a compound.
  bool empty() const { return head.empty(); }
};

// Head: phrase.object_head, or the lemma of the last object-class token when the
// annotation left object_head empty. Modifier: object-class tokens right before the head
// that are not attribute words of a known kind (KindOf).
ObjectTerm ObjectOf(const common::AnnotatedPhrase& phrase);

// True when `caption` names the argument's object: whole compounds are the same
// object for `lexicon` ("toilet paper" ~ "toilet roll"), or the heads are ("coffee
// table" and "dining table" are both tables: their modifiers are type
// attributes, which the ambiguity state compares).
bool NamesObject(const ObjectTerm& argument, const ObjectTerm& caption, const Lexicon& lexicon);

// How closely `caption` names the argument's object: 2 by the argument's noun
// or a listed synonym of it (or a whole compound that is one), 1 by a related
// noun (a hypernym, a WordNet synonym), 0 not at all.
int NameLevel(const ObjectTerm& argument, const ObjectTerm& caption, const Lexicon& lexicon);

// The attribute kind: `attribute.kind` when set, else the shared lexicon's
// (lexicon/lexicon.h); kUnspecified otherwise.
common::AttributeKind KindOf(const common::Attribute& attribute);

// Canonical words of an attribute (the shared lexicon's): "red and white" ->
// {red, white}, "Grey" -> {gray}.
std::vector<std::string> AttributeWords(const std::string& text);

// True when the candidate attribute matches the argument attribute, with the
// shared lexicon's meaning (DESIGN.md 3): "red" matches "red and white", "dark
// blue" does not match "dark red".
bool AttributeMatches(const common::Attribute& argument, const common::Attribute& candidate);

// Canonical key of an attribute set, order-free, for "all the same" tests.
std::string AttributeSetKey(const std::vector<common::Attribute>& attributes);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_MATCHING_H_
