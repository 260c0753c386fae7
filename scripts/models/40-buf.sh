#!/usr/bin/env bash
# buf (pinned) for the contract checks (tests/proto/buf_test.sh: buf lint and buf
# breaking on proto/), from npm's @bufbuild/buf, which ships the prebuilt binary in
# a per-platform package. Installed into <build>/buf/ only, never globally; npm's
# own cache (~/.npm) serves repeat installs offline. Honours TTR_BUILD_DIR (default
# build). Skips when the pinned version is present.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR="${TTR_BUILD_DIR:-build}"
VERSION="1.76.0"
PACKAGE="@bufbuild/buf@$VERSION"
DIR="$BUILD_DIR/buf"
BUF="$DIR/node_modules/.bin/buf"
if [ -x "$BUF" ] && [ "$("$BUF" --version 2>/dev/null)" = "$VERSION" ]; then
  exit 0
fi
command -v npm >/dev/null || { echo "40-buf: npm is not installed" >&2; exit 1; }
mkdir -p "$DIR"
[ -f "$DIR/package.json" ] || echo '{"name": "ttr-buf", "private": true}' > "$DIR/package.json"
echo "40-buf: installing $PACKAGE into $DIR"
(cd "$DIR" && npm install --silent --no-audit --no-fund --prefer-offline --save-exact "$PACKAGE" >/dev/null)
[ "$("$BUF" --version)" = "$VERSION" ] || { echo "40-buf: $BUF is not version $VERSION" >&2; exit 1; }
