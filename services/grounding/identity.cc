#include "services/grounding/identity.h"

#include <algorithm>
#include <string>

#include "absl/container/flat_hash_map.h"

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "lexicon/lexicon.h"
#include "services/grounding/clusters.h"
#include "services/grounding/state.h"

namespace grounding {

namespace {

Candidate ToCandidate(const Cluster& c, absl::Span<const Region> regions,
                      absl::Span<const float> sim) {
  Candidate cand;
  cand.box = c.box;
  cand.object_head = c.description.object.head;
  cand.attributes = c.description.attributes;
  cand.score = sim[c.members[0]];
  cand.region_indices = c.members;
  cand.other_heads = c.other_heads;
  cand.caption = c.members.size() == 1 ? regions[c.members[0]].caption.text
                                       : CandidateCaption(cand.attributes, c.description.object);
  return cand;
}

// Region index -> the trace's "merged" entries for it.
using MergedEntries = absl::flat_hash_map<int, std::vector<size_t>>;

MergedEntries FindMergedEntries(const std::vector<TraceEntry>& trace) {
  MergedEntries out;
  for (size_t e = 0; e < trace.size(); ++e) {
    if (trace[e].action == "merged") out[trace[e].region_index].push_back(e);
  }
  return out;
}

// `merged`: FindMergedEntries of `trace`, whose "merged" entries of c's members
// get the new candidate's index.
void AddCandidate(const Cluster& c, absl::Span<const Region> regions, absl::Span<const float> sim,
                  bool names, const char* action, const MergedEntries& merged, ObjectsResult* out,
                  std::vector<TraceEntry>* trace) {
  const int index = static_cast<int>(out->candidates.size());
  const int first = c.members[0];
  out->candidates.push_back(ToCandidate(c, regions, sim));
  out->candidates.back().matches_argument = names;
  if (names) out->matching.push_back(index);
  for (int m : c.members) {
    auto it = merged.find(m);
    if (it == merged.end()) continue;
    for (size_t e : it->second) (*trace)[e].into_candidate = index;
  }
  trace->push_back({first, action, index, sim[first], 0, 0,
                    absl::StrCat("'", regions[first].caption.text, "' (", c.members.size(),
                                 c.members.size() == 1 ? " caption)" : " captions)")});
}

// What a group caption says of its members ("the stoplights are all red", "the
// pots are white") is said of each object inside its box: a value of a kind
// the object's own captions leave unsaid is added (traced), so that one member
// described as red and one described bare are not "told apart" by silence.
void ApplyGroupAttributes(const std::vector<const Cluster*>& groups, absl::Span<const Region> regions,
                          const GroundingParams& p, ObjectsResult* out,
                          std::vector<TraceEntry>* trace) {
  for (int index : out->matching) {
    Candidate& cand = out->candidates[index];
    for (const Cluster* g : groups) {
      if (!(Containment(g->box, cand.box) > p.containment)) continue;
      if (!AttributesCompatible(cand.attributes, g->description.attributes)) continue;
      for (const common::Attribute& a : g->description.attributes) {
        const common::AttributeKind kind = KindOf(a);
        if (kind == common::AttributeKind::kType) continue;
        bool said = false;
        for (const common::Attribute& b : cand.attributes) said |= KindOf(b) == kind;
        if (said) continue;
        cand.attributes.push_back(a);
        trace->push_back({g->members[0], "group", index, 0, 0, 0,
                          absl::StrCat("'", a.text, "' said of the group '",
                                       regions[g->members[0]].caption.text, "' it is in")});
      }
    }
  }
}

// A group caption on the place of one object described alone ("a women
// walking" on the woman's box: IoU >= kSamePlace with most of its boxes) is
// that object said in the plural, not evidence of several: several things
// cannot fill one thing's box. Its attributes join the object's when they do
// not contradict them; it is dropped from `groups` (traced "merged").
void AbsorbPluralsOfOne(std::vector<const Cluster*>* groups,
                        const std::vector<const Cluster*>& by_candidate,
                        absl::Span<const Region> regions, ObjectsResult* out,
                        std::vector<TraceEntry>* trace) {
  // On the place most of the object's own boxes agree on: one loose box ("one
  // table has a book" framing the whole room) does not make the object's place.
  auto same_place = [](const Cluster& group, const Cluster& object) {
    size_t on = 0;
    for (const Box& y : object.boxes) {
      for (const Box& x : group.boxes) {
        if (IoU(x, y) >= kSamePlace) {
          ++on;
          break;
        }
      }
    }
    return 2 * on > object.boxes.size();
  };
  std::vector<const Cluster*> kept;
  for (const Cluster* g : *groups) {
    int into = -1;
    for (int index : out->matching) {
      if (same_place(*g, *by_candidate[index])) {
        into = index;
        break;
      }
    }
    if (into < 0) {
      kept.push_back(g);
      continue;
    }
    Candidate& cand = out->candidates[into];
    if (AttributesCompatible(cand.attributes, g->description.attributes)) {
      MergeAttributes(g->description.attributes, &cand.attributes);
    }
    for (int m : g->members) {
      trace->push_back({m, "merged", into, 0, 0, 0,
                        absl::StrCat("'", regions[m].caption.text,
                                     "' is plural but on the place of one object: '",
                                     cand.caption, "'")});
    }
  }
  *groups = std::move(kept);
}

// A candidate whose whole name is another name of the argument's ("street
// lamp" for "the lamp post", one synonym group of the shared lexicon) has the
// argument's type and name: its own modifier does not contradict the asked one.
void TakeArgumentType(const ObjectTerm& arg, const std::vector<const Cluster*>& by_candidate,
                      const Lexicon& lexicon, ObjectsResult* out) {
  if (arg.modifier.empty()) return;
  const std::string arg_full = arg.modifier + "_" + arg.head;
  for (int index : out->matching) {
    const ObjectTerm& o = by_candidate[index]->description.object;
    if (o.modifier.empty()) continue;
    const std::string full = o.modifier + "_" + o.head;
    if (full == arg_full || !lexicon.SameName(arg_full, full)) continue;
    Candidate& cand = out->candidates[index];
    std::vector<common::Attribute>& attributes = cand.attributes;
    attributes.erase(std::remove_if(attributes.begin(), attributes.end(),
                                    [](const common::Attribute& a) {
                                      return KindOf(a) == common::AttributeKind::kType;
                                    }),
                     attributes.end());
    attributes.insert(attributes.begin(), {absl::StrReplaceAll(arg.modifier, {{"_", " "}}),
                                           common::AttributeKind::kType});
    // Called by the argument's name: "a tall lamp post", not "a tall lamp lamp".
    cand.object_head = arg.head;
    if (cand.region_indices.size() > 1) cand.caption = CandidateCaption(attributes, arg);
  }
}

// A closed compound under the argument's name ("teaspoon", "tablespoon" for
// "the spoon"; "armchair" for "the chair") says its type in its own name, as
// "steak knife" does with two words: the part before the argument's head is
// its type, so a teaspoon and a tablespoon are told apart (AA), two teaspoons
// are not (AOA). A candidate that already has a type keeps it.
void ClosedCompoundTypes(const ObjectTerm& arg, ObjectsResult* out) {
  for (int index : out->matching) {
    Candidate& cand = out->candidates[index];
    const std::string& head = cand.object_head;
    if (head.size() < arg.head.size() + 2 || !absl::EndsWith(head, arg.head)) continue;
    if (std::any_of(cand.attributes.begin(), cand.attributes.end(), [](const common::Attribute& a) {
          return KindOf(a) == common::AttributeKind::kType;
        })) {
      continue;
    }
    std::string type = head.substr(0, head.size() - arg.head.size());
    while (!type.empty() && (type.back() == '_' || type.back() == '-')) type.pop_back();
    if (type.size() < 2) continue;
    cand.attributes.insert(cand.attributes.begin(),
                           {absl::StrReplaceAll(type, {{"_", " "}}), common::AttributeKind::kType});
  }
}

}  // namespace

absl::StatusOr<ObjectsResult> IdentifyObjects(absl::Span<const Region> regions,
                                              absl::Span<const int> order,
                                              absl::Span<const ObjectDescription> described,
                                              absl::Span<const float> sim,
                                              const ObjectTerm& arg_object,
                                              const GroundingParams& params,
                                              const Lexicon& lexicon,
                                              std::vector<TraceEntry>* trace,
                                              const common::Stop& stop) {
  absl::StatusOr<std::vector<Cluster>> built =
      BuildClusters(regions, order, described, sim, params, lexicon, stop, trace);
  if (!built.ok()) return built.status();
  const std::vector<Cluster>& clusters = *built;
  // The closest name wins: when some object is called what the argument says
  // (or a listed synonym), objects only related to it (a purse for "the bag")
  // are other objects.
  // NameLevel once per object term (it stems both heads through the lexicon).
  absl::flat_hash_map<std::string, int> levels;
  auto level = [&](const ObjectTerm& o) {
    auto [it, inserted] = levels.try_emplace(absl::StrCat(o.head, "\x1f", o.modifier), 0);
    if (inserted) it->second = NameLevel(arg_object, o, lexicon);
    return it->second;
  };
  int best_level = 1;
  for (const Cluster& c : clusters) best_level = std::max(best_level, level(c.description.object));
  const MergedEntries merged = FindMergedEntries(*trace);
  ObjectsResult out;
  // Singles first; a group naming the argument is added only when it says
  // more than they do.
  std::vector<const Cluster*> groups;
  std::vector<const Cluster*> by_candidate;  // The cluster of each candidate.
  for (const Cluster& c : clusters) {
    const int first = c.members[0];
    if (c.members.size() == 1 && c.best_score < params.min_score) {
      trace->push_back({first, "pruned", -1, sim[first], 0, 0,
                        absl::StrCat("only caption of its object and score ", c.best_score,
                                     " < min_score ", params.min_score)});
      continue;
    }
    const bool names = level(c.description.object) == best_level;
    if (c.description.group) {
      if (names) groups.push_back(&c);
      continue;  // Groups are evidence, not objects.
    }
    AddCandidate(c, regions, sim, names, "kept", merged, &out, trace);
    by_candidate.push_back(&c);
  }
  AbsorbPluralsOfOne(&groups, by_candidate, regions, &out, trace);
  ApplyGroupAttributes(groups, regions, params, &out, trace);
  // "Two chairs" when one chair or none is described on its own: there are
  // several, and nothing tells the undescribed ones apart.
  if (out.matching.size() < 2 && !groups.empty()) {
    const bool none = out.matching.empty();
    AddCandidate(*groups[0], regions, sim, true, "group", merged, &out, trace);
    by_candidate.push_back(groups[0]);
    // The group's other members are undescribed: as far as the captions say they
    // look like the one described alone, unless the group contradicts it.
    Candidate& group = out.candidates.back();
    if (!none && AttributesCompatible(out.candidates[out.matching[0]].attributes, group.attributes)) {
      group.attributes = out.candidates[out.matching[0]].attributes;
    }
    if (none) out.matching.push_back(out.matching.back());
  }
  TakeArgumentType(arg_object, by_candidate, lexicon, &out);
  ClosedCompoundTypes(arg_object, &out);
  return out;
}

}  // namespace grounding
