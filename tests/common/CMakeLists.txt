ttr_cc_library(NAME ttr_test_util SRCS subprocess.cc DEPS absl::statusor absl::strings absl::time absl::synchronization)
ttr_cc_test(NAME validation_test SRCS validation_test.cc DEPS ttr_common_validation LABELS unit)
ttr_cc_test(NAME metrics_test SRCS metrics_test.cc DEPS ttr_eval_lib LABELS unit)
ttr_cc_test(NAME lru_cache_test SRCS lru_cache_test.cc DEPS ttr_common_status absl::synchronization absl::flat_hash_map LABELS unit)
