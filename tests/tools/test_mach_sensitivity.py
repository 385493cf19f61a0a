"""tools/mach_sensitivity.py on a synthetic run folder with known answers.

    test_mach_sensitivity.py TOOLS_DIR OUT_DIR

* the per-cycle Ma_max in contact recomputed from history rows: only rows with a plate force above
  1% of the weight count, each in the cycle cycles.csv gives it (a row at ft = 3.0 closes cycle 2);
* mean and sample standard deviation of the last N cycles, from cycles.csv's own columns;
* the profile numbers at ft = 3.0 and 3.1 of a 1D column with a shock at a known height: nu at the
  plate, z_mach within a cell, Ma above the shock; a phase with no snapshot gives NaN.
"""
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_test import check, finish, setup  # noqa: E402

tools, outdir = setup(sys.argv)
import mach_sensitivity as ms  # noqa: E402
import synthetic_run  # noqa: E402


# history: weight 5; cycle 1 has contact rows with Ma 4 and 6 and a flight row with Ma 300; the
# row at ft = 2.0 (Ma 7, in contact) closes cycle 1; cycle 2 has one contact row at Ma 5.
hist = [{"step": "0", "cycle": "0", "mass": "5", "plate_force": "10", "ma_1pct": "99"},
        {"step": "1", "cycle": "1.2", "mass": "5", "plate_force": "3", "ma_1pct": "4"},
        {"step": "2", "cycle": "1.5", "mass": "5", "plate_force": "0.01", "ma_1pct": "300"},
        {"step": "3", "cycle": "1.9", "mass": "5", "plate_force": "2", "ma_1pct": "6"},
        {"step": "4", "cycle": "2.0", "mass": "5", "plate_force": "2", "ma_1pct": "7"},
        {"step": "5", "cycle": "2.5", "mass": "5", "plate_force": "0.2", "ma_1pct": "5"}]
got = ms.contact_maxima(hist, 5.0, {1, 2})
check(got == {1: 7.0, 2: 5.0}, f"contact maxima {got}")
m, sd = ms.mean_sd([1.0, 2.0, 3.0])
check(abs(m - 2.0) < 1e-15 and abs(sd - 1.0) < 1e-15, f"mean_sd {m} {sd}")
check(ms.mean_sd([4.0]) == (4.0, 0.0) and all(math.isnan(x) for x in ms.mean_sd([])), "mean_sd edge cases")

# a run folder: cycles.csv with its own contact column, two snapshots
run = os.path.join(outdir, "run")
os.makedirs(run, exist_ok=True)
with open(os.path.join(run, "cycles.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["cycle", "ma_max_1pct", "ma_max_contact"])
    for c, a, b in ((0, 50, 1), (1, 10, 2), (2, 20, 4)):
        w.writerow([c, a, b])
nz, dz, z_s = 40, 0.5, 6.3
z = (np.arange(nz) + 0.5) * dz
nu = np.where(z < z_s, 0.6 - 0.05 * z, np.maximum(0.6 - 0.05 * z_s - 0.012 * (z - z_s), 1e-6))
Ma = np.where(z < z_s, 0.3, 3.0 + 0.1 * (z - z_s))  # largest within 5 sigma above: 3.5
fields = {name: np.zeros((nz, 1, 1)) for name in synthetic_run.FIELDS}
fields["nu"][:, 0, 0] = nu
fields["Ma"][:, 0, 0] = Ma
synthetic_run.write_snapshot(os.path.join(run, "snap_000000.h5"), fields, 2.0, dz=dz)
synthetic_run.write_snapshot(os.path.join(run, "snap_000001.h5"), fields, 3.0, dz=dz)
r = ms.run_row(run, last=2, phases=(0.0, 0.1))
check(r["cycles"] == "1-2" and not r["approx"], f"cycles {r['cycles']}")
check(abs(r["ma_all"][0] - 15) < 1e-12 and abs(r["ma_all"][1] - math.sqrt(50)) < 1e-12, f"Ma all {r['ma_all']}")
check(abs(r["ma_contact"][0] - 3) < 1e-12, f"Ma contact {r['ma_contact']}")
ft, nu0, zs, ma = r["profiles"][0.0]
check(ft == 3.0, f"the last phase-0 snapshot: ft {ft}")
check(abs(nu0 - nu[0]) < 1e-15, f"nu at the plate {nu0}")
check(abs(zs - z_s) < dz, f"shock at {zs}, not {z_s}")
check(abs(ma - 3.5) < 0.06, f"Ma above the shock {ma}")
check(all(math.isnan(x) for x in r["profiles"][0.1]), f"no snapshot at 0.1: {r['profiles'][0.1]}")
rows = ms.main([f"synthetic={run}", "--cycles", "2"])
check(len(rows) == 1, "the command line")

finish()
