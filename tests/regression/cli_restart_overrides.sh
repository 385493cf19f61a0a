#!/usr/bin/env bash
# A restart continues the checkpoint's physics bit for bit: `--set` of any key outside [run] and
# [output] (granular.e, grid.Lx, numerics.cfl, walls.slip, ...) is refused with exit 2, naming the
# key, and nothing is written; run.* and output.* overrides are accepted, and numerics.rkl2_kernel
# (which kernels take the RKL2 stages: the same numbers either way).
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
cd "$work"
small_config A 20 "checkpoint_cycles = 0" > a.toml
"$exe" run a.toml --quiet > log 2>&1 || { echo "run A failed: $(cat log)"; exit 1; }
before=$(cat A/* | md5sum)
for o in granular.e=0.9 "grid.Lx=40" numerics.cfl=0.3 walls.slip=free_slip drive.Gamma=3 floors.nu_floor=1e-8 \
         init.seed=3 " granular.ell_max = 5"; do
  "$exe" run --restart A/checkpoint.h5 --set "$o" --set run.max_steps=30 --quiet > out 2> err; rc=$?
  key=$(echo "$o" | sed 's/=.*//; s/ //g')
  check "[ $rc -eq 2 ]" "--set $o: exit code $rc, expected 2: $(cat err)"
  check "grep -q \"$key cannot change on a restart\" err && grep -q 'only run\.\* and output\.\* keys, and numerics\.rkl2_kernel, may change' err" \
    "--set $o: message: $(cat err)"
done
check "[ \"$(cat A/* | md5sum)\" = \"$before\" ]" "a refused restart changed A's files"
"$exe" run --restart A/checkpoint.h5 --set run.max_steps=30 --set output.history_steps=5 --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q 'step 30' out" "run.* and output.* overrides: exit code $rc: $(cat err)"
# the kernels of the RKL2 stages change no number: the one numerics key a restart takes
"$exe" run --restart A/checkpoint.h5 --set numerics.rkl2_kernel=fused --set run.max_steps=30 --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q 'step 30' out" "numerics.rkl2_kernel on a restart: exit code $rc: $(cat err)"
report_checks
