# ttr-eval as a process: bad dataset lines reported and skipped, the rest evaluated.
ttr_cc_test(NAME eval_test SRCS eval_test.cc DEPS ttr_test_util absl::time LABELS unit)
add_dependencies(eval_test ttr-eval)
ttr_cc_test(NAME folds_test SRCS folds_test.cc DEPS ttr_eval_lib LABELS unit)
ttr_cc_test(NAME clauses_test SRCS clauses_test.cc DEPS ttr_eval_lib LABELS unit)
