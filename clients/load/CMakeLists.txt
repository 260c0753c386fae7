# ttr-load: the load-test client (client code only, like ttr-client).
ttr_cc_library(NAME ttr_load_lib SRCS load_runner.cc
  DEPS ttr_robot_client ttr_client_scene ttr_grpc_tools nlohmann_json::nlohmann_json
       absl::statusor absl::strings absl::str_format absl::synchronization absl::time)
ttr_cc_binary(NAME ttr-load SRCS load_main.cc DEPS ttr_load_lib ttr_common_flags)
