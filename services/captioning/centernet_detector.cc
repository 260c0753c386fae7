#include "services/captioning/centernet_detector.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "services/captioning/dnn_input.h"

namespace captioning {
namespace {

constexpr int kBackboneStride = 32;  // The backbone's deepest stride: input sides are multiples.
const char* const kHeatOutput = "tower_0/keypoints";
const char* const kBoxOutput = "tower_0/wh";

// True when heat[y][x][c] is the maximum of its 3x3 neighbourhood in class c (ties
// count, as the graph's MaxPool + Equal do).
bool IsPeak(const float* heat, int h, int w, int c_count, int y, int x, int c) {
  const float v = heat[(static_cast<size_t>(y) * w + x) * c_count + c];
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int yy = y + dy, xx = x + dx;
      if ((dy == 0 && dx == 0) || yy < 0 || yy >= h || xx < 0 || xx >= w) continue;
      if (heat[(static_cast<size_t>(yy) * w + xx) * c_count + c] > v) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Detection> CenterNetDetector::DecodeCenterNet(const cv::Mat& heat, const cv::Mat& wh,
                                                          float score_threshold,
                                                          float alternative_min_score) {
  std::vector<Detection> out;
  if (heat.dims != 4 || wh.dims != 4 || heat.type() != CV_32F || wh.type() != CV_32F ||
      heat.size[1] != wh.size[1] || heat.size[2] != wh.size[2] || wh.size[3] != 4) {
    return out;
  }
  const int h = heat.size[1], w = heat.size[2], classes = heat.size[3];
  const float* hp = heat.ptr<float>();
  const float* bp = wh.ptr<float>();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* row = hp + (static_cast<size_t>(y) * w + x) * classes;
      for (int c = 0; c < classes; ++c) {
        if (row[c] < score_threshold || !IsPeak(hp, h, w, classes, y, x, c)) continue;
        Detection d = PointDetection(row, classes, c, alternative_min_score);
        const float* side = bp + (static_cast<size_t>(y) * w + x) * 4;
        const float px = static_cast<float>(x * kStride), py = static_cast<float>(y * kStride);
        d.box = cv::Rect2f(px - side[0], py - side[1], side[0] + side[2], side[1] + side[3]);
        out.push_back(std::move(d));
      }
    }
  }
  return out;
}

absl::StatusOr<std::unique_ptr<CenterNetDetector>> CenterNetDetector::Load(
    const DetectorOptions& options) {
  return LoadBackend<CenterNetDetector>(options, 512);  // The graph's own input.
}

absl::StatusOr<std::vector<Detection>> CenterNetDetector::Detect(const cv::Mat& bgr) const {
  if (absl::Status s = CheckDetectorInput(bgr); !s.ok()) return s;
  const FittedInput input = FitToInput(bgr, options_.input_size, options_.letterbox.value_or(false),
                                       options_.tight_input, kBackboneStride);
  // RGB, 0..255, NCHW (the converter made the NHWC graph's input NCHW).
  cv::Mat blob = cv::dnn::blobFromImage(input.bgr, 1.0, cv::Size(), cv::Scalar(), true, false);
  absl::StatusOr<std::vector<cv::Mat>> outputs =
      net_.Forward(blob, std::vector<cv::String>{kHeatOutput, kBoxOutput});
  if (!outputs.ok()) return outputs.status();
  if ((*outputs)[0].dims != 4 || (*outputs)[1].dims != 4) {
    return absl::InternalError("CenterNet returned an unexpected output set");
  }
  return FinishDetections(DecodeCenterNet((*outputs)[0], (*outputs)[1], options_.score_threshold,
                                          options_.alternative_min_score),
                          input, bgr.size(), options_);
}

}  // namespace captioning
