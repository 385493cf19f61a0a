#!/usr/bin/env bash
# The README's run command: set up dependencies (idempotent), build the `openmp` preset, run the
# default job and draw its picture.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
scripts/setup-deps.sh packages kokkos
cmake --preset openmp >/dev/null
cmake --build --preset openmp -j "$(nproc)" --target granhydro
mkdir -p out
./build/openmp/src/granhydro eos-table --csv out/eos_table.csv
