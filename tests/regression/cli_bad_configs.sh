#!/usr/bin/env bash
# Every config of the bad-config corpus, given to the real program (`granhydro run` and
# `granhydro check`), exits with code 2, names the key in its one-line error, and writes nothing.
set -u
exe=$1; corpus=$2
work=$(mktemp -d); logs=$(mktemp -d); trap 'rm -rf "$work" "$logs"' EXIT
n=0; bad=0
for f in "$corpus"/*.toml; do
  expect=$(sed -n '1s/^# expect: //p' "$f")
  for cmd in run check; do
    n=$((n+1))
    (cd "$work" && "$exe" $cmd "$f" > "$logs/out" 2> "$logs/err"); rc=$?
    problem=""
    [ $rc -eq 2 ] || problem="exit code $rc"
    grep -qF -- "$expect" "$logs/err" || problem="$problem; message lacks '$expect'"
    [ -z "$(ls -A "$work")" ] || { problem="$problem; wrote $(ls -A "$work")"; rm -rf "${work:?}"/*; }
    if [ -n "$problem" ]; then echo "FAIL $cmd $(basename "$f"): $problem: $(cat "$logs/err")"; bad=$((bad+1)); fi
  done
done
echo "$((n-bad)) passed, $bad failed"
[ $bad -eq 0 ]
