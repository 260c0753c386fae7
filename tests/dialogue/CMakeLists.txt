# Tests for services/dialogue. Targets use ttr_cc_test(...).
ttr_cc_test(NAME dialogue_text_test SRCS text_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_question_test SRCS question_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_interpret_test SRCS interpret_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_sayings_test SRCS sayings_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_service_test SRCS dialogue_service_test.cc
  DEPS dialogue_service ttr_common_server LABELS unit)
# The committed answers set is what its generator writes (deterministic).
add_test(NAME dialogue_answers_data_fresh
  COMMAND python3 ${PROJECT_SOURCE_DIR}/data/dialogue/generate_answers.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(dialogue_answers_data_fresh PROPERTIES LABELS unit TIMEOUT 60)
ttr_cc_benchmark(NAME dialogue_benchmark SRCS dialogue_benchmark.cc DEPS dialogue_lib)
ttr_cc_test(NAME dialogue_relations_test SRCS relations_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_option_labels_test SRCS option_labels_test.cc DEPS dialogue_lib LABELS unit)
ttr_cc_test(NAME dialogue_spatial_dialogue_test SRCS spatial_dialogue_test.cc DEPS dialogue_lib
  LABELS unit)
ttr_cc_test(NAME dialogue_decide_test SRCS decide_test.cc DEPS dialogue_lib LABELS unit)
foreach(stage cues normalize cue_tagger clauses references soft_match resolve rewrite criteria)
  ttr_cc_test(NAME dialogue_${stage}_test SRCS ${stage}_test.cc DEPS dialogue_lib LABELS unit)
endforeach()
