#!/usr/bin/env bash
# Soak: ttr-load, cold (captions never seen before), against the multi-process
# stack with Redis sessions (deploy/local/stack.sh start --redis), MINUTES
# one-minute runs back to back; after each minute the RSS of every service
# process and of redis-server, and that minute's turn latency percentiles.
#   clients/load/soak.sh [OUT_DIR]          (default /tmp/ttr-soak)
# Env: MINUTES (30), ROBOTS (20), TTR_BIN_DIR (build/bin), TTR_BUILD_DIR (build).
# Loopback only; bounded by MINUTES; everything is stopped by PID at the end.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$ROOT"
BIN="${TTR_BIN_DIR:-$ROOT/build/bin}"
MODELS="${TTR_BUILD_DIR:-$ROOT/build}/models"
OUT="${1:-/tmp/ttr-soak}"
MINUTES="${MINUTES:-30}" ROBOTS="${ROBOTS:-20}"
mkdir -p "$OUT"
export TTR_CAPTIONING_MODELS_DIR="$MODELS" TTR_LANGUAGE_MODELS_DIR="$MODELS"
export TTR_BASE_PORT=$(python3 scripts/free_ports.py 8)
export TTR_RUN_DIR="$OUT/run" TTR_BIN_DIR="$BIN" TTR_LOG_LEVEL=warn
trap 'deploy/local/stack.sh stop >/dev/null 2>&1 || true' EXIT
deploy/local/stack.sh start --redis >/dev/null
SESSION="127.0.0.1:$((TTR_BASE_PORT + 4))"
rss() {  # name of a PID file in $TTR_RUN_DIR -> RSS in MB
  local pid; pid=$(cat "$TTR_RUN_DIR/$1.pid" 2>/dev/null || echo 0)
  awk '/^VmRSS/ {printf "%.0f", $2 / 1024}' "/proc/$pid/status" 2>/dev/null || echo "?"
}
echo "minute turns/s instruct_p50_ms instruct_p99_ms answer_p50_ms answer_p99_ms errors captioning_MB language_MB grounding_MB dialogue_MB session_MB redis_MB" |
  tee "$OUT/soak.tsv"
for m in $(seq 1 "$MINUTES"); do
  "$BIN/ttr-load" --address="$SESSION" --robots="$ROBOTS" --connections=4 --duration=60s \
    --warmup=0s --floor_duration=0s --mode=cold --robot_prefix="soak-$m-" \
    --report="$OUT/minute-$m.json" >"$OUT/minute-$m.txt" 2>&1 || true
  python3 - "$OUT/minute-$m.json" "$m" \
    "$(rss captioning) $(rss language) $(rss grounding) $(rss dialogue) $(rss session) $(rss redis)" <<'PY' | tee -a "$OUT/soak.tsv"
import json, sys
r = json.load(open(sys.argv[1]))
rpcs = r.get("rpcs", {})
turns = sum(rpcs.get(k, {}).get("per_second", 0) for k in ("Instruct", "Answer", "Observe"))
i, a = rpcs.get("Instruct", {}), rpcs.get("Answer", {})
print(sys.argv[2], round(turns, 1), round(i.get("p50_ms", 0), 1), round(i.get("p99_ms", 0), 1),
      round(a.get("p50_ms", 0), 1), round(a.get("p99_ms", 0), 1), r.get("error_count", "?"), sys.argv[3])
PY
done
