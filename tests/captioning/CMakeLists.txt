# Tests for services/captioning and the detector converter.
ttr_cc_test(NAME captioning_converter_test SRCS converter_test.cc
  DEPS ttr_detector_converter ${OpenCV_LIBS} LABELS unit)
ttr_cc_test(NAME captioning_colour_test SRCS colour_test.cc
  DEPS captioning_lib nlohmann_json::nlohmann_json LABELS unit)
ttr_cc_test(NAME captioning_detector_test SRCS detector_test.cc
  DEPS captioning_lib nlohmann_json::nlohmann_json Threads::Threads LABELS unit)
ttr_cc_test(NAME captioning_image_decode_test SRCS image_decode_test.cc
  DEPS captioning_lib LABELS unit)
ttr_cc_test(NAME captioning_captioner_test SRCS captioner_test.cc
  DEPS captioning_lib LABELS unit)
ttr_cc_test(NAME captioning_service_test SRCS captioning_service_test.cc
  DEPS captioning_service ttr_common_server LABELS unit)
ttr_cc_benchmark(NAME captioning_benchmark SRCS caption_benchmark.cc DEPS captioning_lib)
ttr_cc_test(NAME captioning_image_resolve_e2e_test SRCS image_resolve_e2e_test.cc
  DEPS ttr_test_util ttr_protos LABELS e2e)
add_dependencies(captioning_image_resolve_e2e_test ttr-stack)
ttr_cc_test(NAME captioning_uncertain_name_e2e_test SRCS uncertain_name_e2e_test.cc
  DEPS ttr_test_util ttr_protos LABELS e2e)
add_dependencies(captioning_uncertain_name_e2e_test ttr-stack)
ttr_cc_test(NAME captioning_centernet_test SRCS centernet_test.cc
  DEPS captioning_lib nlohmann_json::nlohmann_json LABELS unit)
ttr_cc_test(NAME captioning_centernet_converter_test SRCS centernet_converter_test.cc
  DEPS ttr_detector_converter ${OpenCV_LIBS} LABELS unit)
