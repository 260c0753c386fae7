#include "services/dialogue/resolve.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "services/dialogue/text.h"

namespace dialogue {
namespace {

std::vector<int> ByAttributes(const std::vector<int>& set, const References& refs,
                              const AnswerContext& ctx, bool* applied) {
  std::vector<int> best;
  int best_n = 0;
  for (int c : set) {
    int n = 0;
    for (const std::string& a : refs.attributes) n += CandidateMatchesAttribute(ctx, c, a);
    if (n > best_n) {
      best_n = n;
      best.clear();
    }
    if (n == best_n && n > 0) best.push_back(c);
  }
  if (best_n == 0) return set;
  *applied = true;
  return best;
}

std::vector<int> ByObjects(const std::vector<int>& set, const References& refs,
                           const AnswerContext& ctx, bool* applied) {
  std::vector<int> keep;
  for (int c : set) {
    for (const std::string& o : refs.objects) {
      if (SameObject(o, ctx.candidates[c].object_head)) {
        keep.push_back(c);
        break;
      }
    }
  }
  if (keep.empty() || keep.size() == set.size()) return set;
  *applied = true;
  return keep;
}

// The landmark's head noun: its last word that is not an attribute.
std::string LandmarkNoun(const std::vector<std::string>& words) {
  for (auto it = words.rbegin(); it != words.rend(); ++it) {
    if (AttributeKindOf(*it) == common::AttributeKind::kUnspecified) return *it;
  }
  return words.empty() ? "" : words.back();
}

// The nouns of "between the plate and the laptop".
std::vector<std::string> LandmarkNouns(const std::vector<std::string>& words) {
  std::vector<std::string> nouns;
  for (const std::string& w : words) {
    if (AttributeKindOf(w) == common::AttributeKind::kUnspecified) nouns.push_back(w);
  }
  return nouns;
}

std::vector<int> RegionsNamed(const AnswerContext& ctx, int c, const std::string& noun,
                              const std::vector<std::string>& heads,
                              const RelationOptions& options, Relation relation, bool* any) {
  std::vector<int> hits;
  for (const Landmark& l : FindLandmarks(ctx.candidates, c, ctx.scene, heads, options)) {
    if (!SameObject(noun, l.head)) continue;
    *any = true;
    if (std::find(l.relations.begin(), l.relations.end(), relation) != l.relations.end()) {
      hits.push_back(l.region);
    }
  }
  return hits;
}

bool BetweenNamed(const AnswerContext& ctx, int c, const std::vector<std::string>& nouns,
                  const std::vector<std::string>& heads, const RelationOptions& options,
                  bool* any) {
  if (nouns.size() < 2) return false;
  std::vector<int> first, second;
  for (const Landmark& l : FindLandmarks(ctx.candidates, c, ctx.scene, heads, options)) {
    if (SameObject(nouns[0], l.head)) first.push_back(l.region);
    if (SameObject(nouns[1], l.head)) second.push_back(l.region);
  }
  if (first.empty() || second.empty()) return false;
  *any = true;
  for (int a : first) {
    for (int b : second) {
      if (a != b && IsBetween(ctx.candidates[c].box, ctx.scene[a].box, ctx.scene[b].box)) return true;
    }
  }
  return false;
}

// Old reading without a scene: the landmark words in the candidate's caption
// ("a cup on the shelf"); of several, those whose captions have the most of
// them ("with the blue lid" beside a blue lid and a red lid).
std::vector<int> ByCaptionLandmark(const std::vector<int>& set, const LandmarkRef& ref,
                                   const AnswerContext& ctx) {
  std::vector<int> keep;
  int most = 0;
  for (int c : set) {
    int hits = 0;
    for (const std::string& l : ref.words) {
      bool hit = CandidateHasWord(ctx, c, l);
      for (const std::string& w : ctx.caption_words[c]) hit |= SameObject(l, w);
      hits += hit;
    }
    if (hits > most) most = hits, keep.clear();
    if (hits == most && hits > 0) keep.push_back(c);
  }
  return keep;
}

// "second from the window": the candidates in order of their distance to the
// nearest scene region of that object, the ordinal-th of them; every candidate
// stays when the scene has no such region.
std::vector<int> ByOrdinalFromLandmark(const std::vector<int>& set, const PositionalRef& ref,
                                       const AnswerContext& ctx) {
  const std::vector<std::string> heads = RegionHeads(ctx.scene);
  std::vector<std::pair<float, int>> by_distance;
  for (int c : set) {
    float best = -1;
    for (size_t k = 0; k < ctx.scene.size(); ++k) {
      if (!SameObject(ref.from_landmark, heads[k])) continue;
      const float d = BoxDistance(ctx.candidates[c].box, ctx.scene[k].box);
      if (best < 0 || d < best) best = d;
    }
    if (best < 0) return set;
    by_distance.push_back({best, c});
  }
  std::stable_sort(by_distance.begin(), by_distance.end());
  const int n = static_cast<int>(by_distance.size());
  const int pick = ref.ordinal == -2 ? n - 1 : ref.ordinal;
  if (pick < 0 || pick >= n) return set;
  return {by_distance[pick].second};
}

std::vector<int> ByPosition(const std::vector<int>& set, const PositionalRef& ref,
                            const AnswerContext& ctx) {
  if (ref.kind == RefKind::kOrdinal && !ref.from_landmark.empty()) {
    return ByOrdinalFromLandmark(set, ref, ctx);
  }
  std::vector<Box> boxes;
  for (int c : set) boxes.push_back(ctx.candidates[c].box);
  int pick = -1;
  if (ref.kind != RefKind::kOrdinal) {
    pick = PickByPosition(boxes, ref.position, ctx.image_width);
  } else if (ref.from_side) {
    pick = PickNthFrom(boxes, ref.ordinal, ref.from_right);
  } else if (ref.ordinal == -2) {
    pick = static_cast<int>(set.size()) - 1;
  } else if (ref.ordinal < static_cast<int>(set.size())) {
    pick = ref.ordinal;
  }
  return pick >= 0 ? std::vector<int>{set[pick]} : set;
}

// The offered candidates that negated references name: "not the red one",
// "not the mug", "not the one on the left".
std::vector<int> Excluded(const References& refs, const AnswerContext& ctx) {
  std::vector<int> out;
  for (int c : ctx.considered) {
    bool named = false;
    for (const std::string& a : refs.negated_attributes) named |= CandidateMatchesAttribute(ctx, c, a);
    for (const std::string& o : refs.negated_objects) named |= SameObject(o, ctx.candidates[c].object_head);
    if (named) out.push_back(c);
  }
  for (const PositionalRef& ref : refs.negated_positional) {
    std::vector<int> pick = ByPosition(ctx.considered, ref, ctx);
    if (pick.size() == 1 && std::find(out.begin(), out.end(), pick[0]) == out.end()) {
      out.push_back(pick[0]);
    }
  }
  return out;
}

// Relations one 2-D view cannot tell from the one named, tried in order when
// it holds for no candidate: next to falls back to near; a thing wholly inside
// the landmark's box may lie on it or stand behind it ("the one behind the
// monitor" where the boxes say "on").
std::vector<Relation> LookAlikes(Relation relation) {
  switch (relation) {
    case Relation::kNextTo: return {Relation::kNear};
    case Relation::kBehind: return {Relation::kOn};
    case Relation::kOn: return {Relation::kBehind};
    default: return {};
  }
}

// "closest to the door", "furthest from the bottle": the one candidate whose
// box is nearest to (farthest from) a region of that object, when it is
// clearly so (the runner-up at least a quarter again as far, or a quarter
// nearer); otherwise every candidate stays.
std::vector<int> ByExtreme(const std::vector<int>& set, const std::string& noun,
                           const AnswerContext& ctx, const std::vector<std::string>& heads,
                           const RelationOptions& options, int extreme, bool* in_scene) {
  std::vector<std::pair<float, int>> by_distance;
  for (int c : set) {
    float best = -1;
    for (const Landmark& l : FindLandmarks(ctx.candidates, c, ctx.scene, heads, options)) {
      if (!SameObject(noun, l.head)) continue;
      const float d = BoxDistance(ctx.candidates[c].box, ctx.scene[l.region].box);
      if (best < 0 || d < best) best = d;
    }
    if (best >= 0) by_distance.push_back({extreme > 0 ? best : -best, c});
  }
  if (by_distance.empty()) return {};
  *in_scene = true;
  std::sort(by_distance.begin(), by_distance.end());
  if (by_distance.size() == 1) return {by_distance[0].second};
  const float first = std::fabs(by_distance[0].first), second = std::fabs(by_distance[1].first);
  const bool clear = extreme > 0 ? second >= 1.25f * first + 1.0f : first >= 1.25f * second + 1.0f;
  return clear ? std::vector<int>{by_distance[0].second} : set;
}

// Where the boxes do not single one out (the relation holds for several or for
// none, or the words name none the boxes check: "in the bowl", "at the sink"),
// a place phrase still says "near that": the one candidate clearly nearest to
// a scene region of that object, the runner-up a quarter farther and farther
// by a tenth of the mean candidate side (two cups both standing on one table
// are not told apart by a few pixels). Not for sides ("left of the plate"), which say
// nothing of distance, nor for between. Sets *picked when one is chosen.
std::vector<int> ByNearness(const std::vector<int>& set, const LandmarkRef& ref,
                            const AnswerContext& ctx, const std::vector<std::string>& heads,
                            const RelationOptions& options, bool* picked) {
  *picked = false;
  if (ctx.scene.empty() || set.size() < 2 || ref.extreme != 0) return set;
  if (ref.relation.has_value() &&
      (*ref.relation == Relation::kLeftOf || *ref.relation == Relation::kRightOf ||
       *ref.relation == Relation::kBetween)) {
    return set;
  }
  const std::string noun = LandmarkNoun(ref.words);
  std::vector<std::pair<float, int>> by_distance;
  float sides = 0;
  for (int c : set) {
    const Box& b = ctx.candidates[c].box;
    sides += (b.w + b.h) / 2;
    float best = -1;
    for (const Landmark& l : FindLandmarks(ctx.candidates, c, ctx.scene, heads, options)) {
      if (!SameObject(noun, l.head)) continue;
      const float d = BoxDistance(b, ctx.scene[l.region].box);
      if (best < 0 || d < best) best = d;
    }
    if (best < 0) return set;  // Not every candidate has that landmark in view.
    by_distance.push_back({best, c});
  }
  std::sort(by_distance.begin(), by_distance.end());
  const float first = by_distance[0].first, second = by_distance[1].first;
  const float tenth_side = 0.1f * sides / static_cast<float>(set.size());
  *picked = second >= 1.25f * first && second - first >= tenth_side;
  return *picked ? std::vector<int>{by_distance[0].second} : set;
}

}  // namespace

std::vector<int> ByLandmark(const std::vector<int>& set, const LandmarkRef& ref,
                            const AnswerContext& ctx, const std::vector<std::string>& heads,
                            const RelationOptions& options, bool* in_scene) {
  *in_scene = false;
  if (!ref.relation.has_value() || ctx.scene.empty()) return {};
  std::vector<int> keep;
  if (*ref.relation == Relation::kBetween) {
    for (int c : set) {
      if (BetweenNamed(ctx, c, LandmarkNouns(ref.words), heads, options, in_scene)) keep.push_back(c);
    }
    return keep;
  }
  const std::string noun = LandmarkNoun(ref.words);
  if (ref.extreme != 0) return ByExtreme(set, noun, ctx, heads, options, ref.extreme, in_scene);
  std::vector<Relation> tried = {*ref.relation};
  for (Relation r : LookAlikes(*ref.relation)) tried.push_back(r);
  for (Relation relation : tried) {
    for (int c : set) {
      if (!RegionsNamed(ctx, c, noun, heads, options, relation, in_scene).empty()) keep.push_back(c);
    }
    if (!keep.empty()) break;
  }
  return keep;
}

Resolution Resolve(const References& refs, const AnswerContext& ctx,
                   const RelationOptions& options) {
  Resolution r;
  r.remaining = ctx.considered;
  if (!refs.attributes.empty()) r.remaining = ByAttributes(r.remaining, refs, ctx, &r.applied);
  if (!refs.objects.empty()) r.remaining = ByObjects(r.remaining, refs, ctx, &r.applied);
  r.landmark_in_scene = !refs.landmarks.empty();
  // Region head nouns are read only when the reply names a landmark.
  const std::vector<std::string> heads =
      refs.landmarks.empty() ? std::vector<std::string>() : RegionHeads(ctx.scene);
  for (const LandmarkRef& ref : refs.landmarks) {
    if (ref.negated) continue;  // Read by Excluded.
    bool in_scene = false;
    std::vector<int> keep = ByLandmark(r.remaining, ref, ctx, heads, options, &in_scene);
    // The scene settles the landmark only when the relation narrows the set.
    bool settled = in_scene && !keep.empty() && keep.size() < r.remaining.size();
    if (keep.empty()) {
      keep = ByCaptionLandmark(r.remaining, ref, ctx);
    } else if (keep.size() > 1) {
      // The boxes leave several; a caption that names the landmark says which
      // ("a notebook next to the laptop" among notebooks all near it).
      std::vector<int> captioned = ByCaptionLandmark(keep, ref, ctx);
      if (!captioned.empty()) keep = std::move(captioned);
    }
    if (keep.size() != 1) {
      bool near_one = false;
      std::vector<int> nearest = ByNearness(keep.empty() ? r.remaining : keep, ref, ctx, heads,
                                            options, &near_one);
      if (near_one) keep = std::move(nearest), in_scene = settled = true;
    }
    r.landmark_in_scene &= settled;
    if (!keep.empty()) {
      r.landmark_resolved |= in_scene;
      r.remaining = keep;
      r.applied = true;
    }
  }
  for (const PositionalRef& ref : refs.positional) {
    if (r.remaining.empty()) break;
    r.remaining = ByPosition(r.remaining, ref, ctx);
    r.applied = true;
  }
  r.excluded = Excluded(refs, ctx);
  // "not the one by the lamp": the offered candidates the scene shows in that relation.
  for (const LandmarkRef& ref : refs.landmarks) {
    if (!ref.negated) continue;
    bool in_scene = false;
    std::vector<int> named = ByLandmark(ctx.considered, ref, ctx, heads, options, &in_scene);
    if (named.size() > 1) {
      std::vector<int> captioned = ByCaptionLandmark(named, ref, ctx);
      if (!captioned.empty()) named = std::move(captioned);
    }
    for (int c : named) {
      if (std::find(r.excluded.begin(), r.excluded.end(), c) == r.excluded.end()) {
        r.excluded.push_back(c);
      }
    }
  }
  return r;
}

}  // namespace dialogue
