// Builds the captioning service from its flags. Shared by ttr-captioning and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>):
//   --captioning_detector=nanodet     detector backend
//   --captioning_models_dir=build/models
//   --captioning_model=PATH           default <models_dir>/nanodet.onnx
//   --captioning_dnn_backend=cpu      cpu | opencl | cuda
//   --captioning_score_threshold=0.35 --captioning_letterbox=true
//   --captioning_require_model=false  fail start-up when the model is missing
#ifndef TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_
#define TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/captioning/captioning_service.h"

namespace captioning {

// Detector options as the flags say.
DetectorOptions DetectorOptionsFromFlags();

// Loads the detector the flags name. A missing or broken model is logged and the
// service answers image requests with FAILED_PRECONDITION naming it (region
// pass-through still works), unless --captioning_require_model, which fails here.
absl::StatusOr<std::unique_ptr<CaptioningServiceImpl>> NewServiceFromFlags();

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_SERVICE_FACTORY_H_
