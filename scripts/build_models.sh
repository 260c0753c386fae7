#!/usr/bin/env bash
# Builds the model artefacts from the project's own sources into build/models/
# (word vectors, CRFs, the converted detector). Each step is a script in
# scripts/models/ that skips itself when its output is up to date.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build/models
for step in scripts/models/*.sh; do
  [ -e "$step" ] || continue
  echo "models: $(basename "$step")"
  bash "$step"
done
