ttr_cc_library(NAME ttr_grpc_tools SRCS grpc_tools.cc
  DEPS grpc_health_client_proto grpc_reflection_client_proto ttr_common_status
       absl::statusor absl::strings absl::time absl::synchronization)
# ttr-client must not link server code: gRPC's reflection library carries its own
# copy of the reflection proto and would clash with the client copy.
ttr_cc_library(NAME ttr_robot_client SRCS robot_client.cc
  DEPS ttr_session_proto ttr_common_status absl::statusor absl::strings absl::time)
ttr_cc_library(NAME ttr_client_scene SRCS scene_io.cc annotate.cc
  DEPS ttr_session_proto ttr_common_json nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs
       absl::statusor absl::strings absl::str_format)
ttr_cc_binary(NAME ttr-client SRCS ttr_client_main.cc commands.cc client_flags.cc
  cmd_resolve.cc cmd_interactive.cc cmd_caption.cc cmd_converse.cc
  DEPS ttr_grpc_tools ttr_robot_client ttr_client_scene ttr_protos ttr_common_flags)
add_subdirectory(load)
add_subdirectory(python)
