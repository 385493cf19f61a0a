#!/usr/bin/env bash
# A grid that cannot fit in memory is refused by `check` and `run` before anything is allocated or
# written (exit 2, the estimate and the available memory in the message); an allocation that fails
# anyway (the estimate overridden, the address space limited) ends in a clean error, not SIGABRT.
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
cd "$work"

# nx = ny = nz = 100000: every key in range, 10^15 cells
printf '[grid]\nnx = 100000\nny = 100000\nnz = 100000\n[output]\ndir = "huge"\n' > huge.toml
for cmd in check run; do
  "$exe" $cmd huge.toml > out 2> err; rc=$?
  check "[ $rc -eq 2 ]" "$cmd huge grid: exit code $rc, expected 2: $(cat err)"
  check "grep -q 'needs about .* PiB of memory' err && grep -q 'is available' err" "$cmd huge grid: no estimate in: $(cat err)"
  check "[ ! -e huge ]" "$cmd huge grid: wrote the output folder"
done

# 5000 x 5000 (2.5e7 cells, ~8.6 GiB) against 1 GB available (GRANHYDRO_MEMORY_AVAILABLE), and
# against a 2 GB address-space limit (ulimit -v, RLIMIT_AS)
printf '[grid]\nnx = 5000\nnz = 5000\nLx = 5000\nLz = 5000\n[output]\ndir = "big"\n' > big.toml
GRANHYDRO_MEMORY_AVAILABLE=1000000000 "$exe" run big.toml > out 2> err; rc=$?
check "[ $rc -eq 2 ] && grep -q 'needs about [0-9.]* GiB of memory' err && grep -q 'only 954 MiB is available (GRANHYDRO_MEMORY_AVAILABLE)' err" \
  "1 GB available: exit code $rc: $(cat err)"
check "[ ! -e big ]" "1 GB available: wrote the output folder"
# (AddressSanitizer cannot start under an address-space limit: the debug preset skips these)
if ldd "$exe" 2>/dev/null | grep -q libasan; then
  echo "skipped under AddressSanitizer: the ulimit -v checks"
else
  (ulimit -v 2000000; "$exe" run big.toml > out 2> err); rc=$?
  check "[ $rc -eq 2 ] && grep -q 'RLIMIT_AS' err" "ulimit -v 2000000: exit code $rc: $(cat err)"
  check "[ ! -e big ]" "ulimit -v: wrote the output folder"
  # the check trusted blindly: the allocation itself fails, and is reported cleanly (exit 1)
  (ulimit -v 2000000; GRANHYDRO_MEMORY_AVAILABLE=1e30 "$exe" run big.toml > out 2> err); rc=$?
  check "[ $rc -eq 1 ] && grep -q '^granhydro: error: .*allocat' err" "failed allocation: exit code $rc, expected 1: $(cat err)"
  check "! grep -q 'terminate called' err" "failed allocation: std::terminate: $(cat err)"
fi

# a grid that fits runs, and `check` prints its estimate
small_config small 5 > small.toml
"$exe" check small.toml > out 2> err; rc=$?
check "[ $rc -eq 0 ] && grep -q '^# memory: about .* needed, .* available' out" "check small: $rc: $(cat out err)"
"$exe" run small.toml --quiet > out 2> err; rc=$?
check "[ $rc -eq 0 ]" "run small: exit code $rc: $(cat err)"
report_checks
