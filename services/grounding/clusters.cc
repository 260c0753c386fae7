#include "services/grounding/clusters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "services/grounding/matching.h"
#include "services/grounding/state.h"

namespace grounding {

namespace {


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

// Whether two clusters' own boxes say they are one object: some box of one and
// some box of the other overlap as two descriptions of one thing do (IoU >
// beta). A large box around several things (containment only) does not join
// two clusters: it would chain look-alikes side by side into one.
bool BoxesJoin(const Cluster& a, const Cluster& b, const GroundingParams& p) {
  for (const Box& x : a.boxes) {
    for (const Box& y : b.boxes) {
      if (IoU(x, y) > p.beta) return true;
    }
  }
  return false;
}

// The second pass: captions taken best first can open two clusters for one
// object ("fence is next to the building" and "green fence is near the
// building", boxes that barely touch) that later captions of each ("green fence
// next to the building" twice, on one place) show to be one. Joins, until none
// is left, clusters of one name (and group flag) whose boxes join and whose
// attributes do not contradict (or that fill the same place); the later
// cluster goes into the earlier. Clusters sorted by left edge, so a scene of
// thousands of look-alikes side by side compares only neighbours.
absl::Status JoinSplitClusters(absl::Span<const Region> regions, absl::Span<const float> sim,
                               const GroundingParams& p, const Lexicon& lexicon,
                               const common::Stop& stop, std::vector<Cluster>* clusters,
                               std::vector<TraceEntry>* trace) {
  if (!(p.beta >= 0) || clusters->size() < 2) return absl::OkStatus();
  std::vector<bool> gone(clusters->size(), false);
  std::vector<int> by_x(clusters->size());
  for (size_t i = 0; i < by_x.size(); ++i) by_x[i] = static_cast<int>(i);
  absl::flat_hash_map<uint64_t, bool> names;  // (cluster, cluster) -> NamesObject.
  // The last pass in which each cluster took another in (0: none). A pair of
  // clusters neither of which changed since the previous pass began was
  // compared in it as it is now and did not join: it is not compared again.
  // (Boxes only grow, so the sweep still reaches every pair that overlaps.)
  std::vector<int> changed_in(clusters->size(), 0);
  int pass = 0;
  for (bool joined = true; joined;) {
    joined = false;
    ++pass;
    std::sort(by_x.begin(), by_x.end(),
              [&](int a, int b) { return (*clusters)[a].box.x < (*clusters)[b].box.x; });
    for (size_t s = 0; s < by_x.size(); ++s) {
      if (s % kRegionsPerCheck == 0) {
        if (absl::Status status = stop.Check(); !status.ok()) return status;
      }
      if (gone[by_x[s]]) continue;
      for (size_t t = s + 1; t < by_x.size() && !gone[by_x[s]]; ++t) {
        const Cluster& a = (*clusters)[by_x[s]];
        const Cluster& b = (*clusters)[by_x[t]];
        if (b.box.x >= a.box.x + a.box.w) break;  // No later one overlaps a.
        if (gone[by_x[t]] || a.description.group || b.description.group) continue;
        if (changed_in[by_x[s]] < pass - 1 && changed_in[by_x[t]] < pass - 1) continue;
        const int first = std::min(by_x[s], by_x[t]), later = std::max(by_x[s], by_x[t]);
        Cluster& into = (*clusters)[first];
        const Cluster& from = (*clusters)[later];
        if (!BoxesJoin(into, from, p)) continue;
        const uint64_t pair = (static_cast<uint64_t>(first) << 32) | static_cast<uint32_t>(later);
        auto [it, inserted] = names.try_emplace(pair, false);
        if (inserted) {
          it->second = NamesObject(into.description.object, from.description.object, lexicon);
        }
        if (!it->second) continue;
        const bool same_place = std::any_of(into.boxes.begin(), into.boxes.end(), [&](const Box& x) {
          return std::any_of(from.boxes.begin(), from.boxes.end(),
                             [&](const Box& y) { return IoU(x, y) >= kSamePlace; });
        });
        if (!same_place && !AttributesCompatible(into.description.attributes, from.description.attributes)) {
          continue;
        }
        trace->push_back({from.members[0], "merged", -1, 0, 0, 0,
                          absl::StrCat("'", regions[from.members[0]].caption.text,
                                       "' is the same object as '",
                                       regions[into.members[0]].caption.text,
                                       "' (later captions of both are on one place)")});
        into.members.insert(into.members.end(), from.members.begin(), from.members.end());
        std::stable_sort(into.members.begin(), into.members.end(),
                         [&](int x, int y) { return sim[x] > sim[y]; });  // Best first.
        into.boxes.insert(into.boxes.end(), from.boxes.begin(), from.boxes.end());
        into.box = UnionBox(into.box, from.box);
        MergeAttributes(UsefulTypes(from.description.attributes, into.description.object,
                                    HasType(into.description.attributes), lexicon),
                        &into.description.attributes);
        for (const std::string& h : from.other_heads) {
          if (std::find(into.other_heads.begin(), into.other_heads.end(), h) == into.other_heads.end()) {
            into.other_heads.push_back(h);
          }
        }
        into.best_score = std::max(into.best_score, from.best_score);
        gone[later] = true;
        changed_in[first] = pass;
        joined = true;
      }
    }
  }
  std::vector<Cluster> kept;
  for (size_t i = 0; i < clusters->size(); ++i) {
    if (!gone[i]) kept.push_back(std::move((*clusters)[i]));
  }
  *clusters = std::move(kept);
  return absl::OkStatus();
}

}  // namespace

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
  if (absl::Status s = JoinSplitClusters(regions, sim, p, lexicon, stop, &clusters, trace); !s.ok()) {
    return s;
  }
  return clusters;
}


}  // namespace grounding
