#!/usr/bin/env bash
# Reproduces docs/performance.md: ttr-load against ttr-stack and against the
# multi-process stack (deploy/local/stack.sh, sessions in Redis), on the
# 60-region scenes of data/load/scenarios.json, warm and cold:
#   - latency: one robot on one connection (LAT_DURATION, default 15s);
#   - throughput: ROBOTS (default 100) closed-loop robots on 4 connections (DURATION, 30s);
# each with the cache hit rates (ttr_cache_lookups_total from /metrics) of the run.
#   clients/load/measure.sh [OUT_DIR]        (default /tmp/ttr-perf)
# Env: TTR_BIN_DIR (default build/bin), ROBOTS, DURATION, LAT_DURATION, WARMUP (5s),
#      TTR_BUILD_DIR (models: $TTR_BUILD_DIR/models, default build).
# Everything runs on loopback and stops by PID when done (or on error).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
BIN="${TTR_BIN_DIR:-$ROOT/build/bin}"
MODELS="${TTR_BUILD_DIR:-$ROOT/build}/models"
OUT="${1:-/tmp/ttr-perf}"
ROBOTS="${ROBOTS:-100}" DURATION="${DURATION:-30s}" WARMUP="${WARMUP:-5s}"
LAT_DURATION="${LAT_DURATION:-15s}"
mkdir -p "$OUT"
export TTR_CAPTIONING_MODELS_DIR="$MODELS" TTR_LANGUAGE_MODELS_DIR="$MODELS"

# The 60-region scenes only (the issue's "full turn with a 60-region scene").
SCENES="$OUT/scenarios-60.json"
python3 - "$SCENES" <<'PY'
import json, sys
d = json.load(open("data/load/scenarios.json"))
keep = [s for s in d["scenarios"] if len(s["regions"]) == 60]
assert keep, "data/load/scenarios.json has no 60-region scenario"
json.dump({"scenarios": keep}, open(sys.argv[1], "w"))
PY

free_base() { python3 scripts/free_ports.py 8; }  # a base port with 8 free consecutive ports

# Sum of ttr_cache_lookups_total per cache and result over the /metrics endpoints given.
scrape() {
  python3 - "$@" <<'PY'
import json, re, sys, urllib.request
totals = {}
for address in sys.argv[1:]:
    text = urllib.request.urlopen(f"http://{address}/metrics", timeout=5).read().decode()
    for m in re.finditer(r'^ttr_cache_lookups_total\{cache="(\w+)",result="(\w+)"\} (\S+)$', text, re.M):
        key = f"{m.group(1)}/{m.group(2)}"
        totals[key] = totals.get(key, 0) + float(m.group(3))
print(json.dumps(totals))
PY
}

# Hit rate per cache between two scrapes.
hit_rates() {
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
parts = []
for cache in sorted({k.split("/")[0] for k in b}):
    hit = b.get(cache + "/hit", 0) - a.get(cache + "/hit", 0)
    miss = b.get(cache + "/miss", 0) - a.get(cache + "/miss", 0)
    if hit + miss:
        parts.append(f"{cache} {100 * hit / (hit + miss):.1f}% of {int(hit + miss)}")
print("cache hit rates: " + (", ".join(parts) if parts else "no lookups"))
PY
}

run() {  # name address robots connections duration mode metrics-endpoints...
  local name="$1" address="$2" robots="$3" conns="$4" duration="$5" mode="$6"
  shift 6
  local before after
  before=$(scrape "$@")
  echo "== $name ($mode, $robots robots)"
  "$BIN/ttr-load" --address="$address" --scenarios="$SCENES" --robots="$robots" \
    --connections="$conns" --duration="$duration" --warmup="$WARMUP" --mode="$mode" \
    --report="$OUT/$name-$mode.json" | tee "$OUT/$name-$mode.txt" ||
    echo "!! $name ($mode): ttr-load reported failed RPCs (see $OUT/$name-$mode.json)"
  after=$(scrape "$@")
  hit_rates "$before" "$after" | tee -a "$OUT/$name-$mode.txt"
}

measure() {  # topology address metrics-endpoints...
  local topology="$1" address="$2"
  shift 2
  run "$topology-latency" "$address" 1 1 "$LAT_DURATION" warm "$@"
  run "$topology-latency" "$address" 1 1 "$LAT_DURATION" cold "$@"
  run "$topology-throughput" "$address" "$ROBOTS" 4 "$DURATION" warm "$@"
  run "$topology-throughput" "$address" "$ROBOTS" 4 "$DURATION" cold "$@"
}

STACK_PID=""
cleanup() {
  [ -n "$STACK_PID" ] && kill -TERM "$STACK_PID" 2>/dev/null && wait "$STACK_PID" 2>/dev/null || true
  [ -n "${TTR_RUN_DIR:-}" ] && deploy/local/stack.sh stop >/dev/null 2>&1 || true
}
trap cleanup EXIT

# 1. ttr-stack: the five services in one process, in-memory sessions.
BASE=$(free_base)
"$BIN/ttr-stack" --address="127.0.0.1:$BASE" --metrics_address="127.0.0.1:$((BASE + 1))" \
  --log_level=warn >"$OUT/stack.log" 2>&1 &
STACK_PID=$!
"$BIN/ttr-client" wait --address="127.0.0.1:$BASE" --timeout=60s >/dev/null
measure stack "127.0.0.1:$BASE" "127.0.0.1:$((BASE + 1))"
kill -TERM "$STACK_PID"; wait "$STACK_PID" || true; STACK_PID=""

# 2. The multi-process stack with Redis sessions; the caches live in language
#    (annotation), grounding (description) and session (session_annotation).
export TTR_BASE_PORT=$(free_base) TTR_RUN_DIR="$OUT/run" TTR_BIN_DIR="$BIN" TTR_LOG_LEVEL=warn
export TTR_METRICS_BASE_PORT=$(free_base)
deploy/local/stack.sh start --redis
measure multiprocess "127.0.0.1:$((TTR_BASE_PORT + 4))" \
  "127.0.0.1:$((TTR_METRICS_BASE_PORT + 1))" "127.0.0.1:$((TTR_METRICS_BASE_PORT + 2))" \
  "127.0.0.1:$((TTR_METRICS_BASE_PORT + 4))"
deploy/local/stack.sh stop
echo "reports in $OUT"
