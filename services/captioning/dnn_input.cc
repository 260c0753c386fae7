#include "services/captioning/dnn_input.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "opencv2/imgproc.hpp"

namespace captioning {

absl::StatusOr<cv::dnn::Net> LoadOnnxNet(const DetectorOptions& options, int input_size) {
  if (options.model_path.empty() || !std::ifstream(options.model_path).good()) {
    return absl::NotFoundError(absl::StrCat(
        "detector model ", options.model_path.empty() ? "(no path)" : options.model_path,
        " not found; run scripts/models/20-detector.sh (setup) or set --captioning_model"));
  }
  if (input_size < 32 || input_size % 32 != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "detector input_size must be a positive multiple of 32, got ", input_size));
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
  return net;
}

absl::StatusOr<std::vector<cv::Mat>> GuardedNet::Forward(
    const cv::Mat& blob, const std::vector<cv::String>& names) const {
  std::vector<cv::Mat> outputs;
  try {
    std::lock_guard<std::mutex> lock(mu_);
    net_.setInput(blob);
    net_.forward(outputs, names);
  } catch (const cv::Exception& e) {
    return absl::InternalError(absl::StrCat("detector forward pass failed: ", e.what()));
  }
  if (outputs.size() != names.size()) {
    return absl::InternalError("detector returned an unexpected output set");
  }
  return outputs;
}

Detection PointDetection(const float* row, int classes, int cls, float alternative_min_score) {
  Detection d;
  d.class_id = cls;
  d.score = row[cls];
  int second = -1;
  for (int k = 0; k < classes; ++k) {
    if (k != cls && (second < 0 || row[k] > row[second])) second = k;
  }
  if (second >= 0 && row[second] >= alternative_min_score) {
    d.alternatives.push_back({second, std::min(row[second], d.score)});
  }
  return d;
}

absl::Status CheckDetectorInput(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return absl::InvalidArgumentError("detector input must be a non-empty 8-bit BGR image");
  }
  return absl::OkStatus();
}

FittedInput FitToInput(const cv::Mat& bgr, int size, bool letterbox, bool tight,
                       int max_stride) {
  FittedInput in;
  in.sx = static_cast<float>(size) / bgr.cols;
  in.sy = static_cast<float>(size) / bgr.rows;
  if (!letterbox) {
    cv::resize(bgr, in.bgr, cv::Size(size, size), 0, 0, cv::INTER_LINEAR);
    return in;
  }
  const float s = std::min(in.sx, in.sy);
  const int w = std::max(1, static_cast<int>(std::round(bgr.cols * s)));
  const int h = std::max(1, static_cast<int>(std::round(bgr.rows * s)));
  // A fully convolutional network: a tight input (sides rounded up to the largest
  // stride) costs fewer pixels than the full square and sees the same content.
  const int in_w = tight ? (w + max_stride - 1) / max_stride * max_stride : size;
  const int in_h = tight ? (h + max_stride - 1) / max_stride * max_stride : size;
  in.bgr = cv::Mat(in_h, in_w, CV_8UC3, cv::Scalar::all(0));
  in.ox = static_cast<float>((in_w - w) / 2);
  in.oy = static_cast<float>((in_h - h) / 2);
  cv::resize(bgr, in.bgr(cv::Rect(static_cast<int>(in.ox), static_cast<int>(in.oy), w, h)),
             cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  in.sx = in.sy = s;
  return in;
}

std::vector<Detection> FinishDetections(std::vector<Detection> raw, const FittedInput& input,
                                        cv::Size image, const DetectorOptions& options) {
  const cv::Rect2f bounds(0, 0, static_cast<float>(image.width),
                          static_cast<float>(image.height));
  for (Detection& d : raw) {
    cv::Rect2f b((d.box.x - input.ox) / input.sx, (d.box.y - input.oy) / input.sy,
                 d.box.width / input.sx, d.box.height / input.sy);
    d.box = b & bounds;
  }
  raw.erase(std::remove_if(raw.begin(), raw.end(),
                           [](const Detection& d) { return d.box.area() <= 1.0f; }),
            raw.end());
  return MergeSameObject(
      NonMaxSuppression(std::move(raw), options.nms_iou, options.max_detections),
      options.same_object_iou);
}

}  // namespace captioning
