#!/usr/bin/env bash
# SIGTERM and SIGINT make `granhydro run` write a checkpoint and exit with 128 + signal; the wall-time
# limit writes one and exits 4 (stopped early); neither says "done"; in each case the checkpoint
# restarts and the run finishes (exit 0, "done").
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
fails=0; n=0
config() { small_config "$1" "$2" "checkpoint_cycles = 0
$3"; }
check() { n=$((n+1)); if eval "$1"; then :; else echo "FAIL: $2"; fails=$((fails+1)); fi; }

for sig in TERM INT; do
  config "$work/$sig" 1000000 "" > "$work/$sig.toml"
  "$exe" run "$work/$sig.toml" --quiet > "$work/$sig.log" 2>&1 &
  pid=$!
  sleep 2
  kill -s $sig $pid; wait $pid; rc=$?
  want=$((128 + $(kill -l $sig)))
  check "[ $rc -eq $want ]" "SIG$sig: exit code $rc, expected $want: $(cat "$work/$sig.log")"
  check "grep -q 'checkpoint written' '$work/$sig.log'" "SIG$sig: no checkpoint message"
  check "grep -q 'stopped early at t = ' '$work/$sig.log' && ! grep -q 'done' '$work/$sig.log'" \
    "SIG$sig: the summary says done: $(cat "$work/$sig.log")"
  step=$(sed -n 's/.*checkpoint written to .* at step \([0-9]*\).*/\1/p' "$work/$sig.log")
  "$exe" run --restart "$work/$sig/checkpoint.h5" --set run.max_steps=$((step + 20)) --quiet > "$work/$sig.r.log" 2>&1
  check "[ $? -eq 0 ] && grep -q 'done at .* step $((step + 20))' '$work/$sig.r.log'" "SIG$sig: restart from step $step failed: $(cat "$work/$sig.r.log")"
done

config "$work/wall" 1000000 "wall_limit_s = 1.0" > "$work/wall.toml"
"$exe" run "$work/wall.toml" --quiet > "$work/wall.log" 2> "$work/wall.err"; rc=$?
check "[ $rc -eq 4 ]" "wall limit: exit code $rc, expected 4: $(cat "$work/wall.log" "$work/wall.err")"
check "grep -q 'wall-time limit .* checkpoint written to .* at step' '$work/wall.err' && [ -f '$work/wall/checkpoint.h5' ]" \
  "wall limit: no checkpoint: $(cat "$work/wall.err")"
check "grep -q 'stopped early at t = ' '$work/wall.log' && ! grep -q 'done' '$work/wall.log'" \
  "wall limit: the summary says done: $(cat "$work/wall.log")"
step=$(sed -n 's/.*checkpoint written to .* at step \([0-9]*\).*/\1/p' "$work/wall.err")
"$exe" run --restart "$work/wall/checkpoint.h5" --set run.max_steps=$((step + 20)) --set output.wall_limit_s=0 --quiet \
  > "$work/wall.r.log" 2>&1; rc=$?
check "[ $rc -eq 0 ] && grep -q 'done at .* step $((step + 20))' '$work/wall.r.log'" \
  "wall limit: restart from step $step: exit code $rc: $(cat "$work/wall.r.log")"
# a run that ends before its wall-time limit is done: exit 0
config "$work/wall2" 30 "wall_limit_s = 1000" > "$work/wall2.toml"
"$exe" run "$work/wall2.toml" --quiet > "$work/wall2.log" 2>&1; rc=$?
check "[ $rc -eq 0 ] && grep -q 'done at .* step 30' '$work/wall2.log'" "run within its wall limit: exit code $rc: $(cat "$work/wall2.log")"
echo "$((n - fails)) passed, $fails failed"
[ $fails -eq 0 ]
