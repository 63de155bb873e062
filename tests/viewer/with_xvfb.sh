#!/usr/bin/env bash
# with_xvfb.sh COMMAND...: runs COMMAND with DISPLAY on a private Xvfb server (a free
# display number chosen by Xvfb itself, so tests may run in parallel), then stops it.
set -uo pipefail
tmp=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/log" &
server=$!
cleanup() { kill "$server" 2>/dev/null; wait "$server" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
for _ in $(seq 200); do
  [ -s "$tmp/display" ] && break
  kill -0 "$server" 2>/dev/null || { echo "with_xvfb.sh: Xvfb did not start: $(cat "$tmp/log")" >&2; exit 1; }
  sleep 0.05
done
[ -s "$tmp/display" ] || { echo "with_xvfb.sh: Xvfb did not report a display" >&2; exit 1; }
DISPLAY=":$(tr -d '\n' <"$tmp/display")" "$@"
