#!/usr/bin/env bash
# Runs the whole test suite on a fresh or built machine: setup (install + build),
# then every CTest test. Tests start what they need themselves (servers and
# redis-server on free loopback ports, stopped by PID). Exits non-zero on failure.
# Then the fuzz targets' bounded runs in a separate clang build (scripts/fuzz.sh;
# TTR_SKIP_FUZZ=1 skips them, as do extra ctest args).
#   scripts/test.sh [extra ctest args, e.g. -L unit]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest --output-on-failure --timeout 900 -j "${TTR_TEST_JOBS:-2}" "$@")
if [ $# -eq 0 ] && [ -z "${TTR_SKIP_FUZZ:-}" ]; then scripts/fuzz.sh; fi
