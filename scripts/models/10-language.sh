#!/usr/bin/env bash
# Language models: default word vectors built from WordNet, and the three CRFs
# (semantic classes, task type, argument spans) trained on data/language/.
# Writes into ${TTR_BUILD_DIR:-build}/models; skips each artefact that is newer
# than its inputs (the corpora and the tool that builds it).
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${TTR_BUILD_DIR:-build}"
MODELS="$BUILD/models"
BIN="$BUILD/bin"
mkdir -p "$MODELS"

newer_than_all() {  # newer_than_all OUT IN...: true when OUT exists and is newer than every IN.
  local out="$1"; shift
  [ -e "$out" ] || return 1
  for in in "$@"; do [ "$out" -nt "$in" ] || return 1; done
}

if newer_than_all "$MODELS/vectors.txt" "$BIN/ttr-build-vectors"; then
  echo "language: vectors up to date"
else
  "$BIN/ttr-build-vectors" --wordnet_dir /usr/share/wordnet --out "$MODELS/vectors.txt.tmp"
  mv "$MODELS/vectors.txt.tmp" "$MODELS/vectors.txt"
fi

DATA=(data/language/phrases.jsonl data/language/instructions.jsonl)
if newer_than_all "$MODELS/args.crf" "$BIN/ttr-train-language" "${DATA[@]}" &&
   newer_than_all "$MODELS/classes.crf" "$BIN/ttr-train-language" "${DATA[@]}" &&
   newer_than_all "$MODELS/task.crf" "$BIN/ttr-train-language" "${DATA[@]}"; then
  echo "language: CRFs up to date"
else
  "$BIN/ttr-train-language" --phrases data/language/phrases.jsonl \
    --instructions data/language/instructions.jsonl --out_dir "$MODELS"
fi
