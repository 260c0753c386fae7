#!/usr/bin/env bash
# ctest wrapper of console_browser_test.cjs: skips (exit 77) only when chromium is
# absent, installs puppeteer-core into <build>/console-test when missing
# (scripts/models/30-console-browser.sh), then runs the browser test.
set -euo pipefail
cd "$(dirname "$0")/../.."
export TTR_BUILD_DIR="${TTR_BUILD_DIR:-build}" TTR_BIN_DIR="${TTR_BIN_DIR:-build/bin}"
CHROMIUM="${TTR_CHROMIUM:-$(command -v chromium || true)}"
if [ -z "$CHROMIUM" ]; then
  echo "SKIPPED: chromium is not installed (Debian package chromium, in scripts/packages.txt)"
  exit 77
fi
export TTR_CHROMIUM="$CHROMIUM"
bash scripts/models/30-console-browser.sh
exec node tests/e2e/console_browser_test.cjs
