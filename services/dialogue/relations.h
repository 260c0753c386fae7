// Spatial relations between boxes (image coordinates, y down): whether a
// candidate is next to, left or right of, on, under, in front of, behind or
// near another region, or between two. Used by Ask to name an option by a
// landmark ("the cup next to the laptop") and by Interpret to read such an
// answer. Pure functions; thread-safe.
//
//   RelationOptions options;
//   HasRelation(cup.box, laptop.box, Relation::kNextTo, options);  // true when adjacent
//   std::vector<Landmark> l = FindLandmarks(candidates, 0, scene, options);
#ifndef TTR_SERVICES_DIALOGUE_RELATIONS_H_
#define TTR_SERVICES_DIALOGUE_RELATIONS_H_

#include <string>
#include <vector>

#include "services/dialogue/dialogue_types.h"

namespace dialogue {

enum class Relation { kNextTo, kLeftOf, kRightOf, kOn, kUnder, kInFrontOf, kBehind, kNear, kBetween };

// "next_to", "left_of", ... (the names in data/dialogue/cues/relations.tsv).
const char* RelationName(Relation relation);
bool ParseRelation(const std::string& name, Relation* out);
// How a question says it: "next to", "on the left of", "on", "under", ...
const char* RelationPhrase(Relation relation);

// Thresholds, each relative to the boxes' sizes so they hold at any scale.
struct RelationOptions {
  // next to: horizontal gap at most this times the mean width of the two. Default 0.5.
  float next_to_max_gap = 0.5f;
  // next to / left of / right of: vertical overlap at least this fraction of the
  // smaller height. Default 0.3.
  float min_side_overlap = 0.3f;
  // on / under: horizontal overlap at least this fraction of the subject's width. Default 0.5.
  float min_stack_overlap = 0.5f;
  // on: the subject's bottom edge lies at most this times the subject's height
  // above the landmark's top. Default 0.25.
  float on_bottom_tolerance = 0.25f;
  // on: ... and at most this times the landmark's height below its top (the
  // upper band where things rest). Default 0.25.
  float on_max_sink = 0.25f;
  // in front of / behind: horizontal overlap at least this fraction of the
  // smaller width. Default 0.2.
  float min_depth_overlap = 0.2f;
  // near: gap between the boxes at most this times their mean side. Default 1.0.
  float near_max_gap = 1.0f;
};

// True when `subject` stands in `relation` to `landmark` (kBetween is never
// true here; use IsBetween). Definitions (y grows downwards):
//   next to: side by side (vertical overlap >= min_side_overlap of the smaller
//     height, horizontal overlap < half the smaller width) with a gap of at most
//     next_to_max_gap x mean width;
//   left of / right of: the subject's centre lies left of the landmark's left edge
//     (right of its right edge), and at least as far sideways as up or down;
//   on: horizontal overlap >= min_stack_overlap x subject width, subject centre
//     above the landmark's centre, bottom edge from on_bottom_tolerance x its
//     height above the landmark's top down to on_max_sink x the landmark's height below it;
//   under: same overlap, subject's top edge at or below the landmark's centre;
//   in front of: horizontal overlap >= min_depth_overlap x smaller width, bottom
//     edge lower than the landmark's, boxes touching or overlapping vertically;
//   behind: the same overlap, bottom edge higher, boxes intersecting (partly
//     hidden), and not on it;
//   near: gap at most near_max_gap x mean side.
bool HasRelation(const Box& subject, const Box& landmark, Relation relation,
                 const RelationOptions& options);

// True when the subject's centre lies strictly between the two landmarks'
// centres along x (overlapping both vertically) or along y (overlapping both
// horizontally).
bool IsBetween(const Box& subject, const Box& a, const Box& b);

// How far apart two boxes are: the gap between their edges (0 when they
// touch or overlap) plus a hundredth of the distance between their centres,
// so that of two touching boxes the more central one is nearer.
float BoxDistance(const Box& a, const Box& b);

// A region of the scene that is a possible landmark for a candidate.
struct Landmark {
  int region = -1;          // Index into the scene regions.
  std::string head;         // Its head noun ("laptop").
  std::vector<Relation> relations;  // Those the candidate has with it (kBetween excluded).
};

// The landmarks of candidates[c]: every scene region not merged into any
// candidate (Candidate.region_indices) whose head noun names another object
// than the candidate's (lexicon SameObject), with the relations that hold.
// Regions without a head noun are skipped. `heads` are RegionHeads(scene).
std::vector<Landmark> FindLandmarks(const std::vector<Candidate>& candidates, int c,
                                    const std::vector<Region>& scene,
                                    const std::vector<std::string>& heads,
                                    const RelationOptions& options);

// Head noun of each region caption read with the lexicon ("a silver laptop" -> "laptop").
std::vector<std::string> RegionHeads(const std::vector<Region>& scene);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_RELATIONS_H_
