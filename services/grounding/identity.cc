#include "services/grounding/identity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "absl/container/flat_hash_map.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "lexicon/lexicon.h"
#include "services/grounding/state.h"

namespace grounding {

namespace {

struct Cluster {
  std::vector<int> members;  // Region indices, best first.
  // Other object heads captions on the same box gave it (a captioner unsure of the name).
  std::vector<std::string> other_heads;
  Box box;                   // Union of the members' boxes.
  std::vector<Box> boxes;    // The members' boxes.
  ObjectDescription description;
  float best_score = 0;      // Highest captioner score among the members.
};

// The type words of a description that say something the object's name does
// not: "taxi" in "taxi cab" is dropped when the object is a taxi, "city taxi" in
// "city taxi cab" becomes "city"; an object keeps one type (its best caption's).
std::vector<common::Attribute> UsefulTypes(const std::vector<common::Attribute>& attributes,
                                           const ObjectTerm& object, bool has_type,
                                           const Lexicon& lexicon) {
  std::vector<common::Attribute> out;
  for (common::Attribute a : attributes) {
    if (KindOf(a) == common::AttributeKind::kType) {
      std::vector<std::string> words = absl::StrSplit(a.text, ' ', absl::SkipEmpty());
      while (!words.empty() && lexicon.SameObject(words.back(), object.head)) words.pop_back();
      if (words.empty() || has_type) continue;
      a.text = absl::StrJoin(words, " ");
      has_type = true;
    }
    out.push_back(std::move(a));
  }
  return out;
}

bool HasType(const std::vector<common::Attribute>& attributes) {
  for (const common::Attribute& a : attributes) {
    if (KindOf(a) == common::AttributeKind::kType) return true;
  }
  return false;
}

// The clusters by what they name, so that a region is compared only with the
// clusters of objects its own names: a scene of thousands of distinct captions
// names a few dozen kinds of object, and comparing every region with every
// cluster (NamesObject and AttributesCompatible are string work) took tens of
// seconds at 10,000 regions. NamesObject is asked once per pair of object terms.
class ClusterIndex {
 public:
  explicit ClusterIndex(const Lexicon& lexicon) : lexicon_(lexicon) {}

  // Id of the (object term, group flag) of `d`, which must outlive the index.
  int IdOf(const ObjectDescription& d) {
    std::string key = absl::StrCat(d.group ? "g" : "s", d.object.head, "\x1f", d.object.modifier);
    auto [it, inserted] = ids_.try_emplace(std::move(key), static_cast<int>(terms_.size()));
    if (inserted) {
      terms_.push_back({&d.object, d.group, {}});
    }
    return it->second;
  }
  // Keeps each term's clusters in creation order (a cluster may join a second term).
  void Add(int term, int cluster) {
    std::vector<int>& c = terms_[term].clusters;
    auto at = std::lower_bound(c.begin(), c.end(), cluster);
    if (at == c.end() || *at != cluster) c.insert(at, cluster);
  }

  // The clusters, in creation order, whose description has the group flag of
  // `term` and an object naming it (NamesObject(cluster's object, term's object)).
  void Candidates(int term, std::vector<int>* out) {
    out->clear();
    for (size_t t = 0; t < terms_.size(); ++t) {
      const Term& other = terms_[t];
      if (other.clusters.empty() || other.group != terms_[term].group) continue;
      const uint64_t pair = (static_cast<uint64_t>(t) << 32) | static_cast<uint32_t>(term);
      auto [it, inserted] = names_.try_emplace(pair, false);
      if (inserted) it->second = NamesObject(*other.object, *terms_[term].object, lexicon_);
      if (!it->second) continue;
      // Each term's clusters are in creation order: merge, do not sort.
      const size_t before = out->size();
      out->insert(out->end(), other.clusters.begin(), other.clusters.end());
      std::inplace_merge(out->begin(), out->begin() + before, out->end());
    }
  }

