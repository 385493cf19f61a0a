#!/usr/bin/env bash
# The README's run command: set up dependencies (idempotent), build the `openmp` preset, run the
# demo config (configs/demo.toml: the subharmonic pattern forming in 16 cycles, about a minute on
# 2 cores) and draw its pictures:
#   out/demo/cycle_panels.png            side views of nu over the last cycle, lab frame
#   out/demo/last.png                    side view of the last snapshot
#   out/demo/figures/fig1_side_views.png BD11 Fig. 1: the pattern over the last two cycles
#   out/demo/figures/fig2_shock_profiles.png  BD11 Fig. 2: 10 nu and Ma at a peak and a valley, the shock marked
#   out/demo/figures/mode_growth.png     the growth of the pattern's modes, cycle by cycle
# and print the pattern's stripe count, growth and subharmonic correlation (tools/pattern.py).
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
/usr/bin/python3 tools/bd11_figures.py out/demo -o out/demo/figures --zmax 40 --window-x 84 > /dev/null
/usr/bin/python3 tools/pattern.py out/demo --phase 0 --modes 4 | sed -n '/^last snapshot/,$p'
echo "pictures: out/demo/cycle_panels.png out/demo/last.png out/demo/figures/; data: out/demo/ (open snapshots.xmf in ParaView)"
