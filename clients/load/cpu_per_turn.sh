#!/usr/bin/env bash
# Server CPU per turn (the steadier figure on a shared machine): utime + stime of
# ttr-stack, then of the multi-process stack (5 processes + Redis), from /proc over
# 10 s of one robot (ttr-load --robots=1, warm then cold) after a 3 s warm-up,
# divided by the turns; also the processes' resident memory. Loopback, free ports.
#   clients/load/cpu_per_turn.sh BIN_DIR LABEL    (results in /tmp/ttr-cpu-LABEL/result.txt)
set -u
BIN="$1"; LABEL="$2"; OUT=/tmp/ttr-cpu-$LABEL; mkdir -p "$OUT"
cd "$(dirname "$0")/../.."
export TTR_CAPTIONING_MODELS_DIR=build/models TTR_LANGUAGE_MODELS_DIR=build/models
python3 - "$OUT/scen.json" <<'PY'
import json, sys
d = json.load(open("data/load/scenarios.json"))
json.dump({"scenarios": [s for s in d["scenarios"] if len(s["regions"]) == 60]}, open(sys.argv[1], "w"))
PY
# Clock ticks (user + system) of the given processes.
cpu() { local t=0; for p in "$@"; do read -r a b < <(awk '{print $14, $15}' /proc/$p/stat); t=$((t + a + b)); done; echo $t; }
load() { # name address pids...
  local name=$1 addr=$2; shift 2
  for mode in warm cold; do
    local c0=$(cpu "$@")
    "$BIN/ttr-load" --address=$addr --scenarios=$OUT/scen.json --robots=1 --connections=1 --duration=10s --warmup=0s --floor_duration=0s --mode=$mode --report=$OUT/$name-$mode.json > $OUT/$name-$mode.txt 2>&1
    local c1=$(cpu "$@")
    echo "$name $mode ticks=$((c1-c0)) $(grep -E '^(Instruct|Observe|Answer|Cancel) ' $OUT/$name-$mode.txt | awk '{n+=$2} END {print "turns=" n}') load=$(cut -d' ' -f1 /proc/loadavg)" >> $OUT/result.txt
  done
}
: > $OUT/result.txt
BASE=$(python3 scripts/free_ports.py 8)
"$BIN/ttr-stack" --address=127.0.0.1:$BASE --log_level=warn > $OUT/stack.log 2>&1 &
PID=$!
"$BIN/ttr-client" wait --address=127.0.0.1:$BASE --timeout=60s > /dev/null
# warm-up so both modes start from the same state
"$BIN/ttr-load" --address=127.0.0.1:$BASE --scenarios=$OUT/scen.json --robots=1 --connections=1 --duration=3s --warmup=0s --floor_duration=0s --mode=warm > /dev/null 2>&1
load stack 127.0.0.1:$BASE $PID
kill -TERM $PID; wait $PID 2>/dev/null
export TTR_BASE_PORT=$(python3 scripts/free_ports.py 8) TTR_RUN_DIR="$OUT/run" TTR_BIN_DIR="$BIN" TTR_LOG_LEVEL=warn
deploy/local/stack.sh start --redis > /dev/null
PIDS="$(cat $OUT/run/*.pid | tr '\n' ' ')"
"$BIN/ttr-load" --address=127.0.0.1:$((TTR_BASE_PORT+4)) --scenarios=$OUT/scen.json --robots=1 --connections=1 --duration=3s --warmup=0s --floor_duration=0s --mode=warm > /dev/null 2>&1
load multi 127.0.0.1:$((TTR_BASE_PORT+4)) $PIDS
for p in $PIDS; do echo "rss $(cat /proc/$p/comm) $(grep VmRSS /proc/$p/status)" >> $OUT/result.txt; done
deploy/local/stack.sh stop > /dev/null
