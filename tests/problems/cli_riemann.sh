#!/usr/bin/env bash
# A Riemann problem of configs/verification/ run from the command line, as a user runs it, then
# its output folder checked by check_riemann_run (exact solution or positivity):
#   cli_riemann.sh GRANHYDRO CHECKER CONFIG exact TOL | ... positive
set -u
exe=$1; checker=$2; config=$3; shift 3
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$exe" run "$config" --set output.dir="$out/run" --set output.progress_s=1e9 > "$out/log" 2>&1; rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: granhydro run $config exited with $rc"; cat "$out/log"; exit 1; fi
tail -n 3 "$out/log"
"$checker" "$out/run" "$@"
