"""tools/bd11_figures.py on a small synthetic run folder and tools/sweep_figures.py on a small
synthetic sweep table: every figure is written, non-empty, and readable as a PNG.

    test_figures.py TOOLS_DIR OUT_DIR

* a run with the phases of BD11's figures (ft = 8 ... 9.75 by quarters, 9.8 ... 10.2 by tenths):
  all five PNGs, in RUN_DIR/figures by default; the colour scales of dp/dx and u_x centred at 0;
* a run with only half-cycle snapshots: Figs. 2-4 are skipped with a message, the rest written;
* the sweep table: six PNGs, the lambda* error bars half-way to the neighbouring stripe counts,
  a table lacking a column refused with its name.
"""
import io
import os
import subprocess
import sys
from contextlib import redirect_stderr

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_test import check, finish, setup  # noqa: E402

tools, outdir = setup(sys.argv)
import bd11_figures  # noqa: E402
import sweep_figures  # noqa: E402
import synthetic_run  # noqa: E402


def check_png(path):
    if not os.path.isfile(path) or os.path.getsize(path) < 1000:
        check(False, f"{path}: missing or empty")
        return
    img = mpimg.imread(path)
    check(img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100, f"{path}: {img.shape}")
    check(float(np.std(img[..., :3])) > 0.01, f"{path}: a blank picture")


FIGURES = ("fig1_side_views.png", "fig2_shock_profiles.png", "fig3_nu_p.png", "fig4_dpdx_ux.png", "mode_growth.png")

# --- a run with BD11's phases ------------------------------------------------------------------
run = os.path.join(outdir, "run")
cycles = [8 + 0.25 * j for j in range(8)] + [9.8, 9.9, 10.0, 10.1, 10.2]
synthetic_run.write_run(run, cycles, nx=96, nz=40, count=2)
written = bd11_figures.main([run])
check([os.path.basename(p) for p in written] == list(FIGURES), f"written: {written}")
check(all(os.path.dirname(p) == os.path.join(run, "figures") for p in written), "default folder RUN_DIR/figures")
for path in written:
    check_png(path)
entries = bd11_figures.run_entries(run)
check(bd11_figures.centre_cycle(entries, bd11_figures.FIG34_OFFSETS) == 10, "Figs. 3-4 centred on ft = 10")
fig = bd11_figures.figure_maps(entries, 10, ("dpdx", "ux"), ("dpdx", "ux"), 84.0, 25.0, "test")
# the maps' axes span the window in x; the colour bars' own meshes are left out
meshes = [c for ax in fig.axes if ax.get_xlim() == (0.0, 84.0) for c in ax.collections if hasattr(c, "get_clim")]
check(len(meshes) == 10, f"{len(meshes)} maps in Fig. 4, expected 5 phases x 2 fields")
check(all(abs(lo + hi) < 1e-12 * max(abs(hi), 1) and hi > 0 for lo, hi in (m.get_clim() for m in meshes)),
      f"signed colour scales centred at 0: {[m.get_clim() for m in meshes]}")
check(all(m.get_cmap().name == "RdBu_r" for m in meshes), "Fig. 4 blue-white-red")

# --- a run with half-cycle snapshots only ------------------------------------------------------
half = os.path.join(outdir, "half")
synthetic_run.write_run(half, [6.5, 7.5, 8.5, 9.5], nx=48, nz=30, count=3)
messages = io.StringIO()
with redirect_stderr(messages):
    written = bd11_figures.main([half, "-o", os.path.join(outdir, "half_figures")])
check([os.path.basename(p) for p in written] == ["fig1_side_views.png", "mode_growth.png"],
      f"half-cycle run wrote {written}")
check(messages.getvalue().count("skipped") == 3, f"three figures skipped: {messages.getvalue()}")
for path in written:
    check_png(path)
r = subprocess.run([sys.executable, os.path.join(tools, "bd11_figures.py"), os.path.join(outdir, "no_run")],
                   capture_output=True, text=True)
check(r.returncode != 0 and "bd11_figures.py:" in r.stderr, f"a folder without snapshots.txt fails: {r.stderr}")

# --- the sweep table ---------------------------------------------------------------------------
table = os.path.join(outdir, "sweep.csv")
box = 168 / 5.4  # Lx/H
f_star = np.array([0.2, 0.25, 0.3, 0.35, 0.4, 0.5])
stripes = np.maximum(1, np.round(box / sweep_figures.dispersion_fit(f_star))).astype(int)
with open(table, "w") as f:
    f.write("# synthetic sweep\n" + ",".join(sweep_figures.COLUMNS) + "\n")
    for fs, n in zip(f_star[::-1], stripes[::-1]):  # out of order: the tool sorts by f*
        ma = 12 - 15 * fs
        f.write(",".join(str(v) for v in (fs, ma, 0.3, 2 + 0.5 * ma, 0.2, 0.5 + 0.1 * ma, 0.05, 0.3 - 0.4 * fs, 0.02,
                                          n, box / n, -0.98 if fs < 0.45 else 0.1)) + "\n")
written = sweep_figures.main([table, "-o", os.path.join(outdir, "sweep")])
check(len(written) == 6, f"sweep figures written: {written}")
for path in written:
    check_png(path)
t = sweep_figures.read_table(table)
check(list(t["f_star"]) == sorted(f_star), "rows sorted by f*")
bars = sweep_figures.lambda_error_bars(t)
n0 = stripes[0]
check(abs(bars[0][0] - 0.5 * (box / n0 - box / (n0 + 1))) < 1e-9
      and abs(bars[1][0] - 0.5 * (box / (n0 - 1) - box / n0)) < 1e-9,
      f"lambda* bars of {n0} stripes: {bars[:, 0]}")
check(abs(sweep_figures.dispersion_fit(0.25) - (1 + 1.1 * 0.25 ** -1.32)) < 1e-12, "the dispersion fit")
bad = os.path.join(outdir, "bad.csv")
with open(bad, "w") as f:
    f.write("f_star,ma_max_mean\n0.25,3\n")
r = subprocess.run([sys.executable, os.path.join(tools, "sweep_figures.py"), bad], capture_output=True, text=True)
check(r.returncode != 0 and "ma_max_sd" in r.stderr, f"a table lacking columns is refused by name: {r.stderr}")

finish()
