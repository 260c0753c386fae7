cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/cmake/ttr_compiler.cmake)
project(ttr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(TTR_WARNINGS -Wall -Wextra)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ttr_helpers)
include(ttr_build_speed)

# All dependencies come from Debian bookworm packages (scripts/setup.sh).
find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)            # CMake's FindProtobuf module
find_package(gRPC CONFIG REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)  # prometheus-cpp-dev; brings civetweb::civetweb
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
pkg_check_modules(LINKGRAMMAR REQUIRED IMPORTED_TARGET link-grammar)
# jemalloc replaces glibc malloc in the binaries: a turn allocates and frees
# thousands of small protobuf objects, and glibc's free/consolidate was a third
# of the server's CPU (docs/performance.md). -DTTR_JEMALLOC=OFF links glibc's.
option(TTR_JEMALLOC "Link the binaries against jemalloc" ON)
option(TTR_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang 14 and libfuzzer-14-dev)" OFF)
if(TTR_FUZZ)
  # A fuzz build instruments every project source (coverage for libFuzzer, ASan and
  # UBSan, a UBSan report aborts) and links ASan's allocator instead of jemalloc.
  # Only tests/fuzz targets link libFuzzer's main (-fsanitize=fuzzer).
  set(TTR_JEMALLOC OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TTR_JEMALLOC)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
  add_library(ttr_jemalloc_conf OBJECT common/jemalloc_conf.cc)  # Linked by ttr_cc_binary.
endif()
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
add_library(wordnet::wordnet UNKNOWN IMPORTED)
set_target_properties(wordnet::wordnet PROPERTIES
  IMPORTED_LOCATION ${WORDNET_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${WORDNET_INCLUDE_DIR})
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

enable_testing()

ttr_define_pch_targets()
add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(lexicon)
add_subdirectory(services)
add_subdirectory(clients)
add_subdirectory(tools)
add_subdirectory(tests)
