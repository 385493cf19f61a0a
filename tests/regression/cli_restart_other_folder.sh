#!/usr/bin/env bash
# `run --restart A/checkpoint.h5 --set output.dir=B` with B another run's non-empty folder is refused
# (exit 2, B untouched) unless --overwrite; continuing in the checkpoint's own folder (however it is
# spelled) or in an empty or new folder needs no --overwrite.
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
cd "$work"
small_config A 30 "checkpoint_cycles = 0
history_steps = 10" > a.toml
small_config B 20 "checkpoint_cycles = 0
history_steps = 10" > b.toml
"$exe" run a.toml --quiet > log 2>&1 || { echo "run A failed: $(cat log)"; exit 1; }
"$exe" run b.toml --quiet --set init.seed=7 > log 2>&1 || { echo "run B failed: $(cat log)"; exit 1; }
sum_b() { cat B/checkpoint.h5 B/config.toml B/history.csv | md5sum; }
before=$(sum_b); cp B/history.csv b_history.csv

"$exe" run --restart A/checkpoint.h5 --set output.dir=B --set run.max_steps=40 --quiet > out 2> err; rc=$?
check "[ $rc -eq 2 ]" "restart into B: exit code $rc, expected 2: $(cat err)"
check "grep -q 'output folder B exists and is not empty.*--overwrite' err" "restart into B: message: $(cat err)"
check "[ \"$(sum_b)\" = \"$before\" ]" "restart into B without --overwrite changed B's files"

"$exe" run --restart A/checkpoint.h5 --set output.dir=B --set run.max_steps=40 --quiet --overwrite > out 2> err; rc=$?
check "[ $rc -eq 0 ]" "restart into B with --overwrite: exit code $rc: $(cat err)"
check "grep -q 'step 40' out" "restart into B with --overwrite did not reach step 40: $(cat out)"
check "! grep -Fxq -f <(tail -n +2 b_history.csv) B/history.csv" "B's history still holds B's own rows after --overwrite"
check "grep -q '^dir = \"B\"' B/config.toml" "B/config.toml is not the continued run's"

# the checkpoint's own folder, also as ./A/, needs no --overwrite
"$exe" run --restart A/checkpoint.h5 --set run.max_steps=40 --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q 'step 40' out" "restart in A: exit code $rc: $(cat err)"
"$exe" run --restart A/checkpoint.h5 --set output.dir=\"./A/\" --set run.max_steps=50 --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q 'step 50' out" "restart in ./A/: exit code $rc: $(cat err)"
# a new folder and an empty one need none either
mkdir D
for d in C D; do
  "$exe" run --restart A/checkpoint.h5 --set output.dir=$d --set run.max_steps=60 --quiet > out 2> err; rc=$?
  check "[ $rc -eq 0 ] && [ -f $d/checkpoint.h5 ]" "restart into new/empty $d: exit code $rc: $(cat err)"
done
report_checks
