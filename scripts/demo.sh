#!/usr/bin/env bash
# The scripted demo: starts the embedded stack (scripts/stack.sh) unless it is
# already serving, then plays every conversation in data/demo/*.json through
# `ttr-client converse`, printed like a chat, and leaves the stack running.
#   scripts/demo.sh            address 127.0.0.1:50051 (env TTR_ADDRESS); binaries
#                              from ${TTR_BUILD_DIR:-build}/bin
set -euo pipefail
cd "$(dirname "$0")/.."
ADDRESS="${TTR_ADDRESS:-127.0.0.1:50051}"
CLIENT="${TTR_BUILD_DIR:-build}/bin/ttr-client"
if ! "$CLIENT" health --address="$ADDRESS" --service=ttr.v1.SessionService >/dev/null 2>&1; then
  scripts/stack.sh start "$ADDRESS" >/dev/null
fi
for script in data/demo/*.json; do
  echo "=== $(basename "$script" .json) ==="
  "$CLIENT" converse --address="$ADDRESS" --script="$script"
  echo
done
echo "ttr-stack keeps running on $ADDRESS."
echo "Talk to it yourself: $CLIENT interactive --address=$ADDRESS"
echo "Stop it:             scripts/stack.sh stop"
