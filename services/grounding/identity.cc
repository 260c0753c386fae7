#include "services/grounding/identity.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "lexicon/lexicon.h"
#include "services/grounding/state.h"

namespace grounding {

namespace {

struct Cluster {
  std::vector<int> members;  // Region indices, best first.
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

// Index of the cluster region `i` belongs to; -1 for a new object.
int FindCluster(const std::vector<Cluster>& clusters, const Region& region,
                const ObjectDescription& d, const GroundingParams& p, const Lexicon& lexicon,
                float* overlap) {
  int best = -1;
  *overlap = 0;
  for (size_t c = 0; c < clusters.size(); ++c) {
    const ObjectDescription& cd = clusters[c].description;
    if (cd.group != d.group || !NamesObject(cd.object, d.object, lexicon)) continue;
    if (!AttributesCompatible(cd.attributes, d.attributes)) continue;
    float inside = 0;
    for (const Box& b : clusters[c].boxes) inside = std::max(inside, Containment(b, region.box));
    const float iou = IoU(clusters[c].box, region.box);
    if (!(inside > p.containment) && !(iou > p.beta)) continue;
    const float score = std::max(inside, iou);
    if (score > *overlap) {
      *overlap = score;
      best = static_cast<int>(c);
    }
  }
  return best;
}

std::vector<Cluster> BuildClusters(absl::Span<const Region> regions, absl::Span<const int> order,
                             absl::Span<const ObjectDescription> described,
                             absl::Span<const float> sim, const GroundingParams& p,
                             const Lexicon& lexicon, std::vector<TraceEntry>* trace) {
  std::vector<Cluster> clusters;
  for (int i : order) {
    const ObjectDescription& d = described[i];
    if (d.object.empty()) {
      trace->push_back({i, "pruned", -1, sim[i], 0, 0, "names no object"});
      continue;
    }
    float overlap = 0;
    const int c = FindCluster(clusters, regions[i], d, p, lexicon, &overlap);
    if (c < 0) {
      Cluster nc;
      nc.members = {i};
      nc.box = regions[i].box;
      nc.boxes = {regions[i].box};
      nc.description = d;
      nc.description.attributes = UsefulTypes(d.attributes, d.object, false, lexicon);
      nc.best_score = regions[i].score;
      clusters.push_back(std::move(nc));
      continue;
    }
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
  cand.caption = c.members.size() == 1 ? regions[c.members[0]].caption.text
                                       : CandidateCaption(cand.attributes, c.description.object);
  return cand;
}

void AddCandidate(const Cluster& c, absl::Span<const Region> regions, absl::Span<const float> sim,
                  bool names, const char* action, ObjectsResult* out,
                  std::vector<TraceEntry>* trace) {
  const int index = static_cast<int>(out->candidates.size());
  const int first = c.members[0];
  out->candidates.push_back(ToCandidate(c, regions, sim));
  out->candidates.back().matches_argument = names;
  if (names) out->matching.push_back(index);
  for (TraceEntry& e : *trace) {
    if (e.action == "merged" &&
        std::find(c.members.begin(), c.members.end(), e.region_index) != c.members.end()) {
      e.into_candidate = index;
    }
  }
  trace->push_back({first, action, index, sim[first], 0, 0,
                    absl::StrCat("'", regions[first].caption.text, "' (", c.members.size(),
                                 c.members.size() == 1 ? " caption)" : " captions)")});
}

// 2: the argument's noun or a listed synonym of it; 1: a related noun (a
// hypernym, a WordNet synonym); 0: another object.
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

}  // namespace

ObjectsResult IdentifyObjects(absl::Span<const Region> regions, absl::Span<const int> order,
                              absl::Span<const ObjectDescription> described,
                              absl::Span<const float> sim, const ObjectTerm& arg_object,
                              const GroundingParams& params, const Lexicon& lexicon,
                              std::vector<TraceEntry>* trace) {
  const std::vector<Cluster> clusters =
      BuildClusters(regions, order, described, sim, params, lexicon, trace);
  // The closest name wins: when some object is called what the argument says
  // (or a listed synonym), objects only related to it (a purse for "the bag")
  // are other objects.
  int best_level = 1;
  for (const Cluster& c : clusters) {
    best_level = std::max(best_level, NameLevel(arg_object, c.description.object, lexicon));
  }
  ObjectsResult out;
  // Singles first; a group naming the argument is added only when it says
  // more than they do.
  std::vector<const Cluster*> groups;
  for (const Cluster& c : clusters) {
    const int first = c.members[0];
    if (c.members.size() == 1 && c.best_score < params.min_score) {
      trace->push_back({first, "pruned", -1, sim[first], 0, 0,
                        absl::StrCat("only caption of its object and score ", c.best_score,
                                     " < min_score ", params.min_score)});
      continue;
    }
    const bool names = NameLevel(arg_object, c.description.object, lexicon) == best_level;
    if (c.description.group) {
      if (names) groups.push_back(&c);
      continue;  // Groups are evidence, not objects.
    }
    AddCandidate(c, regions, sim, names, "kept", &out, trace);
  }
  // "Two chairs" when one chair or none is described on its own: there are
  // several, and nothing tells the undescribed ones apart.
  if (out.matching.size() < 2 && !groups.empty()) {
    const bool none = out.matching.empty();
    AddCandidate(*groups[0], regions, sim, true, "group", &out, trace);
    // The group's other members are undescribed: as far as the captions say they
    // look like the one described alone, unless the group contradicts it.
    Candidate& group = out.candidates.back();
    if (!none && AttributesCompatible(out.candidates[out.matching[0]].attributes, group.attributes)) {
      group.attributes = out.candidates[out.matching[0]].attributes;
    }
    if (none) out.matching.push_back(out.matching.back());
  }
  return out;
}

}  // namespace grounding
