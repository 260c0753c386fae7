// Position words from candidate boxes: how a question names candidates that
// attributes cannot tell apart ("on the left", "in the middle"), and how an
// answer's position words ("the left one", "the closest", "the big one")
// pick among them. Pure functions; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_GEOMETRY_H_
#define TTR_SERVICES_DIALOGUE_GEOMETRY_H_

#include <string>
#include <vector>

#include "services/dialogue/dialogue_types.h"

namespace dialogue {

// One phrase per box, by the order of the box centres from left to right:
// 1 box "here"; 2: "on the left", "on the right"; 3: "on the left", "in the
// middle", "on the right"; more: "on the far left", "second from the left", ...,
// "second from the right", "on the far right". Ties keep input order.
std::vector<std::string> PositionPhrases(const std::vector<Box>& boxes);

// Where an answer points among boxes.
enum class Position {
  kLeft, kRight, kMiddle, kClosest, kFarthest, kTop, kBottom, kBiggest, kSmallest,
  kUpright,  // "the upright one", "the one hanging up": the one box clearly taller than wide.
  kLying     // "the one lying down": the one box clearly wider than tall.
};

// Index (into `boxes`) of the box a position word picks: leftmost / rightmost
// centre, the centre nearest the middle of the others (or of the image when
// image_width > 0), closest = lowest bottom edge then largest area, farthest =
// the opposite, top / bottom by edges, biggest / smallest by area, upright /
// lying by height over width (only when that box alone stands that way and its
// ratio is at least 1.5 times the runner-up's). -1 when `boxes` is empty or
// the best two tie exactly.
int PickByPosition(const std::vector<Box>& boxes, Position position, int image_width);

// Index of the `n`-th box (0-based) counted from the left (from_right false) or
// the right; -1 when out of range.
int PickNthFrom(const std::vector<Box>& boxes, int n, bool from_right);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_GEOMETRY_H_
