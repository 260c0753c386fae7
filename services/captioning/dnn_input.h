// Pieces the OpenCV DNN detector backends share (NanoDet: opencv_dnn_detector.h,
// CenterNet: centernet_detector.h): loading an ONNX file with the chosen DNN target,
// fitting the image to the network input (letterbox into a multiple-of-stride
// rectangle, or stretch to the square), and mapping network-input boxes back to the
// image before NMS and MergeSameObject. Pure functions except LoadOnnxNet (reads a file).
#ifndef TTR_SERVICES_CAPTIONING_DNN_INPUT_H_
#define TTR_SERVICES_CAPTIONING_DNN_INPUT_H_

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
