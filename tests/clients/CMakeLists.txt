# Tests for clients/ (robot client, ttr-client, ttr-load) and the metrics in common/.
ttr_cc_test(NAME robot_client_test SRCS robot_client_test.cc
  DEPS ttr_robot_client ttr_common_server ttr_session_proto LABELS unit)
ttr_cc_test(NAME client_metrics_test SRCS metrics_test.cc
  DEPS ttr_common_metrics ttr_common_server ttr_session_proto LABELS unit)
ttr_cc_test(NAME scene_annotate_test SRCS scene_annotate_test.cc DEPS ttr_client_scene LABELS unit)
ttr_cc_test(NAME load_runner_test SRCS load_runner_test.cc
  DEPS ttr_load_lib ttr_session_proto LABELS unit)
# ttr-fake-session: the scripted session service behind a real GrpcServer, for
# the ttr-client tests (server code: never linked into a client binary).
add_executable(ttr-fake-session fake_session_server.cc)
target_link_libraries(ttr-fake-session PRIVATE ttr_common_server ttr_session_proto)
target_compile_options(ttr-fake-session PRIVATE ${TTR_WARNINGS})
ttr_use_pch(ttr-fake-session)
set_target_properties(ttr-fake-session PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
ttr_cc_test(NAME ttr_client_test SRCS ttr_client_test.cc
  DEPS ttr_grpc_tools ttr_test_util opencv_imgcodecs LABELS e2e)
add_dependencies(ttr_client_test ttr-fake-session ttr-client)
ttr_cc_test(NAME stack_client_test SRCS stack_client_test.cc
  DEPS ttr_grpc_tools ttr_test_util nlohmann_json::nlohmann_json opencv_imgcodecs LABELS e2e)
add_dependencies(stack_client_test ttr-stack ttr-client)
ttr_cc_benchmark(NAME metrics_benchmark SRCS metrics_benchmark.cc DEPS ttr_common_metrics)
