#include "services/dialogue/option_labels.h"

#include <map>

#include "absl/strings/ascii.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "lexicon/lexicon.h"
#include "services/dialogue/geometry.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

using common::Attribute;
using common::AttributeKind;

std::string Key(const Attribute& a) { return lexicon::Lexicon::Get().CanonicalAttribute(a.text); }

bool Has(const std::vector<Attribute>& attrs, const Attribute& a) {
  for (const Attribute& b : attrs) {
    if (Key(b) == Key(a)) return true;
  }
  return false;
}

std::string Phrase(const std::vector<Attribute>& attrs, const std::string& head) {
  const std::string joined = JoinAttributes(attrs);
  return joined.empty() ? head : joined + " " + head;
}

// The fewest own attributes that no other member shows: one attribute (types
// last), else all of them when that set is unique; empty when none tells it apart.
std::vector<Attribute> Distinguishing(const std::vector<std::vector<Attribute>>& own, size_t k) {
  for (bool types : {false, true}) {
    for (const Attribute& a : own[k]) {
      if ((a.kind == AttributeKind::kType) != types) continue;
      bool unique = true;
      for (size_t j = 0; j < own.size() && unique; ++j) unique = j == k || !Has(own[j], a);
      if (unique) return {a};
    }
  }
  const std::string key = lexicon::Lexicon::Get().AttributeSetKey(own[k]);
  for (size_t j = 0; j < own.size(); ++j) {
    if (j != k && lexicon::Lexicon::Get().AttributeSetKey(own[j]) == key) return {};
  }
  return own[k];
}

std::string HeadOf(const Candidate& c, const std::string& fallback) {
  return c.object_head.empty() ? fallback : c.object_head;
}

}  // namespace

std::vector<Attribute> ShownAttributes(const std::vector<Attribute>& attributes) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  std::vector<Attribute> out;
  bool colour_shown = false;
  for (size_t i = 0; i < attributes.size(); ++i) {
    const Attribute& a = attributes[i];
    if (Has(out, a)) continue;
    if (lex.KindOf(a.text) == AttributeKind::kColour) {
      bool covered = false;
      for (size_t j = 0; j < attributes.size(); ++j) {
        covered |= j != i && Key(attributes[j]) != Key(a) &&
                   lex.KindOf(attributes[j].text) == AttributeKind::kColour &&
                   lex.AttributeMatches(a.text, attributes[j].text);
      }
      if (covered || colour_shown) continue;
      colour_shown = true;
    }
    out.push_back(a);
  }
  return out;
}

std::vector<std::vector<Landmark>> SetLandmarks(const std::vector<Candidate>& candidates,
                                                const std::vector<int>& set,
                                                const std::vector<Region>& scene,
                                                const RelationOptions& options) {
  std::vector<std::vector<Landmark>> out(set.size());
  if (scene.empty()) return out;
  const std::vector<std::string> heads = RegionHeads(scene);
  for (size_t k = 0; k < set.size(); ++k) {
    out[k] = FindLandmarks(candidates, set[k], scene, heads, options);
  }
  return out;
}

std::string UniqueLandmarkPhrase(const std::vector<std::vector<Landmark>>& landmarks, size_t k) {
  auto has = [&](size_t member, Relation r, const std::string& head) {
    for (const Landmark& l : landmarks[member]) {
      if (!SameObject(l.head, head)) continue;
      for (Relation x : l.relations) {
        if (x == r) return true;
      }
    }
    return false;
  };
  for (Relation r : {Relation::kNextTo, Relation::kOn, Relation::kUnder, Relation::kInFrontOf,
                     Relation::kBehind, Relation::kLeftOf, Relation::kRightOf}) {
    for (const Landmark& l : landmarks[k]) {
      if (!has(k, r, l.head)) continue;
      bool unique = true;
      for (size_t j = 0; j < landmarks.size() && unique; ++j) unique = j == k || !has(j, r, l.head);
      if (unique) return std::string(RelationPhrase(r)) + " the " + l.head;
    }
  }
  return "";
}

OptionNames NameOptions(const std::vector<Candidate>& candidates, const std::vector<int>& set,
                        const std::vector<Region>& scene, const std::string& head,
                        const RelationOptions& options) {
  std::vector<std::vector<Attribute>> shown;
  for (int i : set) shown.push_back(ShownAttributes(candidates[i].attributes));
  std::vector<std::vector<Attribute>> own(set.size());
  for (size_t k = 0; k < set.size(); ++k) {
    for (const Attribute& a : shown[k]) {
      bool shared = true;
      for (size_t j = 0; j < set.size() && shared; ++j) shared = Has(shown[j], a);
      if (!shared) own[k].push_back(a);
    }
  }
  OptionNames names;
  std::map<std::string, std::vector<size_t>> groups;  // Label -> members it does not tell apart.
  std::vector<Box> boxes;
  for (size_t k = 0; k < set.size(); ++k) {
    const std::string h = HeadOf(candidates[set[k]], head);
    std::vector<Attribute> d = Distinguishing(own, k);
    if (d.empty()) d = own[k];
    names.labels.push_back(Phrase(d, h));
    groups[Distinguishing(own, k).empty() ? names.labels.back() : ""].push_back(k);
    boxes.push_back(candidates[set[k]].box);
  }
  for (const auto& [label, members] : groups) {
    if (label.empty()) continue;
    std::vector<Box> group_boxes;
    for (size_t k : members) group_boxes.push_back(boxes[k]);
    std::vector<std::string> pos = PositionPhrases(members.size() > 1 ? group_boxes : boxes);
    for (size_t m = 0; m < members.size(); ++m) {
      names.labels[members[m]] += " " + pos[members.size() > 1 ? m : members[m]];
    }
  }
  const std::vector<std::vector<Landmark>> landmarks = SetLandmarks(candidates, set, scene, options);
  for (size_t k = 0; k < set.size(); ++k) {
    const std::string phrase = UniqueLandmarkPhrase(landmarks, k);
    names.landmark_labels.push_back(
        phrase.empty() ? "" : HeadOf(candidates[set[k]], head) + " " + phrase);
  }
  return names;
}

ArgumentNoun NounOfArgument(const common::AnnotatedPhrase& argument) {
  ArgumentNoun out;
  const std::string head = argument.object_head.empty() ? "object" : argument.object_head;
  const std::string last = head.substr(head.find_last_of(' ') + 1);
  for (const std::string& t : Tokenize(argument.text)) {
    if (t == "my" || t == "our") out.possessive = true;
    if (t != last && Singular(t) == last) out.plural = true;
  }
  std::string noun = head;
  if (out.plural) noun = Plural(head);
  out.noun = JoinAttributes(argument.attributes);
  out.noun = out.noun.empty() ? noun : out.noun + " " + noun;
  return out;
}

std::string DropRepeatedWords(const std::string& text) {
  std::vector<std::string> out;
  for (absl::string_view w : absl::StrSplit(text, ' ', absl::SkipEmpty())) {
    if (!out.empty() && absl::AsciiStrToLower(out.back()) == absl::AsciiStrToLower(w)) continue;
    out.emplace_back(w);
  }
  return absl::StrJoin(out, " ");
}

}  // namespace dialogue
