#!/bin/sh
# Runs a command on an X server of its own (xvfb-run -a). Now and then a freshly started server
# refuses pvpython's connection ("bad X server connection", seen twice in some fifty runs); only
# such a start is tried again, at most three times, so every other failure stands.
status=1
for attempt in 1 2 3; do
  log=$(mktemp)
  xvfb-run -a "$@" >"$log" 2>&1
  status=$?
  cat "$log"
  if [ "$status" -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    rm -f "$log"
    exit "$status"
  fi
  rm -f "$log"
  echo "own-display.sh: attempt $attempt could not connect to its X server" >&2
done
exit "$status"
