#include "services/dialogue/geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dialogue {
namespace {

std::vector<int> LeftToRight(const std::vector<Box>& boxes) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return boxes[a].center_x() < boxes[b].center_x();
  });
  return order;
}

const char* Ordinal(int n) {
  static const char* kOrdinals[] = {"first", "second", "third", "fourth", "fifth",
                                    "sixth", "seventh", "eighth", "ninth", "tenth"};
  return n < 10 ? kOrdinals[n] : "next";
}

// Index of the smallest key; -1 when empty or the two smallest tie.
int ArgMin(const std::vector<double>& keys) {
  if (keys.empty()) return -1;
  int best = 0;
  for (size_t i = 1; i < keys.size(); ++i) {
    if (keys[i] < keys[best]) best = static_cast<int>(i);
  }
  for (size_t i = 0; i < keys.size(); ++i) {
    if (static_cast<int>(i) != best && keys[i] == keys[best]) return -1;
  }
  return best;
}

// The one box clearly taller than wide (upright) or wider than tall: it alone
// stands that way and its ratio beats the runner-up's by half again.
int PickByOrientation(const std::vector<Box>& boxes, bool upright) {
  int best = -1;
  double best_ratio = 0, second = 0;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    if (b.w <= 0 || b.h <= 0) return -1;
    const double ratio = upright ? b.h / b.w : b.w / b.h;
    if (ratio > best_ratio) {
      second = best_ratio;
      best_ratio = ratio;
      best = static_cast<int>(i);
    } else if (ratio > second) {
      second = ratio;
    }
  }
  const bool alone = best_ratio > 1.0 && second <= 1.0;
  return best >= 0 && alone && best_ratio >= 1.5 * std::max(second, 1e-9) ? best : -1;
}

}  // namespace

std::vector<std::string> PositionPhrases(const std::vector<Box>& boxes) {
  const int n = static_cast<int>(boxes.size());
  std::vector<std::string> out(boxes.size());
  std::vector<int> order = LeftToRight(boxes);
  for (int rank = 0; rank < n; ++rank) {
    std::string phrase;
    if (n == 1) {
      phrase = "here";
    } else if (n == 2) {
      phrase = rank == 0 ? "on the left" : "on the right";
    } else if (n == 3) {
      phrase = rank == 0 ? "on the left" : rank == 1 ? "in the middle" : "on the right";
    } else if (rank == 0) {
      phrase = "on the far left";
    } else if (rank == n - 1) {
      phrase = "on the far right";
    } else if (rank < n / 2) {
      phrase = std::string(Ordinal(rank)) + " from the left";
    } else {
      phrase = std::string(Ordinal(n - 1 - rank)) + " from the right";
    }
    out[order[rank]] = phrase;
  }
  return out;
}

int PickByPosition(const std::vector<Box>& boxes, Position position, int image_width) {
  if (position == Position::kUpright || position == Position::kLying) {
    return PickByOrientation(boxes, position == Position::kUpright);
  }
  std::vector<double> keys;
  double mid = 0;
  if (position == Position::kMiddle) {
    if (image_width > 0) {
      mid = image_width / 2.0;
    } else if (!boxes.empty()) {
      double lo = boxes[0].center_x(), hi = lo;
      for (const Box& b : boxes) {
        lo = std::min<double>(lo, b.center_x());
        hi = std::max<double>(hi, b.center_x());
      }
      mid = (lo + hi) / 2;
    }
  }
  for (const Box& b : boxes) {
    switch (position) {
      case Position::kLeft: keys.push_back(b.center_x()); break;
      case Position::kRight: keys.push_back(-b.center_x()); break;
      case Position::kMiddle: keys.push_back(std::fabs(b.center_x() - mid)); break;
      // Closer objects sit lower in the image and look bigger.
      case Position::kClosest: keys.push_back(-b.bottom() - 1e-6 * b.area()); break;
      case Position::kFarthest: keys.push_back(b.bottom() + 1e-6 * b.area()); break;
      case Position::kTop: keys.push_back(b.y); break;
      case Position::kBottom: keys.push_back(-b.bottom()); break;
      case Position::kBiggest: keys.push_back(-b.area()); break;
      case Position::kSmallest: keys.push_back(b.area()); break;
      case Position::kUpright:
      case Position::kLying: break;  // PickByOrientation.
    }
  }
  return ArgMin(keys);
}

int PickNthFrom(const std::vector<Box>& boxes, int n, bool from_right) {
  if (n < 0 || n >= static_cast<int>(boxes.size())) return -1;
  std::vector<int> order = LeftToRight(boxes);
  return from_right ? order[boxes.size() - 1 - n] : order[n];
}

}  // namespace dialogue
