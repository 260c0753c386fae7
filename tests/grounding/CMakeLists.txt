# Tests for services/grounding.
ttr_cc_test(NAME grounding_matching_test SRCS matching_test.cc DEPS grounding_lib LABELS unit)
ttr_cc_test(NAME grounding_similarity_test SRCS similarity_test.cc DEPS grounding_lib LABELS unit)
ttr_cc_test(NAME grounding_grounder_test SRCS grounder_test.cc identity_test.cc DEPS grounding_lib LABELS unit)
ttr_cc_test(NAME grounding_params_test SRCS params_test.cc DEPS grounding_lib LABELS unit)
ttr_cc_test(NAME grounding_service_test SRCS grounding_service_test.cc
  DEPS grounding_service ttr_common_server LABELS unit)
ttr_cc_benchmark(NAME grounding_benchmark SRCS ground_benchmark.cc
  DEPS grounding_lib grounding_wordnet language_lib nlohmann_json::nlohmann_json)
ttr_cc_test(NAME grounding_wordnet_lexicon_test SRCS wordnet_lexicon_test.cc DEPS grounding_wordnet LABELS unit)
# The committed dev set is exactly what the generator writes (no hand edits).
add_test(NAME grounding_dataset_fresh
  COMMAND sh -c "python3 data/grounding/generate.py --out '${CMAKE_CURRENT_BINARY_DIR}/dev.jsonl' > /dev/null && cmp '${CMAKE_CURRENT_BINARY_DIR}/dev.jsonl' data/grounding/dev.jsonl"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(grounding_dataset_fresh PROPERTIES LABELS unit TIMEOUT 120)