 private:
  struct Term {
    const ObjectTerm* object;
    bool group;
    std::vector<int> clusters;  // Clusters whose description has this term.
  };
  const Lexicon& lexicon_;
  absl::flat_hash_map<std::string, int> ids_;
  std::vector<Term> terms_;                    // By id.
  absl::flat_hash_map<uint64_t, bool> names_;  // (cluster's term, region's term) -> NamesObject.
};

// IoU with a box already described as the object at which a description is the
// same object whatever its colour or material words say.
constexpr float kSamePlace = 0.7f;

// Index of the cluster region `i` belongs to; -1 for a new object. `candidates`:
// ClusterIndex::Candidates for the region (the clusters that could take it).
// The checks are the identity rule's, cheapest first: the boxes overlap, then
// the attributes do not contradict.
int FindCluster(const std::vector<Cluster>& clusters, const std::vector<int>& candidates,
                const Region& region, const ObjectDescription& d, const GroundingParams& p,
                float* overlap) {
  int best = -1;
  *overlap = 0;
  // A box that does not overlap a cluster's union box overlaps none of its
  // members: IoU is 0 and containment at most a rounding error of the union
  // (so the test needs containment >= 0.001), which passes neither threshold.
  // Scenes of thousands of look-alikes side by side need it.
  const bool disjoint_fails = p.containment >= 1e-3f && p.beta >= 0;
  const Box& r = region.box;
  for (int c : candidates) {
    const Cluster& cluster = clusters[c];
    const Box& u = cluster.box;
    if (disjoint_fails && !(std::min(r.x + r.w, u.x + u.w) > std::max(r.x, u.x) &&
                            std::min(r.y + r.h, u.y + u.h) > std::max(r.y, u.y))) {
      continue;
    }
    float inside = 0;
    for (const Box& b : cluster.boxes) inside = std::max(inside, Containment(b, region.box));
    const float iou = IoU(cluster.box, region.box);
    if (!(inside > p.containment) && !(iou > p.beta)) continue;
    const float score = std::max(inside, iou);
    if (!(score > *overlap)) continue;
    // Two things of one name cannot fill the same box: there people gave one
    // object two colours ("grey car", "silver car"), and it keeps both.
    if (!AttributesCompatible(cluster.description.attributes, d.attributes) &&
        std::none_of(cluster.boxes.begin(), cluster.boxes.end(),
                     [&](const Box& b) { return IoU(b, region.box) >= kSamePlace; })) {
      continue;
    }
    *overlap = score;
    best = c;
  }
  return best;
}

// A box to the pixel, as a key: a dense captioner's alternatives for one detection
// share its box exactly.
using BoxKey = std::array<int, 4>;
BoxKey KeyOf(const Box& b) {
  return {static_cast<int>(std::lround(b.x)), static_cast<int>(std::lround(b.y)),
          static_cast<int>(std::lround(b.w)), static_cast<int>(std::lround(b.h))};
}
using ClustersByBox = absl::flat_hash_map<BoxKey, std::vector<int>>;

// The cluster with a member on the same box as `region` (to the pixel) that names
// another object (one detection the captioner was unsure how to name: "a white cow"
// and "a white horse" on one box), attributes compatible; -1 when none. A hash
// lookup: scenes of thousands of distinct captions must not compare every pair.
int FindSameBoxCluster(const std::vector<Cluster>& clusters, const ClustersByBox& by_box,
                       const Region& region, const ObjectDescription& d) {
  auto it = by_box.find(KeyOf(region.box));
  if (it == by_box.end()) return -1;
  for (int c : it->second) {
    const Cluster& cluster = clusters[c];
    if (cluster.description.group != d.group) continue;
    if (AttributesCompatible(cluster.description.attributes, d.attributes)) return c;
  }
  return -1;
}

// Regions between two looks at the Stop (each may be compared with hundreds of clusters).
constexpr size_t kRegionsPerCheck = 128;

absl::StatusOr<std::vector<Cluster>> BuildClusters(
    absl::Span<const Region> regions, absl::Span<const int> order,
    absl::Span<const ObjectDescription> described, absl::Span<const float> sim,
    const GroundingParams& p, const Lexicon& lexicon, const common::Stop& stop,
    std::vector<TraceEntry>* trace) {
  std::vector<Cluster> clusters;
  ClusterIndex index(lexicon);
  ClustersByBox by_box;
  std::vector<int> candidates;
  for (size_t k = 0; k < order.size(); ++k) {
    if (k % kRegionsPerCheck == 0) {
      if (absl::Status s = stop.Check(); !s.ok()) return s;
    }
    const int i = order[k];
    const ObjectDescription& d = described[i];
    if (d.object.empty()) {
      trace->push_back({i, "pruned", -1, sim[i], 0, 0, "names no object"});
      continue;
    }
    const int term = index.IdOf(d);
    index.Candidates(term, &candidates);
    float overlap = 0;
    int c = FindCluster(clusters, candidates, regions[i], d, p, &overlap);
    if (c < 0 && (c = FindSameBoxCluster(clusters, by_box, regions[i], d)) >= 0) {
      // Another name for the same detection: one object whose name is uncertain.
      overlap = 1;
      index.Add(term, c);
      std::vector<std::string>& other = clusters[c].other_heads;
      if (d.object.head != clusters[c].description.object.head &&
          std::find(other.begin(), other.end(), d.object.head) == other.end()) {
        other.push_back(d.object.head);
      }
    }
    if (c < 0) {
      Cluster nc;
      nc.members = {i};
      nc.box = regions[i].box;
      nc.boxes = {regions[i].box};
      nc.description = d;
      nc.description.attributes = UsefulTypes(d.attributes, d.object, false, lexicon);
      nc.best_score = regions[i].score;
      index.Add(term, static_cast<int>(clusters.size()));
      by_box[KeyOf(regions[i].box)].push_back(static_cast<int>(clusters.size()));
      clusters.push_back(std::move(nc));
      continue;
    }
    std::vector<int>& on_box = by_box[KeyOf(regions[i].box)];
    if (std::find(on_box.begin(), on_box.end(), c) == on_box.end()) on_box.push_back(c);
    Cluster& into = clusters[c];
    into.members.push_back(i);
    into.box = UnionBox(into.box, regions[i].box);
    into.boxes.push_back(regions[i].box);
    MergeAttributes(UsefulTypes(d.attributes, into.description.object,
                                HasType(into.description.attributes), lexicon),
                    &into.description.attributes);
    into.best_score = std::max(into.best_score, regions[i].score);
    trace->push_back({i, "merged", -1, sim[i], overlap, 0,
                      absl::StrCat("'", regions[i].caption.text, "' is the same object as '",
                                   regions[into.members[0]].caption.text, "'")});
  }
  return clusters;
}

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
  return out;
}

}  // namespace grounding
