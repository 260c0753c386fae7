// Pieces the OpenCV DNN detector backends share (NanoDet: opencv_dnn_detector.h,
// CenterNet: centernet_detector.h): loading an ONNX file with the chosen DNN target and
// running it under a mutex,
// fitting the image to the network input (letterbox into a multiple-of-stride
// rectangle, or stretch to the square), and mapping network-input boxes back to the
// image before NMS and MergeSameObject. Pure functions except LoadOnnxNet (reads a file).
#ifndef TTR_SERVICES_CAPTIONING_DNN_INPUT_H_
#define TTR_SERVICES_CAPTIONING_DNN_INPUT_H_

#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "opencv2/core.hpp"
#include "opencv2/dnn.hpp"
#include "services/captioning/detector.h"

namespace captioning {

// Reads options.model_path with readNetFromONNX and sets options.dnn_backend's target.
// NOT_FOUND (missing file), DATA_LOSS (does not load), INVALID_ARGUMENT (backend name or
// input_size), FAILED_PRECONDITION (cuda without CUDA).
absl::StatusOr<cv::dnn::Net> LoadOnnxNet(const DetectorOptions& options, int input_size);

// A loaded network run under a mutex (cv::dnn::Net is not re-entrant). Thread-safe.
class GuardedNet {
 public:
  explicit GuardedNet(cv::dnn::Net net) : net_(std::move(net)) {}
  // Runs `blob` and returns the outputs `names`, in that order; INTERNAL when the
  // forward pass fails or returns another number of outputs.
  absl::StatusOr<std::vector<cv::Mat>> Forward(const cv::Mat& blob,
                                               const std::vector<cv::String>& names) const;

 private:
  mutable std::mutex mu_;
  mutable cv::dnn::Net net_;
};

// What both OpenCV DNN backends hold: their options (input_size resolved) and network.
class DnnBackend : public Detector {
 protected:
  DnnBackend(const DetectorOptions& options, cv::dnn::Net net)
      : options_(options), net_(std::move(net)) {}

  // Loads options.model_path for backend T (a DnnBackend whose constructor it may call),
  // input_size 0 meaning `default_input_size`. Errors as LoadOnnxNet's.
  template <typename T>
  static absl::StatusOr<std::unique_ptr<T>> LoadBackend(const DetectorOptions& options,
                                                        int default_input_size) {
    DetectorOptions o = options;
    if (o.input_size == 0) o.input_size = default_input_size;
    absl::StatusOr<cv::dnn::Net> net = LoadOnnxNet(o, o.input_size);
    if (!net.ok()) return net.status();
    return std::unique_ptr<T>(new T(o, std::move(*net)));
  }

  DetectorOptions options_;
  GuardedNet net_;
};

// A detection of class `cls` at one output point whose class scores are row[0..classes):
// score row[cls], and the point's best other class as an alternative when it scores at
// least `alternative_min_score` (capped at the detection's score). No box yet.
Detection PointDetection(const float* row, int classes, int cls, float alternative_min_score);

// INVALID_ARGUMENT unless `bgr` is a non-empty 8-bit, 3-channel image.
absl::Status CheckDetectorInput(const cv::Mat& bgr);

// The network input made from an image, and how to map its pixels back.
struct FittedInput {
  cv::Mat bgr;           // 8-bit BGR network input.
  float sx = 1, sy = 1;  // Input pixels per image pixel.
  float ox = 0, oy = 0;  // Offset of the image inside the input.
};

// Letterbox: keep aspect so the longer side is `size`, centred, zero fill; with `tight`
// the input is the smallest rectangle of multiples of `max_stride` holding it (416x320
// for 4:3 at 416), else the square. Without letterbox: stretched to size x size.
FittedInput FitToInput(const cv::Mat& bgr, int size, bool letterbox, bool tight, int max_stride);

// Maps `raw` (network-input pixels) back to the image, clips, drops boxes of at most one
// pixel, then class-wise NMS and MergeSameObject with the options' thresholds.
std::vector<Detection> FinishDetections(std::vector<Detection> raw, const FittedInput& input,
                                        cv::Size image, const DetectorOptions& options);

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_DNN_INPUT_H_
