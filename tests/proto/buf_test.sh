#!/usr/bin/env bash
# Contract checks with buf (proto/buf.yaml; buf from scripts/models/40-buf.sh).
#   buf_test.sh contracts  buf lint proto/, then buf breaking proto/ against the
#                          contracts of the previous main (below). Fails on any finding.
#   buf_test.sh planted    the check itself: on copies of proto/, a removed field and a
#                          changed field type in session.proto must fail buf breaking,
#                          an added field and no change must pass.
# The previous main: TTR_BUF_AGAINST (any buf input) when set; on a branch, the commit
# where it forks from main (or origin/main); on main itself (CI's clean clone), HEAD's
# first parent, i.e. main before the last merge. A shallow clone without that commit
# fails naming the fix; a tree without git history is skipped (exit 77).
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR="${TTR_BUILD_DIR:-build}"
BUF="$BUILD_DIR/buf/node_modules/.bin/buf"
[ -x "$BUF" ] || TTR_BUILD_DIR="$BUILD_DIR" bash scripts/models/40-buf.sh
fail() { echo "FAIL: $*" >&2; exit 1; }

previous_main() {  # Prints a buf input holding the previous main's proto/.
  if [ -n "${TTR_BUF_AGAINST:-}" ]; then echo "$TTR_BUF_AGAINST"; return; fi
  if ! git rev-parse --git-dir >/dev/null 2>&1; then
    echo "SKIPPED: not a git checkout, so there is no previous main to compare with" \
         "(set TTR_BUF_AGAINST to a buf input, e.g. a directory of the old protos)" >&2
    exit 77
  fi
  local head main base
  head="$(git rev-parse HEAD)"
  main="$(git rev-parse -q --verify main^{commit} || git rev-parse -q --verify origin/main^{commit} || true)"
  base=""
  if [ -n "$main" ] && [ "$main" != "$head" ]; then base="$(git merge-base HEAD "$main" || true)"; fi
  if [ -z "$base" ] || [ "$base" = "$head" ]; then
    if ! base="$(git rev-parse -q --verify HEAD^1^{commit})"; then
      if [ "$(git rev-parse --is-shallow-repository)" = true ]; then
        fail "shallow clone: HEAD's parent is not here, so the previous main's contracts" \
             "are unknown. Run 'git fetch --unshallow' (or clone without --depth)."
      fi
      echo "SKIPPED: HEAD is the first commit; there is no previous main" >&2
      exit 77
    fi
  fi
  echo "comparing with $(git log -1 --format='%h %s' "$base")" >&2
  echo ".git#ref=$base,subdir=proto"
}

contracts() {
  "$BUF" lint proto || fail "buf lint proto: the findings above (rules in proto/buf.yaml)"
  echo "ok   buf lint proto"
  local against
  against="$(previous_main)"
  "$BUF" breaking proto --against "$against" ||
    fail "buf breaking: the changes above break clients of the previous main's contracts" \
         "(a breaking change needs a new package, e.g. ttr.v2)"
  echo "ok   buf breaking proto --against '$against'"
}

planted() {
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  cp -r proto "$tmp/old"
  local session=ttr/v1/session.proto
  # case NAME SED-SCRIPT EXPECT(pass|fail) [PATTERN buf must print]
  run_case() {
    rm -rf "$tmp/new" && cp -r "$tmp/old" "$tmp/new"
    [ -z "$2" ] || sed -i "$2" "$tmp/new/$session"
    if [ -n "$2" ] && cmp -s "$tmp/old/$session" "$tmp/new/$session"; then
      fail "$1: the edit did not apply to $session (update this test)"
    fi
    local out rc=0
    out="$("$BUF" breaking "$tmp/new" --against "$tmp/old" 2>&1)" || rc=$?
    if [ "$3" = pass ]; then
      [ "$rc" -eq 0 ] || fail "$1: buf breaking should pass, got exit $rc: $out"
    else
      [ "$rc" -ne 0 ] || fail "$1: buf breaking should fail but passed"
      grep -q -- "$4" <<<"$out" || fail "$1: buf breaking failed without naming '$4': $out"
    fi
    echo "ok   $1 (buf breaking exit $rc)"
  }
  run_case "no change passes" "" pass
  run_case "a new field passes" \
    '/^message EndSessionResponse {/a\  optional string note = 2;' pass
  run_case "a removed field fails" \
    '/^message GetSessionRequest {/,/^}/{/optional string robot_id = 1;/d}' fail \
    'Previously present field "1" with name "robot_id" on message "GetSessionRequest" was deleted'
  run_case "a changed field type fails" \
    '/^message SessionInfo {/,/^}/s/optional int64 turn = 3;/optional int32 turn = 3;/' fail \
    'on message "SessionInfo" changed type from "int64" to "int32"'
}

case "${1:-}" in
  contracts) contracts ;;
  planted) planted ;;
  *) echo "usage: $0 contracts|planted" >&2; exit 2 ;;
esac
