#!/usr/bin/env bash
# Reproduces docs/performance.md: ttr-load against ttr-stack and against the
# multi-process stack (deploy/local/stack.sh, sessions in Redis), warm and cold.
#   clients/load/measure.sh [OUT_DIR]        (default /tmp/ttr-perf)
# Env: TTR_BIN_DIR (default build/bin), ROBOTS (100), DURATION (30s), WARMUP (5s),
#      TTR_BUILD_DIR (models: $TTR_BUILD_DIR/models, default build).
# Everything runs on loopback and stops by PID when done (or on error).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
BIN="${TTR_BIN_DIR:-$ROOT/build/bin}"
MODELS="${TTR_BUILD_DIR:-$ROOT/build}/models"
OUT="${1:-/tmp/ttr-perf}"
ROBOTS="${ROBOTS:-100}" DURATION="${DURATION:-30s}" WARMUP="${WARMUP:-5s}"
mkdir -p "$OUT"
export TTR_CAPTIONING_MODELS_DIR="$MODELS" TTR_LANGUAGE_MODELS_DIR="$MODELS"

free_base() {  # a base port with 6 free consecutive ports
  python3 - <<'PY'
import socket, random
for _ in range(200):
    base = random.randint(20000, 60000)
    socks = []
    try:
        for p in range(base, base + 6):
            s = socket.socket(); s.bind(("127.0.0.1", p)); socks.append(s)
        print(base); break
    except OSError:
        pass
    finally:
        for s in socks: s.close()
PY
}

load() {  # name address mode
  echo "== $1 ($3)"
  "$BIN/ttr-load" --address="$2" --robots="$ROBOTS" --duration="$DURATION" --warmup="$WARMUP" \
    --mode="$3" --report="$OUT/$1-$3.json" | tee "$OUT/$1-$3.txt" ||
    echo "!! $1 ($3): ttr-load reported failed RPCs (see $OUT/$1-$3.json)"
}

# 1. ttr-stack: the five services in one process.
STACK_PID=""
cleanup() {
  [ -n "$STACK_PID" ] && kill -TERM "$STACK_PID" 2>/dev/null && wait "$STACK_PID" 2>/dev/null || true
  [ -n "${TTR_RUN_DIR:-}" ] && deploy/local/stack.sh stop >/dev/null 2>&1 || true
}
trap cleanup EXIT
BASE=$(free_base)
"$BIN/ttr-stack" --address="127.0.0.1:$BASE" --log_level=warn >"$OUT/stack.log" 2>&1 &
STACK_PID=$!
"$BIN/ttr-client" wait --address="127.0.0.1:$BASE" --timeout=60s >/dev/null
load stack "127.0.0.1:$BASE" warm
load stack "127.0.0.1:$BASE" cold
kill -TERM "$STACK_PID"; wait "$STACK_PID" || true; STACK_PID=""

# 2. The multi-process stack with Redis sessions.
export TTR_BASE_PORT=$(free_base) TTR_RUN_DIR="$OUT/run" TTR_BIN_DIR="$BIN" TTR_LOG_LEVEL=warn
deploy/local/stack.sh start --redis
load multiprocess "127.0.0.1:$((TTR_BASE_PORT + 4))" warm
load multiprocess "127.0.0.1:$((TTR_BASE_PORT + 4))" cold
deploy/local/stack.sh stop
echo "reports in $OUT"
