// Post-processing shared by the detector backends (detector.h): IoU, class-wise NMS,
// and merging the labels of one object.
#include <algorithm>
#include <utility>

#include "services/captioning/detector.h"

namespace captioning {

float BoxIou(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0f;
}

std::vector<Detection> NonMaxSuppression(std::vector<Detection> detections, float iou,
                                         int max_keep) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    if (static_cast<int>(kept.size()) >= max_keep) break;
    bool suppressed = false;
    for (const Detection& k : kept) {
      if (k.class_id == d.class_id && BoxIou(k.box, d.box) > iou) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) kept.push_back(d);
  }
  return kept;
}

namespace {

// Adds (class_id, score) to `d`'s alternatives unless it is d's class; one entry per
// class (the best score), best first.
void AddAlternative(int class_id, float score, Detection* d) {
  if (class_id == d->class_id) return;
  for (ClassScore& a : d->alternatives) {
    if (a.class_id == class_id) {
      a.score = std::max(a.score, score);
      return;
    }
  }
  d->alternatives.push_back({class_id, std::min(score, d->score)});
}

}  // namespace

std::vector<Detection> MergeSameObject(std::vector<Detection> detections, float iou) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (Detection& d : detections) {
    Detection* into = nullptr;
    for (Detection& k : kept) {
      if (k.class_id != d.class_id && BoxIou(k.box, d.box) > iou) {
        into = &k;
        break;
      }
    }
    if (into == nullptr) {
      kept.push_back(std::move(d));
      continue;
    }
    AddAlternative(d.class_id, d.score, into);
    for (const ClassScore& a : d.alternatives) AddAlternative(a.class_id, a.score, into);
  }
  for (Detection& k : kept) {
    std::stable_sort(k.alternatives.begin(), k.alternatives.end(),
                     [](const ClassScore& a, const ClassScore& b) { return a.score > b.score; });
  }
  return kept;
}

}  // namespace captioning
