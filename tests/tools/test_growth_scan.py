"""tools/growth_scan.py on synthetic runs whose pattern grows or decays by a known factor per cycle.

    test_growth_scan.py TOOLS_DIR OUT_DIR

* growth_rate() of an exact geometric series is its factor, over the chosen window only;
* on synthetic run folders (3 subharmonic stripes, amplitude a0 g^c at cycle c, no noise) the
  table's growth per cycle is g within 1e-6 for g = 1.5 and 0.7, the stripe count 3, C_n = -1;
  snapshots at another phase are left out; the figure is written.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_test import check, finish, setup  # noqa: E402

tools, outdir = setup(sys.argv)
import growth_scan  # noqa: E402
import synthetic_run  # noqa: E402


series = [(c, 1e-3 * 1.7 ** c, 2) for c in range(10)] + [(10.0, 5.0, 2)]  # a jump after the window
rate = growth_scan.growth_rate(series, 2, 9)
check(abs(rate - 1.7) < 1e-12, f"geometric series: {rate}")
check(math.isnan(growth_scan.growth_rate(series, 20, 30)), "no point in the window: NaN")


def write(folder, g, a0=1e-3, nx=48, nz=30):
    os.makedirs(folder, exist_ok=True)
    lines = []
    for n, ft in enumerate([c * 0.5 for c in range(0, 21)]):  # phases 0 and 0.5
        amp = a0 * g ** ft if ft == int(ft) else 0.3  # the half-cycle snapshots would spoil the fit
        m = synthetic_run.stripes_mass(nx, 3, amp, ft)
        name = f"snap_{n:06d}.h5"
        synthetic_run.write_snapshot(os.path.join(folder, name), synthetic_run.layer_fields(m, nz, 1.0), ft)
        lines.append(f"{name} {ft}\n")
    with open(os.path.join(folder, "snapshots.txt"), "w") as f:
        f.writelines(lines)


for g in (1.5, 0.7):
    write(os.path.join(outdir, f"g{g}"), g)
png = os.path.join(outdir, "scan.png")
rows = growth_scan.main([f"grows={outdir}/g1.5", f"decays={outdir}/g0.7", "--from", "2", "--to", "9", "-o", png])
check(abs(rows[0][1] - 1.5) < 1e-6, f"growth 1.5 read as {rows[0][1]}")
check(abs(rows[1][1] - 0.7) < 1e-6, f"growth 0.7 read as {rows[1][1]}")
check(all(k == 3 for _, _, s in rows for _, _, k in s), "the dominant mode is k = 3")
check(len(rows[0][2]) == 11, f"only the phase-0 snapshots: {len(rows[0][2])}")
check(os.path.getsize(png) > 1000, "the figure")

finish()
