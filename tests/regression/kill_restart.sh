#!/usr/bin/env bash
# SIGKILL a run repeatedly while it writes checkpoints every few steps; after every kill the newest
# complete checkpoint must restart (and the run must reach its end eventually).
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
small_config "$work/out" 1500 "checkpoint_cycles = 0.0005
history_steps = 20" > "$work/k.toml"
"$exe" run "$work/k.toml" --quiet > /dev/null 2>&1 &
pid=$!
fails=0
for i in 1 2 3 4 5 6; do
  sleep "0.$((RANDOM % 9 + 1))"; sleep 0.5
  kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
  [ -f "$work/out/checkpoint.h5" ] || { echo "kill $i: no checkpoint yet"; "$exe" run "$work/k.toml" --quiet --overwrite > /dev/null 2>&1 & pid=$!; continue; }
  "$exe" run --restart "$work/out/checkpoint.h5" --quiet > "$work/log" 2>&1 &
  pid=$!
  sleep 0.3
  if ! kill -0 $pid 2>/dev/null; then
    wait $pid; rc=$?
    [ $rc -eq 0 ] || { echo "kill $i: restart failed (rc $rc): $(cat "$work/log")"; fails=$((fails+1)); }
  fi
  echo "kill $i: restarted from $(ls -l "$work/out/checkpoint.h5" | awk '{print $5}') bytes"
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
# the last checkpoint restarts and the run finishes
"$exe" run --restart "$work/out/checkpoint.h5" --quiet > "$work/log" 2>&1; rc=$?
[ $rc -eq 0 ] || { echo "final restart failed (rc $rc): $(cat "$work/log")"; fails=$((fails+1)); }
grep -q "step 1500" "$work/log" || { echo "the run did not reach step 1500: $(cat "$work/log")"; fails=$((fails+1)); }
echo "$((7 - fails)) passed, $fails failed"
[ $fails -eq 0 ]
