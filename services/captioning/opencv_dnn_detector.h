// NanoDet (GFL head, strides 8/16/32, reg_max 10) run with OpenCV DNN from the ONNX
// file that ttr-convert-detector writes. Pre-processing: letterbox (keep aspect, zero
// fill) into input_size, by default into the smallest multiple-of-32 rectangle that
// holds the image (or stretch to the square), BGR, (px - mean) / std. Post-processing: per-point max class
// score (the runner-up class kept as an alternative), distribution-to-distance box decoding, class-wise NMS. Thread-safe: the
// network runs under a mutex (cv::dnn::Net is not re-entrant).
#ifndef TTR_SERVICES_CAPTIONING_OPENCV_DNN_DETECTOR_H_
#define TTR_SERVICES_CAPTIONING_OPENCV_DNN_DETECTOR_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "opencv2/dnn.hpp"
#include "services/captioning/detector.h"
#include "services/captioning/dnn_input.h"

namespace captioning {

class OpenCvDnnDetector final : public DnnBackend {
  friend class DnnBackend;  // LoadBackend constructs it.
  using DnnBackend::DnnBackend;

 public:
  // Loads options.model_path. See NewDetector for the errors.
  static absl::StatusOr<std::unique_ptr<OpenCvDnnDetector>> Load(const DetectorOptions& options);

  absl::StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) const override;
  std::string Name() const override { return "nanodet"; }

  // Decodes raw head outputs (scores [1,N,80] and box logits [1,N,44] per stride, rows
  // y * ceil(input_width / stride) + x) into detections in network-input pixels, before
  // NMS. Exposed for tests.
  // Each detection carries the point's second-best class as an alternative when it
  // scores at least `alternative_min_score`.
  static std::vector<Detection> DecodeHead(const std::vector<cv::Mat>& outputs, int input_width,
                                           float score_threshold,
                                           float alternative_min_score = 1.0f);
};

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_OPENCV_DNN_DETECTOR_H_
