#include "services/captioning/service_factory.h"

#include <string>
#include <utility>

#include "absl/flags/flag.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, captioning_detector, "nanodet",
          "Detector backend: nanodet or centernet (both OpenCV DNN).");
ABSL_FLAG(std::string, captioning_models_dir, "build/models",
          "Folder with model artefacts built at setup.");
ABSL_FLAG(std::string, captioning_model, "",
          "Converted detector model; default <captioning_models_dir>/<captioning_detector>.onnx.");
ABSL_FLAG(std::string, captioning_dnn_backend, "cpu", "OpenCV DNN target: cpu, opencl or cuda.");
ABSL_FLAG(double, captioning_score_threshold, 0.35, "Minimum detector class score.");
ABSL_FLAG(std::string, captioning_letterbox, "auto",
          "Fit the image to the network input: true = letterbox, false = plain stretch, "
          "auto = the backend's own (nanodet letterbox, centernet stretch).");
ABSL_FLAG(bool, captioning_require_model, false,
          "Fail start-up when the detector model is missing instead of serving regions only.");

namespace captioning {

DetectorOptions DetectorOptionsFromFlags() {
  DetectorOptions options;
  options.kind = absl::GetFlag(FLAGS_captioning_detector);
  options.model_path = absl::GetFlag(FLAGS_captioning_model);
  if (options.model_path.empty()) {
    options.model_path = absl::GetFlag(FLAGS_captioning_models_dir) + "/" + options.kind + ".onnx";
  }
  options.dnn_backend = absl::GetFlag(FLAGS_captioning_dnn_backend);
  options.score_threshold = static_cast<float>(absl::GetFlag(FLAGS_captioning_score_threshold));
  const std::string fit = absl::GetFlag(FLAGS_captioning_letterbox);
  if (fit == "true" || fit == "false") options.letterbox = fit == "true";
  return options;
}

absl::StatusOr<std::unique_ptr<CaptioningServiceImpl>> NewServiceFromFlags() {
  const std::string fit = absl::GetFlag(FLAGS_captioning_letterbox);
  if (fit != "auto" && fit != "true" && fit != "false") {
    return absl::InvalidArgumentError(
        "--captioning_letterbox must be auto, true or false, got " + fit);
  }
  const DetectorOptions options = DetectorOptionsFromFlags();
  absl::StatusOr<std::unique_ptr<Detector>> detector = NewDetector(options);
  if (!detector.ok()) {
    const absl::StatusCode code = detector.status().code();
    if (absl::GetFlag(FLAGS_captioning_require_model) ||
        (code != absl::StatusCode::kNotFound && code != absl::StatusCode::kDataLoss)) {
      return detector.status();
    }
    spdlog::warn("captioning: {}; image requests will get FAILED_PRECONDITION",
                 std::string(detector.status().message()));
    return std::make_unique<CaptioningServiceImpl>(nullptr, CaptionerOptions(),
                                                   std::string(detector.status().message()));
  }
  spdlog::info("captioning: detector {} loaded from {}", (*detector)->Name(), options.model_path);
  return std::make_unique<CaptioningServiceImpl>(std::move(*detector), CaptionerOptions());
}

}  // namespace captioning
