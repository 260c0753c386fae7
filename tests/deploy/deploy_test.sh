#!/usr/bin/env bash
# Deploy files: the compose file validates, and the same topology runs locally
# through deploy/local/stack.sh on free loopback ports, then stops by PID.
set -euo pipefail
cd "$(dirname "$0")/../.."
docker-compose -f deploy/docker-compose.yml config -q
echo "compose: valid"

free_base() { python3 scripts/free_ports.py 6; }  # a base port with 6 free consecutive ports
export TTR_BASE_PORT=$(free_base)
export TTR_RUN_DIR=$(mktemp -d)
trap 'deploy/local/stack.sh stop >/dev/null 2>&1 || true; rm -rf "$TTR_RUN_DIR"' EXIT
deploy/local/stack.sh start
for i in 0 1 2 3 4; do
  build/bin/ttr-client wait --address="127.0.0.1:$((TTR_BASE_PORT + i))" --timeout=10s >/dev/null
done
build/bin/ttr-client services --address="127.0.0.1:$((TTR_BASE_PORT + 4))" | grep -q '^ttr.v1.SessionService'
deploy/local/stack.sh stop
for s in captioning language grounding dialogue session; do
  [ ! -f "$TTR_RUN_DIR/$s.pid" ] || { echo "$s pid file left behind"; exit 1; }
  grep -q "stopped cleanly" "$TTR_RUN_DIR/$s.log" || { echo "$s did not stop cleanly"; cat "$TTR_RUN_DIR/$s.log"; exit 1; }
done
echo "local multi-process stack: started, SERVING, stopped cleanly"
