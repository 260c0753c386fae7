# Included before project(): picks clang 14 when the caller chose no compiler
# (no -DCMAKE_CXX_COMPILER, no CXX in the environment) and it is installed.
# clang compiles this code base about 20 % faster than GCC 12 and much faster with
# the precompiled headers of cmake/ttr_build_speed.cmake (docs/performance.md "Build").
# -DCMAKE_CXX_COMPILER=g++ still builds everything.
include_guard(GLOBAL)
if(NOT DEFINED CMAKE_CXX_COMPILER AND NOT DEFINED ENV{CXX})
  find_program(TTR_CLANGXX NAMES clang++-14 clang++)
  if(TTR_CLANGXX)
    set(CMAKE_CXX_COMPILER ${TTR_CLANGXX})
  endif()
endif()
