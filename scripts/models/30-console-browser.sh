#!/usr/bin/env bash
# puppeteer-core (pinned) for the console's headless-browser test
# (tests/e2e/console_browser_test.sh), installed into <build>/console-test/ only,
# never globally. It drives Debian's chromium (scripts/packages.txt); it downloads
# no browser of its own. Honours TTR_BUILD_DIR (default build). Skips when present.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR="${TTR_BUILD_DIR:-build}"
PACKAGE="puppeteer-core@24.43.1"   # 24.x: runs on Node 18 and 20
DIR="$BUILD_DIR/console-test"
if [ -f "$DIR/node_modules/puppeteer-core/package.json" ] &&
   grep -q '"version": "24.43.1"' "$DIR/node_modules/puppeteer-core/package.json"; then
  exit 0
fi
command -v npm >/dev/null || { echo "30-console-browser: npm is not installed" >&2; exit 1; }
mkdir -p "$DIR"
[ -f "$DIR/package.json" ] || echo '{"name": "ttr-console-test", "private": true}' > "$DIR/package.json"
echo "30-console-browser: installing $PACKAGE into $DIR"
(cd "$DIR" && npm install --silent --no-audit --no-fund "$PACKAGE" >/dev/null)
