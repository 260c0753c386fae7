# libFuzzer targets (-DTTR_FUZZ=ON, clang 14 with libfuzzer-14-dev): the fuzzed
# sources are compiled into the target with -fsanitize=fuzzer,address so the
# fuzzer sees their coverage; everything else links as usual. CTest runs each
# for a bounded number of inputs from its seed corpus (label fuzz).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TTR_FUZZ=ON needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
endif()
add_executable(scene_input_fuzzer scene_input_fuzzer.cc
  ${PROJECT_SOURCE_DIR}/common/region_json.cc ${PROJECT_SOURCE_DIR}/common/json_fields.cc
  ${PROJECT_SOURCE_DIR}/common/validation.cc)
target_include_directories(scene_input_fuzzer PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/gen)
target_compile_options(scene_input_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(scene_input_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(scene_input_fuzzer PRIVATE ttr_session_proto nlohmann_json::nlohmann_json
  absl::status absl::statusor absl::strings)
set_target_properties(scene_input_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# libFuzzer writes new inputs into its corpus directory: run on a copy in the build tree.
add_test(NAME scene_input_fuzz
  COMMAND sh -c "rm -rf corpus && cp -r ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scene_input corpus && $<TARGET_FILE:scene_input_fuzzer> -runs=2000 -max_len=4096 corpus"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(scene_input_fuzz PROPERTIES LABELS fuzz TIMEOUT 300)
