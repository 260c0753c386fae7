# Offline detector converter (TF.js graph -> ONNX for OpenCV DNN). Never linked into servers.
set(ONNX_SUBSET_GEN ${PROJECT_BINARY_DIR}/gen/tools/detector)
add_custom_command(
  OUTPUT ${ONNX_SUBSET_GEN}/onnx_subset.pb.cc ${ONNX_SUBSET_GEN}/onnx_subset.pb.h
  COMMAND protobuf::protoc ARGS --cpp_out=${PROJECT_BINARY_DIR}/gen -I ${PROJECT_SOURCE_DIR}
          ${PROJECT_SOURCE_DIR}/tools/detector/onnx_subset.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/tools/detector/onnx_subset.proto
  COMMENT "protoc tools/detector/onnx_subset.proto")
add_library(ttr_onnx_subset_proto STATIC ${ONNX_SUBSET_GEN}/onnx_subset.pb.cc)
target_include_directories(ttr_onnx_subset_proto PUBLIC ${PROJECT_BINARY_DIR}/gen)
target_link_libraries(ttr_onnx_subset_proto PUBLIC protobuf::libprotobuf)
ttr_use_pch(ttr_onnx_subset_proto base)

ttr_cc_library(NAME ttr_detector_converter SRCS tfjs_graph.cc tfjs_to_onnx.cc
  DEPS ttr_onnx_subset_proto nlohmann_json::nlohmann_json absl::statusor absl::strings)
ttr_cc_binary(NAME ttr-convert-detector SRCS convert_main.cc DEPS ttr_detector_converter)
