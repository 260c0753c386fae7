#!/usr/bin/env bash
# Starts / stops the embedded stack (ttr-stack: all five services, one port).
#   scripts/stack.sh start [ADDRESS]   default 127.0.0.1:50051 (env TTR_ADDRESS)
#   scripts/stack.sh stop
#   scripts/stack.sh status
set -euo pipefail
cd "$(dirname "$0")/.."
ADDRESS="${2:-${TTR_ADDRESS:-127.0.0.1:50051}}"
PIDFILE=build/ttr-stack.pid
LOG=build/ttr-stack.log

case "${1:-start}" in
  start)
    if [ -f "$PIDFILE" ] && kill -0 "$(cat "$PIDFILE")" 2>/dev/null; then
      echo "ttr-stack already running (PID $(cat "$PIDFILE")); stop it with: scripts/stack.sh stop"
      exit 0
    fi
    build/bin/ttr-stack --address="$ADDRESS" >"$LOG" 2>&1 &
    echo $! >"$PIDFILE"
    if ! build/bin/ttr-client wait --address="$ADDRESS" --timeout=60s >/dev/null; then
      echo "ttr-stack did not become SERVING; its log ($LOG):"; tail -20 "$LOG"; exit 1
    fi
    build/bin/ttr-client health --address="$ADDRESS"
    echo
    echo "ttr-stack is listening on $ADDRESS (PID $(cat "$PIDFILE"), log $LOG)."
    echo "Try:  build/bin/ttr-client services --address=$ADDRESS"
    echo "Stop: scripts/stack.sh stop    (or: kill $(cat "$PIDFILE"))"
    ;;
  stop)
    if [ -f "$PIDFILE" ] && kill -0 "$(cat "$PIDFILE")" 2>/dev/null; then
      pid=$(cat "$PIDFILE"); kill -TERM "$pid"
      for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      echo "ttr-stack (PID $pid) stopped"
    else
      echo "ttr-stack is not running"
    fi
    rm -f "$PIDFILE"
    ;;
  status)
    build/bin/ttr-client health --address="$ADDRESS"
    ;;
  *) echo "usage: scripts/stack.sh start|stop|status [ADDRESS]"; exit 2 ;;
esac
