#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang 14 in build-fuzz/ and runs
# their bounded CTest runs (label fuzz, TTR_FUZZ_SECONDS each, default 30). Needs
# the models in build/models (scripts/setup.sh) for instruction_fuzzer. Called by
# scripts/test.sh; exits non-zero when a target fails to build or finds a crash.
#   scripts/fuzz.sh                     build and run every target
#   TTR_FUZZ_SECONDS=5 scripts/fuzz.sh  shorter runs
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DTTR_FUZZ=ON -DTTR_FUZZ_SECONDS="${TTR_FUZZ_SECONDS:-30}" "${launcher[@]}" >/dev/null
t0=$SECONDS
ninja -C build-fuzz -j "${TTR_JOBS:-2}" ttr_fuzzers   # Only the fuzz targets and what they link.
echo "fuzz: build took $((SECONDS - t0)) s"
t0=$SECONDS
ctest --test-dir build-fuzz -L fuzz --output-on-failure -j "${TTR_TEST_JOBS:-2}"
echo "fuzz: runs took $((SECONDS - t0)) s"
