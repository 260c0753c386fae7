// A Detector that returns fixed detections (clipped to the image) for captioner and
// adapter tests. Thread-safe (immutable after construction). Header-only.
#ifndef TTR_TESTS_CAPTIONING_FAKE_DETECTOR_H_
#define TTR_TESTS_CAPTIONING_FAKE_DETECTOR_H_

#include <string>
#include <utility>
#include <vector>

#include "services/captioning/detector.h"

namespace captioning_test {

class FakeDetector final : public captioning::Detector {
 public:
  explicit FakeDetector(std::vector<captioning::Detection> detections)
      : detections_(std::move(detections)) {}
  absl::StatusOr<std::vector<captioning::Detection>> Detect(const cv::Mat& bgr) const override {
    if (bgr.empty()) return absl::InvalidArgumentError("empty image");
    std::vector<captioning::Detection> out;
    const cv::Rect2f image(0, 0, static_cast<float>(bgr.cols), static_cast<float>(bgr.rows));
    for (captioning::Detection d : detections_) {
      d.box &= image;
      if (d.box.area() > 0) out.push_back(d);
    }
    return out;
  }
  std::string Name() const override { return "fake"; }

 private:
  std::vector<captioning::Detection> detections_;
};

inline captioning::Detection Det(int class_id, float x, float y, float w, float h, float score) {
  captioning::Detection d;
  d.class_id = class_id;
  d.box = cv::Rect2f(x, y, w, h);
  d.score = score;
  return d;
}

}  // namespace captioning_test

#endif  // TTR_TESTS_CAPTIONING_FAKE_DETECTOR_H_
