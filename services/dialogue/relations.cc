#include "services/dialogue/relations.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "absl/container/flat_hash_map.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

struct Names {
  Relation relation;
  const char* name;
  const char* phrase;
};

constexpr Names kNames[] = {
    {Relation::kNextTo, "next_to", "next to"},
    {Relation::kLeftOf, "left_of", "on the left of"},
    {Relation::kRightOf, "right_of", "on the right of"},
    {Relation::kOn, "on", "on"},
    {Relation::kUnder, "under", "under"},
    {Relation::kInFrontOf, "in_front_of", "in front of"},
    {Relation::kBehind, "behind", "behind"},
    {Relation::kNear, "near", "near"},
    {Relation::kBetween, "between", "between"},
};

// Thresholds are compared with this slack (pixels) so that a value exactly at
// a limit counts as inside despite float rounding (0.3f x 100 > 30).
constexpr float kSlack = 1e-3f;

float Right(const Box& b) { return b.x + b.w; }
float CenterY(const Box& b) { return b.y + b.h / 2; }
float OverlapX(const Box& a, const Box& b) {
  return std::max(0.0f, std::min(Right(a), Right(b)) - std::max(a.x, b.x));
}
float OverlapY(const Box& a, const Box& b) {
  return std::max(0.0f, std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y));
}
float GapX(const Box& a, const Box& b) {
  return std::max(0.0f, std::max(a.x, b.x) - std::min(Right(a), Right(b)));
}
float GapY(const Box& a, const Box& b) {
  return std::max(0.0f, std::max(a.y, b.y) - std::min(a.bottom(), b.bottom()));
}

bool Sideways(const Box& s, const Box& l, const RelationOptions& o) {
  return OverlapY(s, l) + kSlack >= o.min_side_overlap * std::min(s.h, l.h) &&
         OverlapX(s, l) < 0.5f * std::min(s.w, l.w);
}

bool SideOf(const Box& s, const Box& l, bool left) {
  const float dx = std::fabs(s.center_x() - l.center_x());
  const float dy = std::fabs(CenterY(s) - CenterY(l));
  const bool beyond = left ? s.center_x() < l.x : s.center_x() > Right(l);
  return beyond && dx >= dy;
}

// A flat support seen from above or at an angle (a tray, a clipboard, a
// board): the thing lying on it shows inside its box, wholly, and is much
// smaller than it.
bool LiesOn(const Box& s, const Box& l) {
  const float inside = OverlapX(s, l) * OverlapY(s, l);
  return inside + kSlack >= 0.9f * s.w * s.h && s.w * s.h <= 0.25f * l.w * l.h;
}

bool On(const Box& s, const Box& l, const RelationOptions& o) {
  return (OverlapX(s, l) + kSlack >= o.min_stack_overlap * s.w && CenterY(s) < CenterY(l) &&
          s.bottom() + kSlack >= l.y - o.on_bottom_tolerance * s.h &&
          s.bottom() <= l.y + o.on_max_sink * l.h + kSlack) ||
         LiesOn(s, l);
}

}  // namespace

const char* RelationName(Relation relation) {
  for (const Names& n : kNames) {
    if (n.relation == relation) return n.name;
  }
  return "";
}

const char* RelationPhrase(Relation relation) {
  for (const Names& n : kNames) {
    if (n.relation == relation) return n.phrase;
  }
  return "";
}

bool ParseRelation(const std::string& name, Relation* out) {
  for (const Names& n : kNames) {
    if (name == n.name) {
      *out = n.relation;
      return true;
    }
  }
  return false;
}

