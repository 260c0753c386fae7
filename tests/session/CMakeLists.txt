# Tests for services/session: planner, map and store as pure libraries; Resolve
# conversations against in-process fake backends; Redis with a real redis-server.
ttr_cc_test(NAME session_planner_test SRCS planner_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_store_test SRCS session_store_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_annotation_cache_test SRCS annotation_cache_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_conversation_rules_test SRCS conversation_rules_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_ids_test SRCS session_ids_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_store_health_test SRCS store_health_test.cc DEPS session_lib LABELS unit)
ttr_cc_test(NAME session_conversation_test SRCS conversation_test.cc
  DEPS session_service ttr_common_server language_lib dialogue_service LABELS unit)
ttr_cc_test(NAME session_redis_test SRCS redis_session_test.cc
  DEPS session_service ttr_common_server ttr_test_util language_lib dialogue_service LABELS unit)
ttr_cc_benchmark(NAME session_benchmark SRCS session_benchmark.cc
  DEPS session_service ttr_common_server language_lib dialogue_service)
ttr_cc_test(NAME session_converse_test SRCS converse_test.cc
  DEPS session_service ttr_common_server ttr_test_util language_lib dialogue_service LABELS unit)
add_dependencies(session_converse_test ttr-client)
ttr_cc_test(NAME session_stack_conversation_test SRCS stack_conversation_test.cc
  DEPS ttr_test_util ttr_grpc_tools ttr_protos LABELS e2e)
add_dependencies(session_stack_conversation_test ttr-stack ttr-captioning ttr-language
  ttr-grounding ttr-dialogue ttr-session)
ttr_cc_test(NAME session_console_test SRCS console_test.cc DEPS session_console LABELS unit)
ttr_cc_test(NAME session_console_flags_test SRCS console_flags_test.cc
  DEPS session_console_flags LABELS unit)
# Who may touch which session: a real TLS server with bearer tokens (openssl makes the certificate).
ttr_cc_test(NAME session_authorization_test SRCS authorization_test.cc
  DEPS session_service ttr_common_server ttr_common_authorization grpc_health_client_proto
       language_lib dialogue_service LABELS unit)
ttr_cc_test(NAME session_bounded_work_test SRCS bounded_work_test.cc
  DEPS session_service ttr_common_server language_lib dialogue_service LABELS unit)
# ttr-stack's direct backends over the real handlers and models (lean GroundRequests ground alike).
ttr_cc_test(NAME session_local_backends_test SRCS local_backends_test.cc
  DEPS stack_local_backends LABELS unit)
# One cold Resolve over 100 ... 10,000 regions of distinct captions against a real ttr-stack.
ttr_cc_benchmark(NAME large_scene_benchmark SRCS large_scene_benchmark.cc
  DEPS ttr_test_util ttr_grpc_tools ttr_protos)
# Large scenes and the 10,000-region attack against a real ttr-stack (loopback, free port).
ttr_cc_test(NAME session_large_scene_test SRCS large_scene_test.cc
  DEPS ttr_test_util ttr_grpc_tools ttr_protos LABELS e2e)
add_dependencies(session_large_scene_test ttr-stack)
# Timing assertions (5 s turns, 100 ms p99): run alone, not beside other tests (ctest -j).
set_tests_properties(session_large_scene_test PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
