"""tools/shock.py on synthetic columns: the shock height of BD11 §III.B (Fig. 2) within one cell.

    test_shock.py TOOLS_DIR OUT_DIR

* a dense subsonic layer on the plate with a Ma jump from 0.3 to 3 and a change of slope in nu
  at a known z_s (BD11 Fig. 2a: nu smooth below ~7 sigma, a kink, Ma ≈ 3 above), for several
  z_s off the cell centres and two cell sizes: the Ma = 1 crossing and the nu kink within a cell;
* a layer landing (its densest part still supersonic above a thin subsonic pile): the crossing is
  the top of the pile; a layer in free flight (nothing subsonic below it): no shock;
* the command line on a synthetic snapshot: the column chosen by x or at the peak, the PNG.
"""
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_test import check, finish, setup  # noqa: E402

tools, outdir = setup(sys.argv)
import shock  # noqa: E402
import synthetic_run  # noqa: E402


def fig2_column(z, z_s):
    """nu falls from 0.6 with slope -0.05 up to z_s, then with slope -0.012 (the falling, dilute
    material) down to 0; Ma is 0.3 below z_s and 3 above, the jump smoothed over a fifth of a cell."""
    nu_s = 0.6 - 0.05 * z_s
    nu = np.where(z < z_s, 0.6 - 0.05 * z, np.maximum(nu_s - 0.012 * (z - z_s), 1e-6))
    width = 0.2 * (z[1] - z[0])
    Ma = 0.3 + 2.7 * 0.5 * (1 + np.tanh((z - z_s) / width))
    return nu, Ma


for dz in (0.5, 1.0):
    z = (np.arange(int(40 / dz)) + 0.5) * dz
    for z_s in (5.0, 6.3, 7.0, 7.45, 8.8):
        nu, Ma = fig2_column(z, z_s)
        r = shock.shock_height(z, nu, Ma)
        case = f"dz = {dz}, shock at {z_s}"
        check(abs(r["z_mach"] - z_s) < dz, f"{case}: Ma = 1 crossing at {r['z_mach']}")
        check(abs(r["z_kink"] - z_s) < dz, f"{case}: nu kink at {r['z_kink']}")
        # nu is piecewise linear about z_s: the centroid of |d2 nu/dz2| puts the kink exactly there
        check(abs(r["z_kink"] - z_s) < 1e-9, f"{case}: the kink refined to {r['z_kink']}")
        check(not r["landing"] and r["k_dense"] == 0 and r["layer"][0] == 0, f"{case}: compressed layer {r}")

# landing: a pile of 1.2 sigma at rest on the plate (subsonic), above it the dense layer still
# falling at Ma 8, the floor gas above that
z = (np.arange(60) + 0.5) * 0.5
nu = np.where(z < 1.2, 0.15, np.where(z < 8, 0.35, 1e-6))
Ma = np.where(z < 1.2, 0.4, 8.0)
r = shock.shock_height(z, nu, Ma)
check(r["landing"] and abs(r["z_mach"] - 1.2) < 0.5, f"landing layer: {r}")
# free flight: the layer above a supersonic gap, nothing at rest on the plate
r = shock.shock_height(z, nu, np.full_like(z, 2.0))
check(math.isnan(r["z_mach"]) and math.isnan(r["z_kink"]) and r["layer"] is None, f"free flight: {r}")
# a layer at rest (everything subsonic): no shock either
r = shock.shock_height(z, nu, np.full_like(z, 0.5))
check(math.isnan(r["z_mach"]), f"all subsonic: {r}")

# --- the command line --------------------------------------------------------------------------
nx, nz, dz = 24, 60, 0.5
z = (np.arange(nz) + 0.5) * dz
m = synthetic_run.stripes_mass(nx, 1, 0.3, offset=0.5)  # one stripe, its peak at x = 0.5, a cell centre
fields = synthetic_run.layer_fields(m, nz, dz)
shocks = 4.0 + 2.0 * np.cos(2 * math.pi * np.arange(nx) / nx)  # higher under the peaks
for i in range(nx):
    nu, Ma = fig2_column(z, shocks[i])
    # scaled to carry the column mass m: the peak stays where m is largest; the shock and the kink
    # do not move when nu is scaled
    fields["nu"][:, 0, i] = nu * (math.pi / 6) * m[0, i] / (nu.sum() * dz)
    fields["Ma"][:, 0, i] = Ma
snap = os.path.join(outdir, "snap_000000.h5")
synthetic_run.write_snapshot(snap, fields, 10.0, dz=dz)
r = shock.main([snap, "--x", "6.2", "-o", os.path.join(outdir, "profile.png")])
check(abs(r["z_mach"] - shocks[6]) < dz, f"column x = 6.2 (i = 6): shock at {r['z_mach']}, put in {shocks[6]}")
png = os.path.join(outdir, "profile.png")
check(os.path.isfile(png) and os.path.getsize(png) > 1000, "the profile PNG")
out = subprocess.run([sys.executable, os.path.join(tools, "shock.py"), snap], capture_output=True, text=True)
# the peak is the largest column mass: the column at x = 0.5
check(out.returncode == 0 and "x = 0.5," in out.stdout,
      f"default column at the peak: {out.stdout} {out.stderr}")
z0 = float(out.stdout.split("crossing z = ")[1].split(",")[0]) if "crossing z = " in out.stdout else math.nan
check(abs(z0 - shocks[0]) < dz, f"shock at the peak {z0}, put in {shocks[0]}")
out = subprocess.run([sys.executable, os.path.join(tools, "shock.py"), os.path.join(outdir, "missing.h5")],
                     capture_output=True, text=True)
check(out.returncode != 0 and "shock.py:" in out.stderr, f"a missing snapshot fails with a message: {out.stderr}")

finish()
