#!/usr/bin/env bash
# The README's run command: set up dependencies (idempotent), build the `openmp` preset, run the
# demo config (configs/demo.toml, about a minute on 2 cores) and draw its pictures:
#   out/demo/cycle_panels.png   side views of nu over the last cycle, lab frame
#   out/demo/last.png           side view of the last snapshot
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
scripts/setup-deps.sh packages kokkos
cmake --preset openmp >/dev/null
cmake --build --preset openmp -j "$(nproc)" --target granhydro
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
./build/openmp/src/granhydro run configs/demo.toml --overwrite "$@"
last=$(tail -n 1 out/demo/snapshots.txt | cut -d' ' -f1)
/usr/bin/python3 tools/side_view.py "out/demo/$last" -o out/demo/last.png --zmax 40
/usr/bin/python3 tools/cycle_panels.py out/demo --zmax 30 -o out/demo/cycle_panels.png
echo "pictures: out/demo/cycle_panels.png out/demo/last.png; data: out/demo/ (open snapshots.xmf in ParaView)"
