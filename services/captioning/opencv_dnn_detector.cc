#include "services/captioning/opencv_dnn_detector.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "services/captioning/centernet_detector.h"
#include "services/captioning/coco_classes.h"
#include "services/captioning/dnn_input.h"

namespace captioning {
namespace {

constexpr int kStrides[3] = {8, 16, 32};
constexpr int kMaxStride = 32;
constexpr int kRegBins = 11;  // reg_max 10 -> bins 0..10
const char* const kScoreOutputs[3] = {"Identity", "Identity_1", "Identity_2"};
const char* const kBoxOutputs[3] = {"Identity_3", "Identity_4", "Identity_5"};

// Expected distance from a softmax over kRegBins logits.
float Distance(const float* logits) {
  float mx = logits[0];
  for (int i = 1; i < kRegBins; ++i) mx = std::max(mx, logits[i]);
  float sum = 0, dot = 0;
  for (int i = 0; i < kRegBins; ++i) {
    const float e = std::exp(logits[i] - mx);
    sum += e;
    dot += e * static_cast<float>(i);
  }
  return dot / sum;
}

}  // namespace

std::vector<Detection> OpenCvDnnDetector::DecodeHead(const std::vector<cv::Mat>& outputs,
                                                     int input_width, float score_threshold,
                                                     float alternative_min_score) {
  std::vector<Detection> out;
  for (int level = 0; level < 3; ++level) {
    const cv::Mat& scores = outputs[level];
    const cv::Mat& boxes = outputs[3 + level];
    const int stride = kStrides[level];
    const int w = (input_width + stride - 1) / stride;
    const int n = static_cast<int>(scores.total() / kNumCocoClasses);
    const float* s = scores.ptr<float>();
    const float* b = boxes.ptr<float>();
    for (int i = 0; i < n; ++i) {
      const float* row = s + static_cast<size_t>(i) * kNumCocoClasses;
      const int best = static_cast<int>(std::max_element(row, row + kNumCocoClasses) - row);
      if (row[best] < score_threshold) continue;
      const float cx = (static_cast<float>(i % w) + 0.5f) * stride;
      const float cy = (static_cast<float>(i / w) + 0.5f) * stride;
      const float* logits = b + static_cast<size_t>(i) * 4 * kRegBins;
      const float l = Distance(logits) * stride, t = Distance(logits + kRegBins) * stride;
      const float r = Distance(logits + 2 * kRegBins) * stride;
      const float btm = Distance(logits + 3 * kRegBins) * stride;
      Detection d = PointDetection(row, kNumCocoClasses, best, alternative_min_score);
      d.box = cv::Rect2f(cx - l, cy - t, l + r, t + btm);
      out.push_back(d);
    }
  }
  return out;
}

absl::StatusOr<std::unique_ptr<OpenCvDnnDetector>> OpenCvDnnDetector::Load(
    const DetectorOptions& options) {
  return LoadBackend<OpenCvDnnDetector>(options, 416);  // NanoDet-g-416
}

absl::StatusOr<std::vector<Detection>> OpenCvDnnDetector::Detect(const cv::Mat& bgr) const {
  if (absl::Status s = CheckDetectorInput(bgr); !s.ok()) return s;
  const FittedInput input = FitToInput(bgr, options_.input_size, options_.letterbox.value_or(true),
                                       options_.tight_input, kMaxStride);
  cv::Mat f;
  input.bgr.convertTo(f, CV_32FC3);
  cv::subtract(f, cv::Scalar(103.53, 116.28, 123.675), f);
  cv::multiply(f, cv::Scalar(1 / 57.375, 1 / 57.12, 1 / 58.395), f);
  cv::Mat blob = cv::dnn::blobFromImage(f);
  std::vector<cv::String> names;
  for (const char* n : kScoreOutputs) names.emplace_back(n);
  for (const char* n : kBoxOutputs) names.emplace_back(n);
  absl::StatusOr<std::vector<cv::Mat>> outputs = net_.Forward(blob, names);
  if (!outputs.ok()) return outputs.status();
  return FinishDetections(DecodeHead(*outputs, input.bgr.cols, options_.score_threshold,
                                     options_.alternative_min_score),
                          input, bgr.size(), options_);
}

absl::StatusOr<std::unique_ptr<Detector>> NewDetector(const DetectorOptions& options) {
  if (options.kind == "nanodet") {
    absl::StatusOr<std::unique_ptr<OpenCvDnnDetector>> d = OpenCvDnnDetector::Load(options);
    if (!d.ok()) return d.status();
    return std::unique_ptr<Detector>(std::move(*d));
  }
  if (options.kind == "centernet") {
    absl::StatusOr<std::unique_ptr<CenterNetDetector>> d = CenterNetDetector::Load(options);
    if (!d.ok()) return d.status();
    return std::unique_ptr<Detector>(std::move(*d));
  }
  return absl::InvalidArgumentError(
      absl::StrCat("--captioning_detector must be nanodet or centernet, got ", options.kind));
}

}  // namespace captioning
