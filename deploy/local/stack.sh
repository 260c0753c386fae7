#!/usr/bin/env bash
# The multi-process stack on loopback: the five services as separate processes,
# wired with the same environment variables that deploy/docker-compose.yml sets.
#   deploy/local/stack.sh start [--redis]   start, wait until all are SERVING
#   deploy/local/stack.sh stop              stop by PID (SIGTERM, then wait)
#   deploy/local/stack.sh status
# Env: TTR_BASE_PORT (default 50061; services take BASE..BASE+4, redis BASE+5),
#      TTR_RUN_DIR (default deploy/local/run: PID files and logs), TTR_BIN_DIR,
#      TTR_METRICS_BASE_PORT (optional: service i serves /metrics on BASE+i,
#      in the order captioning language grounding dialogue session).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BIN="${TTR_BIN_DIR:-$ROOT/build/bin}"
RUN="${TTR_RUN_DIR:-$ROOT/deploy/local/run}"
BASE="${TTR_BASE_PORT:-50061}"
SERVICES=(captioning language grounding dialogue session)
mkdir -p "$RUN"

port_of() { case "$1" in captioning) echo $BASE;; language) echo $((BASE+1));;
  grounding) echo $((BASE+2));; dialogue) echo $((BASE+3));; session) echo $((BASE+4));;
  redis) echo $((BASE+5));; esac; }

# The environment the compose file sets, with loopback addresses.
export TTR_CAPTIONING_ADDRESS="127.0.0.1:$(port_of captioning)"
export TTR_LANGUAGE_ADDRESS="127.0.0.1:$(port_of language)"
export TTR_GROUNDING_ADDRESS="127.0.0.1:$(port_of grounding)"
export TTR_DIALOGUE_ADDRESS="127.0.0.1:$(port_of dialogue)"

stop_pid() {
  local f="$1" pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid"
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
  fi
  rm -f "$f"
}

case "${1:-}" in
  start)
    if [ "${2:-}" = "--redis" ]; then
      # Append-only file in $RUN (fsync every second): sessions survive a Redis restart.
      redis-server --port "$(port_of redis)" --bind 127.0.0.1 --dir "$RUN" \
        --appendonly yes --appendfsync everysec --daemonize no >"$RUN/redis.log" 2>&1 &
      echo $! >"$RUN/redis.pid"
      export TTR_SESSION_STORE="redis" TTR_SESSION_REDIS_ADDRESS="127.0.0.1:$(port_of redis)"
    fi
    i=0
    for s in "${SERVICES[@]}"; do
      metrics=""
      [ -n "${TTR_METRICS_BASE_PORT:-}" ] && metrics="127.0.0.1:$((TTR_METRICS_BASE_PORT + i))"
      TTR_ADDRESS="127.0.0.1:$(port_of "$s")" TTR_METRICS_ADDRESS="$metrics" \
        "$BIN/ttr-$s" >"$RUN/$s.log" 2>&1 &
      echo $! >"$RUN/$s.pid"
      i=$((i + 1))
    done
    for s in "${SERVICES[@]}"; do
      svc="ttr.v1.$(tr '[:lower:]' '[:upper:]' <<<"${s:0:1}")${s:1}Service"
      if ! "$BIN/ttr-client" wait --address="127.0.0.1:$(port_of "$s")" --service="$svc" \
          --timeout=60s >/dev/null; then
        echo "$s did not become SERVING; its log:"; tail -20 "$RUN/$s.log"
        "$0" stop; exit 1
      fi
      echo "$svc SERVING on 127.0.0.1:$(port_of "$s") (PID $(cat "$RUN/$s.pid"))"
    done
    echo "session (the entry point): 127.0.0.1:$(port_of session); stop: deploy/local/stack.sh stop"
    ;;
  stop)
    for s in session "${SERVICES[@]}" redis; do stop_pid "$RUN/$s.pid"; done
    echo "stopped"
    ;;
  status)
    for s in "${SERVICES[@]}"; do
      printf '%-11s ' "$s"; "$BIN/ttr-client" health --address="127.0.0.1:$(port_of "$s")" \
        --service="ttr.v1.$(tr '[:lower:]' '[:upper:]' <<<"${s:0:1}")${s:1}Service" || true
    done
    ;;
  *) echo "usage: deploy/local/stack.sh start [--redis] | stop | status"; exit 2 ;;
esac
