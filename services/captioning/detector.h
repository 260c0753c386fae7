// Object detectors behind one interface, chosen by DetectorOptions::kind (flag
// --captioning_detector). Both backends are converted to ONNX at setup and run with
// OpenCV DNN: NanoDet (default, opencv_dnn_detector.h) and MobileNetV3 CenterNet
// (centernet_detector.h); another backend (or a remote DenseCap-style captioner) is
// added by implementing Detector and a case in NewDetector. Implementations must be safe to call from several threads.
#ifndef TTR_SERVICES_CAPTIONING_DETECTOR_H_
#define TTR_SERVICES_CAPTIONING_DETECTOR_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "opencv2/core.hpp"

namespace captioning {

// A class the detector also considered likely for an object, with its score.
struct ClassScore {
  int class_id = -1;
  float score = 0;
};

// One detected object in image pixels.
struct Detection {
  cv::Rect2f box;     // Clipped to the image.
  int class_id = -1;  // COCO class index (coco_classes.h).
  float score = 0;    // In [0, 1].
  // Runner-up classes for the same object, best first, each scoring below `score`: the
  // second-best class at the detection's point, and other classes detected on the
  // same object (MergeSameObject). Empty when the detector gives none.
  std::vector<ClassScore> alternatives;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Detections in `bgr` (8-bit, 3 channels), best score first. Fails with
  // INVALID_ARGUMENT for an empty or non-BGR image, INTERNAL when inference fails.
  virtual absl::StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) const = 0;
  // Short backend name, e.g. "nanodet".
  virtual std::string Name() const = 0;
};

struct DetectorOptions {
  std::string kind = "nanodet";        // Backend: "nanodet" (default) or "centernet".
  std::string model_path;              // Converted model file (<kind>.onnx); required.
  std::string dnn_backend = "cpu";     // OpenCV DNN target: cpu | opencl | cuda.
  int input_size = 0;                  // Network input side; 0 = the backend's (416 / 512).
  // Keep aspect, centred, zero fill (true) or stretch (false); unset = the backend's own
  // (NanoDet letterbox, as upstream; CenterNet stretch, as upstream and measured better).
  std::optional<bool> letterbox;
  bool tight_input = true;             // With letterbox: input sides rounded up to 32, not square.
  float score_threshold = 0.35f;       // Minimum class score kept.
  float nms_iou = 0.6f;                // Class-wise NMS IoU.
  float same_object_iou = 0.7f;        // Other classes on a box this close: alternatives.
  float alternative_min_score = 0.1f;  // Runner-up class at a point kept from this score.
  int max_detections = 50;             // After NMS.
};

// Builds the detector the options name and loads its model. Fails with NOT_FOUND
// naming the model path when it is missing, DATA_LOSS when it does not load,
// INVALID_ARGUMENT for an unknown kind or backend, FAILED_PRECONDITION when the
// backend is not available in this OpenCV.
absl::StatusOr<std::unique_ptr<Detector>> NewDetector(const DetectorOptions& options);

// Intersection over union of two boxes (0 when either is empty).
float BoxIou(const cv::Rect2f& a, const cv::Rect2f& b);

// Class-wise greedy NMS; returns kept detections, best score first, at most `max_keep`.
std::vector<Detection> NonMaxSuppression(std::vector<Detection> detections, float iou,
                                         int max_keep);

// One object, several labels: detections of different classes whose boxes overlap by
// IoU > `iou` are one object seen as either class (class-wise NMS keeps both). The
// better-scoring one stays, and the other's class and score join its alternatives
// (one entry per class, best score kept). Input and output best score first.
std::vector<Detection> MergeSameObject(std::vector<Detection> detections, float iou);

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_DETECTOR_H_
