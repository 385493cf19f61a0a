#!/usr/bin/env bash
# The exit codes of `granhydro run` (README, docs/output.md): 0 done; 1 an output folder that cannot
# be created or written (an existing file in its place included); 2 refused before anything is
# written (bad config, a non-empty folder without --overwrite, a missing checkpoint); 4 stopped
# early at the wall-time limit (signal_and_wall_limit.sh checks 4 and 128 + signal in detail).
set -u
exe=$1
work=$(mktemp -d); trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
cd "$work"
expect() {  # expect CODE WHAT MESSAGE-SUBSTRING run-arguments...
  local want=$1 what=$2 msg=$3; shift 3
  "$exe" run "$@" --quiet > out 2> err; local rc=$?
  check "[ $rc -eq $want ] && { [ -z '$msg' ] || grep -qF -- '$msg' err; }" \
    "$what: exit code $rc, expected $want and '$msg': $(cat err)"
}
echo x > a_file
small_config a_file 5 > file.toml
expect 1 "output.dir is an existing file" "exists and is not a folder" file.toml
check "[ \"\$(cat a_file)\" = x ]" "output.dir = a file: the file changed"
small_config a_file/sub 5 > under_file.toml
expect 1 "output.dir under a file" "cannot create output folder a_file/sub" under_file.toml
small_config run1 5 > ok.toml
"$exe" run ok.toml --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q '^granhydro: done at' out" "a finished run: exit code $rc: $(cat out err)"
expect 2 "non-empty output folder" "exists and is not empty: pass --overwrite" ok.toml
expect 0 "--overwrite" "" ok.toml --overwrite
expect 2 "missing checkpoint" "cannot be read" --restart nowhere/checkpoint.h5
small_config wall 1000000 "wall_limit_s = 0.5" > wall.toml
expect 4 "wall-time limit" "wall-time limit of 0.5 s reached" wall.toml
report_checks
