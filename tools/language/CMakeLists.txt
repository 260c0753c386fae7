# Builders of the language model artefacts (run by scripts/models/10-language.sh).
ttr_cc_binary(NAME ttr-train-language SRCS train_language.cc
  DEPS language_lib ttr_common_json absl::flags absl::flags_parse)
# Grammar baselines and cross-validation helpers for ttr-eval.
ttr_cc_library(NAME language_eval_lib SRCS grammar_baseline.cc DEPS language_lib)
ttr_cc_binary(NAME ttr-build-vectors SRCS build_vectors.cc DEPS absl::flags absl::flags_parse absl::strings)
