#!/usr/bin/env bash
# The README's test command: set up dependencies (idempotent), build the `openmp` preset, run ctest.
#   scripts/test.sh [extra ctest args, e.g. -L unit]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
scripts/setup-deps.sh
preset=${GRANHYDRO_PRESET:-openmp}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "${GRANHYDRO_TEST_JOBS:-$(nproc)}" "$@"
