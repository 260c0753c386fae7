ttr_cc_library(NAME ttr_eval_lib SRCS metrics.cc eval_flags.cc folds.cc clauses.cc
  DEPS ttr_common_json nlohmann_json::nlohmann_json absl::status absl::statusor absl::strings absl::flags)
# Each task adds its eval_<task>.cc to SRCS here (not to a library: tasks register
# themselves through static initialisers, which a static library would drop).
ttr_cc_binary(NAME ttr-eval SRCS eval_main.cc language_eval.cc eval_ambiguity.cc eval_questions.cc eval_labels.cc eval_instructions.cc eval_words.cc eval_answers.cc eval_detection.cc
  DEPS ttr_eval_lib ttr_common_flags grounding_eval_data grounding_wordnet grounding_proto_convert language_eval_lib dialogue_lib dialogue_service captioning_lib)
