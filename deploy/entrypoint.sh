#!/bin/sh
# Container entrypoint: runs build/bin/ttr-$TTR_SERVER (stack, captioning,
# language, grounding, dialogue or session). Flags come from TTR_* variables.
set -e
case "$TTR_SERVER" in
  stack|captioning|language|grounding|dialogue|session) ;;
  *) echo "TTR_SERVER must be stack, captioning, language, grounding, dialogue or session" >&2; exit 2 ;;
esac
exec "/opt/ttr/bin/ttr-$TTR_SERVER" "$@"
