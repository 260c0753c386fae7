# Tests for clients/ (robot client, ttr-client, ttr-load) and the metrics in common/.
ttr_cc_test(NAME robot_client_test SRCS robot_client_test.cc
  DEPS ttr_robot_client ttr_common_server ttr_session_proto LABELS unit)
ttr_cc_test(NAME client_metrics_test SRCS metrics_test.cc
  DEPS ttr_common_metrics ttr_common_server ttr_session_proto LABELS unit)
