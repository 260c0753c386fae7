#include "services/grounding/state.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "lexicon/lexicon.h"

namespace grounding {

using common::Attribute;
using common::AttributeKind;

namespace {

// Whether the candidates in `subset` can be told apart by their attributes,
// ignoring the canonical words in `ignore`.
bool ToldApart(const std::vector<Candidate>& candidates, const std::vector<int>& subset,
               const std::set<std::string>& ignore) {
  std::set<std::string> keys;
  bool any_nonempty = false;
  for (int i : subset) {
    std::set<std::string> words;
    for (const Attribute& a : candidates[i].attributes) {
      for (auto& w : AttributeWords(a.text)) {
        if (!ignore.count(w)) words.insert(w);
      }
    }
    any_nonempty |= !words.empty();
    keys.insert(absl::StrJoin(words, ","));
  }
  return any_nonempty && keys.size() > 1;
}

struct AttributeCheck {
  bool matched = false;   // Some argument attribute matches.
  bool conflict = false;  // Some argument attribute meets a different one of its kind.
};

AttributeCheck CheckAttributes(const std::vector<Attribute>& argument, const Candidate& c) {
  AttributeCheck check;
  for (const Attribute& a : argument) {
    const AttributeKind kind = KindOf(a);
    bool matched = false, same_kind = false;
    for (const Attribute& b : c.attributes) {
      if (AttributeMatches(a, b)) matched = true;
      if (kind != AttributeKind::kUnspecified && KindOf(b) == kind) same_kind = true;
    }
    check.matched |= matched;
    check.conflict |= !matched && same_kind;
  }
  return check;
}

// Kinds whose contradiction means two objects. Types are not among them:
// people name one object's type differently ("potted plant", "house plant").
bool SplitsObjects(AttributeKind k) {
  return k == AttributeKind::kColour || k == AttributeKind::kMaterial ||
         k == AttributeKind::kPattern;
}

int EnglishRank(AttributeKind k) {
  switch (k) {
    case AttributeKind::kSize: return 0;
    case AttributeKind::kState: return 1;
    case AttributeKind::kShape: return 2;
    case AttributeKind::kColour: return 3;
    case AttributeKind::kPattern: return 4;
    case AttributeKind::kMaterial: return 5;
    case AttributeKind::kType: return 6;
    case AttributeKind::kUnspecified: return 7;
  }
  return 7;
}

std::vector<Attribute> WithoutTypes(const std::vector<Attribute>& attributes) {
  std::vector<Attribute> out;
  for (const Attribute& a : attributes) {
    if (KindOf(a) != AttributeKind::kType) out.push_back(a);
  }
  return out;
}

// One candidate. A type is part of the object's name: the argument's type must
// not be contradicted (AM) and must be seen (else ANF), but a type alone neither
// asks for nor adds an attribute ("the fountain" and "a water fountain" is NQ,
// "the fire alarm" and "a red fire alarm" IMA).
AmbiguityState DecideOne(const std::vector<Attribute>& argument_attributes, const Candidate& given,
                         int index, const std::string& arg_words, int* grounded_index,
                         std::string* reason) {
  const std::vector<Attribute> asked = WithoutTypes(argument_attributes);
  std::vector<Attribute> type_attributes;
  for (const Attribute& a : argument_attributes) {
    if (KindOf(a) == AttributeKind::kType) type_attributes.push_back(a);
  }
  if (!type_attributes.empty()) {
    const AttributeCheck types = CheckAttributes(type_attributes, given);
    if (types.conflict) {
      *reason = absl::StrCat("one candidate of another type {", AttributeSetKey(given.attributes),
                             "} than the argument's {", arg_words, "}");
      return AmbiguityState::kAM;
    }
    if (!types.matched && asked.empty()) {
      *reason = absl::StrCat("one candidate; its type is not said (has {",
                             AttributeSetKey(given.attributes), "})");
      return AmbiguityState::kANF;
    }
  }
  Candidate c = given;
  c.attributes = WithoutTypes(given.attributes);
  if (asked.empty()) {
    if (c.attributes.empty()) {
      *grounded_index = index;
      *reason = "one candidate, no attributes asked or seen";
      return AmbiguityState::kNQ;
    }
    *reason = absl::StrCat("one candidate with unasked attributes {", AttributeSetKey(c.attributes), "}");
    return AmbiguityState::kIMA;
  }
  const AttributeCheck check = CheckAttributes(asked, c);
  if (check.conflict) {
    *reason = absl::StrCat("one candidate; its attributes {", AttributeSetKey(c.attributes),
                           "} differ in kind from the argument's {", arg_words, "}");
    return AmbiguityState::kAM;
  }
  if (check.matched) {
    *grounded_index = index;
    *reason = "one candidate with a matching attribute";
    return AmbiguityState::kNQ;
  }
  *reason = absl::StrCat("one candidate; no attribute of the asked kind (has {",
                         AttributeSetKey(c.attributes), "})");
  return AmbiguityState::kANF;
}

AmbiguityState DecideSeveral(const std::vector<Attribute>& asked,
                             const std::vector<Candidate>& candidates,
                             const std::vector<int>& matching, const std::set<std::string>& arg_words,
                             int* grounded_index, std::string* reason);

}  // namespace

AmbiguityState DecideState(const std::vector<Attribute>& argument_attributes,
                           const std::vector<Candidate>& candidates,
                           const std::vector<int>& matching, int* grounded_index,
                           std::string* reason) {
  *grounded_index = -1;
  if (matching.empty()) {
    *reason = "no candidate names the argument's object";
    return AmbiguityState::kNF;
  }
  std::set<std::string> arg_words;
  for (const Attribute& a : argument_attributes) {
    for (auto& w : AttributeWords(a.text)) arg_words.insert(w);
  }
  if (matching.size() == 1) {
    return DecideOne(argument_attributes, candidates[matching[0]], matching[0],
                     absl::StrJoin(arg_words, ","), grounded_index, reason);
  }
  // The argument's type is part of its name ("the street lamp"): when some
  // candidates are seen with that type, the others are other objects, and the
  // asked attributes are decided among those.
  std::vector<Attribute> type_attributes;
  for (const Attribute& a : argument_attributes) {
    if (KindOf(a) == AttributeKind::kType) type_attributes.push_back(a);
  }
  if (!type_attributes.empty()) {
    std::vector<int> typed;
    for (int i : matching) {
      const AttributeCheck check = CheckAttributes(type_attributes, candidates[i]);
      if (check.matched && !check.conflict) typed.push_back(i);
    }
    if (typed.size() == 1) {
      const AmbiguityState state = DecideOne(argument_attributes, candidates[typed[0]], typed[0],
                                             absl::StrJoin(arg_words, ","), grounded_index, reason);
      *reason = absl::StrCat(matching.size(), " candidates, one of the asked type; ", *reason);
      return state;
    }
    if (typed.size() > 1) {
      return DecideSeveral(WithoutTypes(argument_attributes), candidates, typed, arg_words,
                           grounded_index, reason);
    }
  }
  return DecideSeveral(argument_attributes, candidates, matching, arg_words, grounded_index, reason);
}

namespace {

AmbiguityState DecideSeveral(const std::vector<Attribute>& asked,
                             const std::vector<Candidate>& candidates,
                             const std::vector<int>& matching, const std::set<std::string>& arg_words,
                             int* grounded_index, std::string* reason) {
  if (asked.empty()) {
    const bool apart = ToldApart(candidates, matching, {});
    *reason = absl::StrCat(matching.size(), " candidates, ",
                           apart ? "attributes tell them apart" : "attributes cannot tell them apart");
    return apart ? AmbiguityState::kAA : AmbiguityState::kAOA;
  }
  std::vector<int> agreeing;
  for (int i : matching) {
    const AttributeCheck check = CheckAttributes(asked, candidates[i]);
    if (check.matched && !check.conflict) agreeing.push_back(i);
  }
  if (agreeing.size() == 1) {
    *grounded_index = agreeing[0];
    *reason = absl::StrCat(matching.size(), " candidates, exactly one has the asked attribute");
    return AmbiguityState::kNQ;
  }
  const std::vector<int>& pool = agreeing.empty() ? matching : agreeing;
  const bool apart = ToldApart(candidates, pool, agreeing.empty() ? std::set<std::string>{} : arg_words);
  *reason = absl::StrCat(matching.size(), " candidates, ", agreeing.size(),
                         " with the asked attribute; ",
                         apart ? "other attributes tell them apart" : "attributes cannot tell them apart");
  return apart ? AmbiguityState::kAA : AmbiguityState::kAOA;
}

}  // namespace

bool AttributesCompatible(const std::vector<Attribute>& a, const std::vector<Attribute>& b) {
  for (const Attribute& x : a) {
    const AttributeKind kind = KindOf(x);
    if (!SplitsObjects(kind)) continue;
    for (const Attribute& y : b) {
      if (KindOf(y) != kind) continue;
      if (AttributeMatches(x, y) || AttributeMatches(y, x)) continue;
      // Colours two people give one thing ("grey" and "silver"): no contradiction.
      if (kind == AttributeKind::kColour && lexicon::Lexicon::Get().ColoursClose(x.text, y.text)) continue;
      return false;
    }
  }
  return true;
}

void MergeAttributes(const std::vector<Attribute>& from, std::vector<Attribute>* into) {
  for (const Attribute& a : from) {
    bool covered = false;
    for (Attribute& b : *into) {
      if (KindOf(b) != KindOf(a)) continue;
      if (AttributeMatches(a, b)) {  // Every word of `a` is in `b`: b says at least as much.
        covered = true;
        break;
      }
      if (AttributeMatches(b, a)) {  // `a` says more about the same thing.
        b = a;
        covered = true;
        break;
      }
    }
    if (!covered) into->push_back(a);
  }
  // One attribute may now cover another that was added before it.
  for (size_t i = 0; i < into->size(); ++i) {
    for (size_t j = 0; j < into->size(); ++j) {
      if (i != j && KindOf((*into)[i]) == KindOf((*into)[j]) &&
          AttributeMatches((*into)[j], (*into)[i]) && AttributeSetKey({(*into)[i]}) != AttributeSetKey({(*into)[j]})) {
        into->erase(into->begin() + static_cast<long>(j));
        i = static_cast<size_t>(-1);
        break;
      }
    }
  }
}

std::string CandidateCaption(const std::vector<Attribute>& attributes, const ObjectTerm& object) {
  std::vector<Attribute> sorted = attributes;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Attribute& a, const Attribute& b) {
    return EnglishRank(KindOf(a)) < EnglishRank(KindOf(b));
  });
  std::vector<std::string> parts;
  for (const Attribute& a : sorted) {
    if (KindOf(a) == AttributeKind::kType) continue;  // Part of the name below.
    parts.push_back(a.text);
  }
  std::string name = object.modifier.empty() ? object.head : object.modifier + "_" + object.head;
  parts.push_back(absl::StrReplaceAll(name, {{"_", " "}}));
  return absl::StrJoin(parts, " ");
}

}  // namespace grounding
