# Dataset loading shared by `ttr-eval ambiguity` and the tuner.
ttr_cc_library(NAME grounding_eval_data SRCS ambiguity_data.cc
  DEPS grounding_lib language_lib ttr_common_json nlohmann_json::nlohmann_json absl::statusor absl::strings)
ttr_cc_binary(NAME ttr-tune SRCS tune_main.cc
  DEPS grounding_eval_data grounding_wordnet grounding_lib ttr_eval_lib ttr_common_flags absl::flags)
