# Build speed (docs/performance.md "Build"): one set of precompiled headers shared
# by every target, the mold linker, and ccache for rebuilds.
#   -DTTR_PCH=OFF     no precompiled headers
#   -DTTR_MOLD=OFF    the default linker
#   -DTTR_CCACHE=OFF  no compiler cache
include_guard(GLOBAL)
option(TTR_PCH "Precompile the heavy third-party and generated headers once" ON)
option(TTR_MOLD "Link with mold when it is installed" ON)
option(TTR_CCACHE "Compile through ccache when it is installed" ON)
# Test sources (not the libraries they test) compile at -O0: optimising gtest's
# templates was two thirds of a test's compile time, and the code under test keeps
# the build type's optimisation in its libraries.
option(TTR_OPTIMIZE_TESTS "Compile test sources with the build type's optimisation" OFF)
# Libraries and binaries compile their sources as one unity translation unit each
# (batches of 8): shared headers and inline functions are compiled once per target.
option(TTR_UNITY "Unity builds of the project's libraries and binaries" ON)

if(TTR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(TTR_CCACHE_PROGRAM ccache)
  if(TTR_CCACHE_PROGRAM)
    # The sloppiness lets ccache cache translation units that use a precompiled header.
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${TTR_CCACHE_PROGRAM})
  endif()
endif()

if(TTR_MOLD)
  find_program(TTR_MOLD_PROGRAM mold)
  if(TTR_MOLD_PROGRAM)
    add_link_options(-fuse-ld=mold)
  endif()
endif()

# Every target compiles with the same definitions so one precompiled header fits
# all of them (these come from spdlog's, fmt's and prometheus-cpp's usage requirements).
add_compile_definitions(FMT_SHARED SPDLOG_COMPILED_LIB SPDLOG_FMT_EXTERNAL SPDLOG_SHARED_LIB
                        CIVETWEB_DLL_IMPORTS _FILE_OFFSET_BITS=64)
add_compile_options(-pthread)  # Threads::Threads gives it to most targets; clang checks it matches.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The precompiled header does not record file times, so ccache can reuse it.
  add_compile_options(-Xclang -fno-pch-timestamp)
endif()

# ttr_pch_target(NAME n HEADER h DEPS targets) defines one precompiled header.
function(ttr_pch_target)
  cmake_parse_arguments(A "" "NAME;HEADER" "DEPS" ${ARGN})
  add_library(${A_NAME} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch/anchor.cc)
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS})
  target_include_directories(${A_NAME} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/gen)
  target_compile_options(${A_NAME} PRIVATE ${TTR_WARNINGS})
  target_precompile_headers(${A_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/pch/${A_HEADER})
endfunction()

# Called before add_subdirectory(proto): ttr_pch_base (third-party headers, for the
# generated code), ttr_pch (plus the generated ttr.v1 headers) and ttr_pch_test
# (plus GoogleTest).
function(ttr_define_pch_targets)
  if(NOT TTR_PCH)
    return()
  endif()
  set(third_party protobuf::libprotobuf gRPC::grpc++ absl::flags absl::status absl::statusor
      absl::strings absl::str_format absl::synchronization absl::time absl::flat_hash_map
      absl::flat_hash_set spdlog::spdlog nlohmann_json::nlohmann_json)
  ttr_pch_target(NAME ttr_pch_base HEADER base.h DEPS ${third_party})
  ttr_pch_target(NAME ttr_pch HEADER protos.h DEPS ${third_party})
  add_dependencies(ttr_pch ttr_proto_gen)
  ttr_pch_target(NAME ttr_pch_test HEADER tests.h DEPS ${third_party} GTest::gmock GTest::gtest)
  add_dependencies(ttr_pch_test ttr_proto_gen)
  ttr_test_compile_options(ttr_pch_test)
endfunction()

# ttr_use_pch(target [base|test]): `target` reuses one of the shared precompiled headers.
function(ttr_use_pch target)
  if(NOT TTR_PCH)
    return()
  endif()
  set(from ttr_pch)
  if(ARGC GREATER 1)
    set(from ttr_pch_${ARGV1})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${from})
endfunction()

# The options every test source gets (and the test precompiled header with them).
function(ttr_test_compile_options target)
  if(NOT TTR_OPTIMIZE_TESTS)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

# ttr_unity(target): one or a few unity translation units for `target` (TTR_UNITY).
function(ttr_unity target)
  if(TTR_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