bool HasRelation(const Box& s, const Box& l, Relation relation, const RelationOptions& o) {
  switch (relation) {
    case Relation::kNextTo:
      return Sideways(s, l, o) && GapX(s, l) <= o.next_to_max_gap * (s.w + l.w) / 2 + kSlack;
    case Relation::kLeftOf: return SideOf(s, l, /*left=*/true);
    case Relation::kRightOf: return SideOf(s, l, /*left=*/false);
    case Relation::kOn: return On(s, l, o);
    case Relation::kUnder:
      return OverlapX(s, l) + kSlack >= o.min_stack_overlap * s.w && s.y >= CenterY(l);
    case Relation::kInFrontOf:
      return OverlapX(s, l) + kSlack >= o.min_depth_overlap * std::min(s.w, l.w) &&
             s.bottom() > l.bottom() && GapY(s, l) == 0;
    case Relation::kBehind:
      return OverlapX(s, l) + kSlack >= o.min_depth_overlap * std::min(s.w, l.w) &&
             s.bottom() < l.bottom() && (OverlapY(s, l) > 0 || GapY(s, l) <= 0.5f * s.h) &&
             !On(s, l, o);  // Farther back shows higher up, perhaps a little apart.
    case Relation::kNear: {
      const float gap = std::hypot(GapX(s, l), GapY(s, l));
      return gap <= o.near_max_gap * (s.w + s.h + l.w + l.h) / 4 + kSlack;
    }
    case Relation::kBetween: return false;
  }
  return false;
}

float BoxDistance(const Box& a, const Box& b) {
  return std::hypot(GapX(a, b), GapY(a, b)) +
         0.01f * std::hypot(a.center_x() - b.center_x(), CenterY(a) - CenterY(b));
}

bool IsBetween(const Box& s, const Box& a, const Box& b) {
  const float cx = s.center_x(), cy = CenterY(s);
  const bool along_x = std::min(a.center_x(), b.center_x()) < cx &&
                       cx < std::max(a.center_x(), b.center_x()) && OverlapY(s, a) > 0 &&
                       OverlapY(s, b) > 0;
  const bool along_y = std::min(CenterY(a), CenterY(b)) < cy &&
                       cy < std::max(CenterY(a), CenterY(b)) && OverlapX(s, a) > 0 &&
                       OverlapX(s, b) > 0;
  return along_x || along_y;
}

std::vector<std::string> RegionHeads(const std::vector<Region>& scene) {
  std::vector<std::string> heads;
  heads.reserve(scene.size());
  for (const Region& r : scene) heads.push_back(ReadCaption(r.caption)->description.object_head);
  return heads;
}

std::vector<Landmark> FindLandmarks(const std::vector<Candidate>& candidates, int c,
                                    const std::vector<Region>& scene,
                                    const std::vector<std::string>& heads,
                                    const RelationOptions& options) {
  std::vector<bool> merged(scene.size(), false);
  for (const Candidate& k : candidates) {
    for (int i : k.region_indices) {
      if (i >= 0 && static_cast<size_t>(i) < merged.size()) merged[i] = true;
    }
  }
  const Candidate& subject = candidates[c];
  // SameObject with the subject's head, once per distinct head (a scene of
  // thousands of regions names a few dozen kinds of object).
  absl::flat_hash_map<std::string, bool> same_as_subject;
  std::vector<Landmark> out;
  for (size_t r = 0; r < scene.size(); ++r) {
    if (merged[r]) continue;
    Landmark l;
    l.region = static_cast<int>(r);
    l.head = r < heads.size() ? heads[r] : "";
    if (l.head.empty()) continue;
    if (!subject.object_head.empty()) {
      auto [it, inserted] = same_as_subject.try_emplace(l.head, false);
      if (inserted) it->second = SameObject(l.head, subject.object_head);
      if (it->second) continue;
    }
    for (Relation rel : {Relation::kNextTo, Relation::kLeftOf, Relation::kRightOf, Relation::kOn,
                         Relation::kUnder, Relation::kInFrontOf, Relation::kBehind,
                         Relation::kNear}) {
      if (HasRelation(subject.box, scene[r].box, rel, options)) l.relations.push_back(rel);
    }
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace dialogue
