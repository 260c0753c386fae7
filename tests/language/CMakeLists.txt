# Tests for services/language.
ttr_cc_test(NAME language_crf_test SRCS crf_test.cc DEPS language_lib LABELS unit)
ttr_cc_test(NAME language_embeddings_test SRCS embeddings_test.cc DEPS language_lib LABELS unit)
ttr_cc_test(NAME language_corpus_test SRCS corpus_test.cc DEPS language_lib LABELS unit)
ttr_cc_test(NAME language_features_test SRCS features_test.cc DEPS language_lib LABELS unit)
ttr_cc_test(NAME language_analyzer_test SRCS analyzer_test.cc DEPS language_lib LABELS unit)
ttr_cc_test(NAME language_service_test SRCS language_service_test.cc
  DEPS language_service ttr_common_server LABELS unit)
ttr_cc_test(NAME language_annotate_bounds_test SRCS annotate_bounds_test.cc
  DEPS language_service ttr_common_server LABELS unit)
ttr_cc_benchmark(NAME language_benchmark SRCS language_benchmark.cc DEPS language_lib)
ttr_cc_test(NAME language_e2e_test SRCS language_e2e_test.cc
  DEPS ttr_test_util ttr_language_proto gRPC::grpc++ LABELS e2e)
