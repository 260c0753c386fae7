#include "services/dialogue/option_labels.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"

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

std::string Phrase(const std::vector<Attribute>& attrs, const std::string& head) {
  const std::string joined = JoinAttributes(attrs);
  return joined.empty() ? head : joined + " " + head;
}

// One option's attributes with their canonical keys, computed once.
struct Member {
  std::vector<Attribute> own;       // Shown attributes not shared by every member.
  std::vector<std::string> keys;    // Canonical form of each of `own`.
  std::string set_key;              // AttributeSetKey(own).
};

// The fewest own attributes that no other member has (`members_with` counts
// the members having each key): one attribute (types last), else all of them
// when that set is unique (`set_count`); empty when none tells it apart.
std::vector<Attribute> Distinguishing(const Member& m, const std::map<std::string, int>& members_with,
                                      const std::map<std::string, int>& set_count) {
  for (bool types : {false, true}) {
    for (size_t i = 0; i < m.own.size(); ++i) {
      if ((m.own[i].kind == AttributeKind::kType) != types) continue;
      if (members_with.at(m.keys[i]) == 1) return {m.own[i]};
    }
  }
  return set_count.at(m.set_key) == 1 ? m.own : std::vector<Attribute>();
}

std::string HeadOf(const Candidate& c, const std::string& fallback) {
  return c.object_head.empty() ? fallback : c.object_head;
}

}  // namespace

