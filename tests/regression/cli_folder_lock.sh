#!/usr/bin/env bash
# A live run holds its output folder (src/app/folder_lock.hpp): a second run into it, with or without
# --overwrite, and a restart into it are refused (exit 2, the holder's pid named, nothing there
# touched); once the holder is killed with SIGKILL the folder is free again, and a run that ended
# leaves it free too.
set -u
exe=$1
work=$(mktemp -d)
holder=
trap '[ -n "$holder" ] && kill -9 $holder 2>/dev/null; rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
cd "$work"
small_config A 100000000 "checkpoint_cycles = 0.02
history_steps = 10" > a.toml
"$exe" run a.toml --quiet > a.log 2>&1 &
holder=$!
# wait for its first checkpoint (the lock is taken before anything is written)
for _ in $(seq 1 300); do [ -f A/checkpoint.h5 ] && break; sleep 0.1; done
check "[ -f A/checkpoint.h5 ]" "the holder wrote no checkpoint: $(cat a.log)"
check "grep -qx $holder A/.granhydro.lock" "the lock file does not hold the holder's pid $holder: $(cat A/.granhydro.lock)"
cp A/config.toml a_config.toml
for extra in "" "--overwrite"; do
  "$exe" run a.toml --quiet --set run.max_steps=5 $extra > out 2> err; rc=$?
  check "[ $rc -eq 2 ]" "second run $extra: exit code $rc, expected 2: $(cat err)"
  check "grep -q \"output folder A is in use by a running granhydro (pid $holder)\" err" "second run $extra: message: $(cat err)"
done
"$exe" run --restart A/checkpoint.h5 --set run.max_steps=5 --quiet > out 2> err; rc=$?
check "[ $rc -eq 2 ] && grep -q \"in use by a running granhydro (pid $holder)\" err" "restart into the live folder: exit code $rc: $(cat err)"
check "cmp -s A/config.toml a_config.toml" "a refused run changed A/config.toml"
kill -0 $holder 2>/dev/null
check "[ $? -eq 0 ]" "the holder died while the others were refused: $(cat a.log)"
kill -9 $holder; wait $holder 2>/dev/null; holder=
"$exe" run a.toml --quiet --overwrite --set run.max_steps=5 > out 2> err; rc=$?
check "[ $rc -eq 0 ]" "a run after the holder's SIGKILL: exit code $rc: $(cat err)"
"$exe" run a.toml --quiet --overwrite --set run.max_steps=5 > out 2> err; rc=$?
check "[ $rc -eq 0 ]" "a run after a run that ended: exit code $rc: $(cat err)"
# a folder that holds only the lock file counts as empty (no --overwrite needed)
rm -f A/*
check "[ -f A/.granhydro.lock ]" "rm A/* removed the hidden lock file"
"$exe" run a.toml --quiet --set run.max_steps=5 > out 2> err; rc=$?
check "[ $rc -eq 0 ]" "a run into a folder holding only the lock file: exit code $rc: $(cat err)"
report_checks
