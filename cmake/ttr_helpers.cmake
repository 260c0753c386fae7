# Small target helpers so each CMakeLists stays a few lines per target.
#   ttr_cc_library(NAME n SRCS a.cc b.cc DEPS x y)
#   ttr_cc_binary(NAME ttr-foo SRCS main.cc DEPS x)      -> build/bin/ttr-foo
#   ttr_cc_test(NAME foo_test SRCS foo_test.cc DEPS x)   -> gtest, registered with CTest
include_guard(GLOBAL)

function(ttr_cc_library)
  cmake_parse_arguments(A "" "NAME" "SRCS;DEPS" ${ARGN})
  add_library(${A_NAME} STATIC ${A_SRCS})
  target_include_directories(${A_NAME} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/gen)
  target_link_libraries(${A_NAME} PUBLIC ${A_DEPS})
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  ttr_use_pch(${A_NAME})
  ttr_unity(${A_NAME})
endfunction()

function(ttr_cc_binary)
  cmake_parse_arguments(A "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${A_NAME} ${A_SRCS})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS})
  if(TTR_JEMALLOC)
    target_link_libraries(${A_NAME} PRIVATE ttr_jemalloc_conf PkgConfig::JEMALLOC)
  endif()
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  ttr_use_pch(${A_NAME})
  ttr_unity(${A_NAME})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# LABELS: ctest labels (e.g. "unit", "e2e"). Tests run from the source root so
# they find data/ and deploy/ by relative path; TTR_BIN_DIR points at build/bin.
function(ttr_cc_test)
  cmake_parse_arguments(A "" "NAME" "SRCS;DEPS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SRCS})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  ttr_use_pch(${A_NAME} test)
  ttr_test_compile_options(${A_NAME})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${A_NAME} COMMAND ${A_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${A_NAME} PROPERTIES
    ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin;TTR_BUILD_DIR=${PROJECT_BINARY_DIR}"
    LABELS "${A_LABELS}" TIMEOUT 600)
endfunction()

function(ttr_cc_benchmark)
  cmake_parse_arguments(A "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${A_NAME} ${A_SRCS})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} benchmark::benchmark)
  if(TTR_JEMALLOC)
    target_link_libraries(${A_NAME} PRIVATE PkgConfig::JEMALLOC)  # As the servers run.
  endif()
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  ttr_use_pch(${A_NAME})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()
