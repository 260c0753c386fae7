# libFuzzer targets (-DTTR_FUZZ=ON, clang 14 with libfuzzer-14-dev). The top-level
# CMakeLists instruments every project source in a fuzz build, so a target just links
# the libraries it fuzzes. Each target gets a bounded CTest run (label fuzz) over a
# copy of its seed corpus tests/fuzz/corpus/<corpus>/: scripts/fuzz.sh builds and runs
# them in build-fuzz/, docs/operations.md "Fuzzing" has the longer runs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TTR_FUZZ=ON needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
endif()
# Seconds each bounded CTest run fuzzes for (after its seeds).
set(TTR_FUZZ_SECONDS 30 CACHE STRING "Seconds of each bounded fuzz test")
# Trained language models for instruction_fuzzer (scripts/build_models.sh writes them).
set(TTR_FUZZ_MODELS ${PROJECT_SOURCE_DIR}/build/models CACHE PATH "Models dir for the fuzz tests")
# Builds every fuzz target: ninja -C build-fuzz ttr_fuzzers
add_custom_target(ttr_fuzzers)

# ttr_fuzz_target(NAME foo_fuzzer SRCS foo_fuzzer.cc DEPS libs CORPUS foo
#                 [MAX_LEN bytes] [ENV VAR=value...])
function(ttr_fuzz_target)
  cmake_parse_arguments(A "" "NAME;CORPUS;MAX_LEN" "SRCS;DEPS;ENV" ${ARGN})
  if(NOT A_MAX_LEN)
    set(A_MAX_LEN 4096)
  endif()
  add_executable(${A_NAME} ${A_SRCS})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS})
  target_link_options(${A_NAME} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  ttr_use_pch(${A_NAME})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # libFuzzer adds new inputs to its corpus directory: run on a copy in the build tree.
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${A_NAME}.corpus)
  add_test(NAME ${A_NAME}
    COMMAND sh -c "rm -rf '${dir}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${A_CORPUS}' '${dir}' && exec '$<TARGET_FILE:${A_NAME}>' -max_total_time=${TTR_FUZZ_SECONDS} -max_len=${A_MAX_LEN} -timeout=25 -print_final_stats=1 '${dir}'"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${A_NAME} PROPERTIES LABELS fuzz TIMEOUT 600 ENVIRONMENT "${A_ENV}")
  add_dependencies(ttr_fuzzers ${A_NAME})
endfunction()

ttr_fuzz_target(NAME scene_input_fuzzer SRCS scene_input_fuzzer.cc CORPUS scene_input
  DEPS ttr_common_json ttr_common_validation ttr_session_proto nlohmann_json::nlohmann_json)
ttr_fuzz_target(NAME tokenizer_fuzzer SRCS tokenizer_fuzzer.cc CORPUS tokenizer MAX_LEN 1024
  DEPS dialogue_lib ttr_lexicon)
ttr_fuzz_target(NAME instruction_fuzzer SRCS instruction_fuzzer.cc CORPUS instruction MAX_LEN 1024
  DEPS language_proto_convert language_lib ENV TTR_MODELS=${TTR_FUZZ_MODELS})
ttr_fuzz_target(NAME answer_fuzzer SRCS answer_fuzzer.cc CORPUS answer MAX_LEN 1024
  DEPS dialogue_lib)
ttr_fuzz_target(NAME image_decode_fuzzer SRCS image_decode_fuzzer.cc CORPUS image_decode
  MAX_LEN 65536 DEPS captioning_lib)
ttr_fuzz_target(NAME proto_convert_fuzzer SRCS proto_convert_fuzzer.cc CORPUS proto_convert
  DEPS grounding_proto_convert dialogue_proto_convert ttr_common_phrase)
