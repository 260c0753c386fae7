# Captioning: detectors (interface; OpenCV DNN NanoDet and CenterNet), colour/size/relation
# attributes, dense captions (library); the gRPC adapter and factory; main.
ttr_cc_library(NAME captioning_lib
  SRCS coco_classes.cc detections.cc dnn_input.cc opencv_dnn_detector.cc centernet_detector.cc
       colour.cc colour_terms.cc image_decode.cc captioner.cc
  DEPS ${OpenCV_LIBS} absl::statusor absl::strings absl::span)
ttr_cc_library(NAME captioning_service
  SRCS captioning_service.cc proto_convert.cc service_factory.cc
  DEPS captioning_lib ttr_captioning_proto ttr_common_status ttr_common_validation
       absl::flags spdlog::spdlog)
ttr_cc_binary(NAME ttr-captioning SRCS main.cc DEPS captioning_service ttr_common_server)
