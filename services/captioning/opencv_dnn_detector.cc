#include "services/captioning/opencv_dnn_detector.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "opencv2/imgproc.hpp"
#include "services/captioning/coco_classes.h"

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
      Detection d;
      d.class_id = best;
      d.score = row[best];
      int second = -1;
      for (int k = 0; k < kNumCocoClasses; ++k) {
        if (k != best && (second < 0 || row[k] > row[second])) second = k;
      }
      if (second >= 0 && row[second] >= alternative_min_score) {
        d.alternatives.push_back({second, row[second]});
      }
      d.box = cv::Rect2f(cx - l, cy - t, l + r, t + btm);
      out.push_back(d);
    }
  }
  return out;
}

absl::StatusOr<std::unique_ptr<OpenCvDnnDetector>> OpenCvDnnDetector::Load(
    const DetectorOptions& options) {
  if (options.model_path.empty() || !std::ifstream(options.model_path).good()) {
    return absl::NotFoundError(absl::StrCat(
        "detector model ", options.model_path.empty() ? "(no path)" : options.model_path,
        " not found; run scripts/models/20-detector.sh (setup) or set --captioning_model"));
  }
  if (options.input_size < 32 || options.input_size % 32 != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("detector input_size must be a positive multiple of 32, got ",
                     options.input_size));
  }
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(options.model_path);
  } catch (const cv::Exception& e) {
    return absl::DataLossError(
        absl::StrCat("detector model ", options.model_path, " does not load: ", e.what()));
  }
  if (net.empty()) {
    return absl::DataLossError(absl::StrCat("detector model ", options.model_path, " is empty"));
  }
  if (options.dnn_backend == "cpu") {
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  } else if (options.dnn_backend == "opencl") {
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_OPENCL);
  } else if (options.dnn_backend == "cuda") {
    const auto targets = cv::dnn::getAvailableTargets(cv::dnn::DNN_BACKEND_CUDA);
    if (targets.empty()) {
      return absl::FailedPreconditionError(
          "--captioning_dnn_backend=cuda: this OpenCV build has no CUDA DNN backend");
    }
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_CUDA);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CUDA);
  } else {
    return absl::InvalidArgumentError(absl::StrCat(
        "--captioning_dnn_backend must be cpu, opencl or cuda, got ", options.dnn_backend));
  }
  return std::unique_ptr<OpenCvDnnDetector>(new OpenCvDnnDetector(options, std::move(net)));
}

absl::StatusOr<std::vector<Detection>> OpenCvDnnDetector::Detect(const cv::Mat& bgr) const {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return absl::InvalidArgumentError("detector input must be a non-empty 8-bit BGR image");
  }
  const int size = options_.input_size;
  float sx = static_cast<float>(size) / bgr.cols, sy = static_cast<float>(size) / bgr.rows;
  float ox = 0, oy = 0;
  cv::Mat input;
  if (options_.letterbox) {
    const float s = std::min(sx, sy);
    const int w = std::max(1, static_cast<int>(std::round(bgr.cols * s)));
    const int h = std::max(1, static_cast<int>(std::round(bgr.rows * s)));
    // The network is fully convolutional: a tight input (sides rounded up to the
    // largest stride) costs fewer pixels than the full square and sees the same content.
    const int in_w = options_.tight_input ? (w + kMaxStride - 1) / kMaxStride * kMaxStride : size;
    const int in_h = options_.tight_input ? (h + kMaxStride - 1) / kMaxStride * kMaxStride : size;
    input = cv::Mat(in_h, in_w, CV_8UC3, cv::Scalar::all(0));
    ox = static_cast<float>((in_w - w) / 2);
    oy = static_cast<float>((in_h - h) / 2);
    cv::resize(bgr, input(cv::Rect(static_cast<int>(ox), static_cast<int>(oy), w, h)),
               cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
    sx = sy = s;
  } else {
    cv::resize(bgr, input, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
  }
  cv::Mat f;
  input.convertTo(f, CV_32FC3);
  cv::subtract(f, cv::Scalar(103.53, 116.28, 123.675), f);
  cv::multiply(f, cv::Scalar(1 / 57.375, 1 / 57.12, 1 / 58.395), f);
  cv::Mat blob = cv::dnn::blobFromImage(f);
  std::vector<cv::Mat> outputs;
  try {
    std::lock_guard<std::mutex> lock(mu_);
    net_.setInput(blob);
    std::vector<cv::String> names;
    for (const char* n : kScoreOutputs) names.emplace_back(n);
    for (const char* n : kBoxOutputs) names.emplace_back(n);
    net_.forward(outputs, names);
  } catch (const cv::Exception& e) {
    return absl::InternalError(absl::StrCat("detector forward pass failed: ", e.what()));
  }
  if (outputs.size() != 6) return absl::InternalError("detector returned an unexpected output set");
  std::vector<Detection> raw = DecodeHead(outputs, input.cols, options_.score_threshold,
                                          options_.alternative_min_score);
  const cv::Rect2f image(0, 0, static_cast<float>(bgr.cols), static_cast<float>(bgr.rows));
  for (Detection& d : raw) {
    cv::Rect2f b((d.box.x - ox) / sx, (d.box.y - oy) / sy, d.box.width / sx, d.box.height / sy);
    d.box = b & image;
  }
  raw.erase(std::remove_if(raw.begin(), raw.end(),
                           [](const Detection& d) { return d.box.area() <= 1.0f; }),
            raw.end());
  return MergeSameObject(
      NonMaxSuppression(std::move(raw), options_.nms_iou, options_.max_detections),
      options_.same_object_iou);
}

absl::StatusOr<std::unique_ptr<Detector>> NewDetector(const DetectorOptions& options) {
  if (options.kind == "nanodet") {
    absl::StatusOr<std::unique_ptr<OpenCvDnnDetector>> d = OpenCvDnnDetector::Load(options);
    if (!d.ok()) return d.status();
    return std::unique_ptr<Detector>(std::move(*d));
  }
  return absl::InvalidArgumentError(
      absl::StrCat("--captioning_detector must be nanodet, got ", options.kind));
}

}  // namespace captioning