std::vector<Attribute> ShownAttributes(const std::vector<Attribute>& attributes) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  std::vector<std::string> keys;
  std::vector<bool> colour;
  for (const Attribute& a : attributes) {
    keys.push_back(Key(a));
    colour.push_back(lex.KindOf(a.text) == AttributeKind::kColour);
  }
  std::vector<Attribute> out;
  std::set<std::string> shown;
  bool colour_shown = false;
  for (size_t i = 0; i < attributes.size(); ++i) {
    if (shown.count(keys[i])) continue;
    if (colour[i]) {
      bool covered = false;
      for (size_t j = 0; j < attributes.size() && !covered; ++j) {
        covered = j != i && colour[j] && keys[j] != keys[i] &&
                  lex.AttributeMatches(attributes[i].text, attributes[j].text);
      }
      if (covered || colour_shown) continue;
      colour_shown = true;
    }
    shown.insert(keys[i]);
    out.push_back(attributes[i]);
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

namespace {

// UniqueLandmarkPhrase over a whole set at once. has(member, r, head) reads only
// the member's landmarks that carry r (a few near ones, while a member has a
// landmark for every unmerged region of the scene), and SameObject is asked once
// per pair of heads: the plain loops cost members^2 x landmarks^2 lexicon calls,
// minutes on a scene of thousands of regions.
class LandmarkIndex {
 public:
  explicit LandmarkIndex(const std::vector<std::vector<Landmark>>& landmarks)
      : landmarks_(landmarks), ids_(landmarks.size()), with_(landmarks.size()) {
    for (size_t m = 0; m < landmarks.size(); ++m) {
      for (const Landmark& l : landmarks[m]) {
        const int id = heads_.try_emplace(l.head, static_cast<int>(heads_.size())).first->second;
        ids_[m].push_back(id);
        for (Relation x : l.relations) {
          std::vector<int>& heads = with_[m][static_cast<int>(x)];
          if (std::find(heads.begin(), heads.end(), id) == heads.end()) heads.push_back(id);
        }
      }
    }
    names_.resize(heads_.size());
    for (const auto& [head, id] : heads_) names_[static_cast<size_t>(id)] = head;
    tried_.assign(heads_.size(), -1);
  }

  std::string Phrase(size_t k) {
    for (Relation r : {Relation::kNextTo, Relation::kOn, Relation::kUnder, Relation::kInFrontOf,
                       Relation::kBehind, Relation::kLeftOf, Relation::kRightOf}) {
      ++round_;  // has() depends on the head only: each head is tried once per relation.
      for (int id : ids_[k]) {
        if (tried_[static_cast<size_t>(id)] == round_) continue;
        tried_[static_cast<size_t>(id)] = round_;
        if (!Has(k, r, id)) continue;
        bool unique = true;
        for (size_t j = 0; j < landmarks_.size() && unique; ++j) unique = j == k || !Has(j, r, id);
        if (unique) return std::string(RelationPhrase(r)) + " the " + std::string(names_[id]);
      }
    }
    return "";
  }

 private:
  static constexpr int kRelations = static_cast<int>(Relation::kBetween) + 1;

  // Some landmark of `member` with a head naming the same object as head `id` carries r.
  bool Has(size_t member, Relation r, int id) {
    for (int h : with_[member][static_cast<int>(r)]) {
      if (Same(h, id)) return true;
    }
    return false;
  }
  bool Same(int a, int b) {
    auto [it, inserted] =
        same_.try_emplace((static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b), false);
    if (inserted) it->second = SameObject(std::string(names_[a]), std::string(names_[b]));
    return it->second;
  }

  const std::vector<std::vector<Landmark>>& landmarks_;
  // Each distinct head once (views into landmarks_), by id.
  absl::flat_hash_map<absl::string_view, int> heads_;
  std::vector<absl::string_view> names_;
  // Per member: the head id of each of its landmarks; per relation: the distinct
  // head ids of its landmarks carrying it.
  std::vector<std::vector<int>> ids_;
  std::vector<std::array<std::vector<int>, kRelations>> with_;
  // SameObject per ordered pair of head ids; the round each head was last tried in.
  absl::flat_hash_map<uint64_t, bool> same_;
  std::vector<int> tried_;
  int round_ = 0;
};

}  // namespace

std::string UniqueLandmarkPhrase(const std::vector<std::vector<Landmark>>& landmarks, size_t k) {
  return LandmarkIndex(landmarks).Phrase(k);
}

OptionNames NameOptions(const std::vector<Candidate>& candidates, const std::vector<int>& set,
                        const std::vector<Region>& scene, const std::string& head,
                        const RelationOptions& options) {
  // Each member's shown attributes, keyed once; how many members show each key.
  std::vector<std::vector<std::pair<Attribute, std::string>>> shown;
  std::map<std::string, int> members_with;
  for (int i : set) {
    std::set<std::string> seen;
    shown.emplace_back();
    for (const Attribute& a : ShownAttributes(candidates[i].attributes)) {
      shown.back().push_back({a, Key(a)});
      if (seen.insert(shown.back().back().second).second) ++members_with[shown.back().back().second];
    }
  }
  std::vector<Member> members(set.size());
  std::map<std::string, int> set_count;
  for (size_t k = 0; k < set.size(); ++k) {
    for (const auto& [a, key] : shown[k]) {
      if (members_with[key] == static_cast<int>(set.size())) continue;  // Shared by all.
      members[k].own.push_back(a);
      members[k].keys.push_back(key);
    }
    members[k].set_key = lexicon::Lexicon::Get().AttributeSetKey(members[k].own);
    ++set_count[members[k].set_key];
  }
  OptionNames names;
  std::map<std::string, std::vector<size_t>> groups;  // Label -> members it does not tell apart.
  std::vector<Box> boxes;
  for (size_t k = 0; k < set.size(); ++k) {
    const std::string h = HeadOf(candidates[set[k]], head);
    const std::vector<Attribute> d = Distinguishing(members[k], members_with, set_count);
    names.labels.push_back(Phrase(d.empty() ? members[k].own : d, h));
    groups[d.empty() ? names.labels.back() : ""].push_back(k);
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
  LandmarkIndex index(landmarks);
  for (size_t k = 0; k < set.size(); ++k) {
    const std::string phrase = index.Phrase(k);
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
  // "the glass glass": an attribute read from the head's own word is said once.
  out.noun = DropRepeatedWords(out.noun.empty() ? noun : out.noun + " " + noun);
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
