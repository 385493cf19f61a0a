"""tools/pattern.py on synthetic column masses: the numbers BD11 §III.A, §IV.D read off a pattern.

    test_pattern.py TOOLS_DIR OUT_DIR

* stripe count, lambda* and the box-quantization band recovered for 1..10 stripes with noise and
  a second harmonic (peaked stripes), on two grid spacings; peaks within a cell of the truth;
  the mode amplitude within 5% of the one put in; the column mass of a layer integrates to H;
* stripes, squares and hexagons told apart on 2D fields (on the grid and off it), a flat layer;
* C(t, t + 1/f) ≈ -1 and C(t, t + 2/f) ≈ +1 for an alternating pattern, +1 for a harmonic one,
  ≈ 0 for independent noise; for peaked stripes C of m = (P_even - P_odd)/(P_even + P_odd) of the
  harmonics' powers, while that of the dominant mode is -1;
* the command line on a synthetic run folder: the table, the CSV, the exit status.
"""
import csv
import io
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tool_test import check, finish, setup  # noqa: E402

tools, outdir = setup(sys.argv)
import pattern  # noqa: E402
import synthetic_run  # noqa: E402


rng = np.random.default_rng(2011)
H = 5.4

# --- stripes: count, lambda*, band, peaks, amplitude -------------------------------------------
for dx, nx in ((1.0, 168), (0.5, 336)):
    lx = nx * dx
    for count in range(1, 11):
        a = 0.15
        offset = rng.uniform(0, lx)  # the pattern anywhere in the box
        x = (np.arange(nx) + 0.5) * dx
        phase = 2 * math.pi * count * (x - offset) / lx
        # peaked stripes: a second harmonic of half the amplitude, plus white noise of 3% of H per cell
        m_x = H * (1 + a * np.cos(phase) + 0.5 * a * np.cos(2 * phase)) + 0.03 * H * rng.standard_normal(nx)
        case = f"dx = {dx}, {count} stripes"
        n = pattern.stripe_count(m_x)
        check(n == count, f"{case}: stripe count {n}")
        band = pattern.quantization_band(lx, H, count)
        check(abs(band["lambda_star"] - lx / (count * H)) < 1e-12, f"{case}: lambda* {band['lambda_star']}")
        check(abs(band["shorter"] - lx / ((count + 1) * H)) < 1e-12, f"{case}: shorter neighbour")
        check(band["longer"] == math.inf if count == 1 else abs(band["longer"] - lx / ((count - 1) * H)) < 1e-12,
              f"{case}: longer neighbour {band['longer']}")
        check(band["band"][0] < band["lambda_star"] < band["band"][1], f"{case}: band {band['band']}")
        amp = pattern.mode_amplitudes(m_x, 12)
        check(abs(amp[count - 1] - a) < 0.05 * a, f"{case}: amplitude {amp[count - 1]:.4f}, put in {a}")
        peaks = pattern.peak_positions(m_x, dx)
        truth = np.sort((offset + lx * np.arange(count) / count) % lx)
        check(len(peaks) == count, f"{case}: {len(peaks)} peaks")
        if len(peaks) == count:
            gap = np.abs(peaks[:, None] - truth[None, :])
            gap = np.minimum(gap, lx - gap).min(axis=1)
            # a broad peak is flat at its top, so the noise moves it in proportion to lambda
            check(gap.max() <= max(dx, lx / count / 50), f"{case}: peaks {np.round(peaks, 2)} vs {np.round(truth, 2)}")

# the column mass of a layer: nu -> number per area, mean H, the stripes carried through
m = synthetic_run.stripes_mass(168, 4, 0.2)
nu = synthetic_run.layer_fields(m, 40, 0.5)["nu"]
got = pattern.column_mass(nu, 0.5)
floor_mass = 6 / math.pi * synthetic_run.NU_FLOOR * 0.5 * (40 - 12)
check(np.allclose(got, m + floor_mass, rtol=1e-12), "column mass of the synthetic layer")
check(abs(got.mean() - H - floor_mass) < 1e-12, f"mean column mass {got.mean()} is H")

# --- 2D classification -------------------------------------------------------------------------
n2 = 96
x2 = np.arange(n2) + 0.5
X, Y = np.meshgrid(x2, x2)
k = 2 * math.pi * 8 / n2
noise = 0.02 * H * rng.standard_normal((n2, n2))
HEXAGON = (0, math.pi / 3, 2 * math.pi / 3)  # directions of the three wavevectors
cases = {
    "stripes": H * (1 + 0.2 * np.cos(k * X)) + noise,
    "stripes (oblique, weak cross mode)": H * (1 + 0.2 * np.cos(2 * math.pi * (4 * X + 3 * Y) / n2)
                                                + 0.05 * np.cos(2 * math.pi * (-3 * X + 4 * Y) / n2)) + noise,
    "squares": H * (1 + 0.2 * np.cos(k * X) + 0.17 * np.cos(k * Y)) + noise,
    # off the grid: 60 and 120 degrees from (8, 0) fall between bins and leak
    "hexagons": H * (1 + 0.15 * sum(np.cos(k * (math.cos(t) * X + math.sin(t) * Y)) for t in HEXAGON)) + noise,
    "flat": H * (1 + 0.002 * np.cos(k * X)) + 0.0005 * H * rng.standard_normal((n2, n2)),
}
for name, field in cases.items():
    label, details = pattern.classify_pattern(field, 1.0, 1.0)
    check(label == name.split()[0], f"{name}: classified as {label} ({details})")
# a coarse lattice, 3 wavelengths per box: hexagons can only be the distorted triad (3, 0),
# (-1, 3), (-2, -3) (k1 + k2 + k3 = 0; 11.6 and 3.7 degrees, 5% and 20% off the ideal), and the
# square's neighbours (1, 3), (-1, 3) catch leakage from (0, 3) without being peaks
n3 = 48
X3, Y3 = np.meshgrid(np.arange(n3) + 0.5, np.arange(n3) + 0.5)


def lattice(*modes):
    return H * (1 + 0.15 * sum(np.cos(2 * math.pi * (i * X3 + j * Y3) / n3) for i, j in modes))


for name, field in {"hexagons": lattice((3, 0), (-1, 3), (-2, -3)), "squares": lattice((3, 0), (0, 3)),
                    "mixed": lattice((3, 0), (-1, 3)),  # rhombs: two of the hexagon's three wavevectors
                    "stripes": lattice((3, 0)) + 0.02 * H * rng.standard_normal((n3, n3))}.items():
    label, details = pattern.classify_pattern(field, 1.0, 1.0)
    check(label == name, f"{name} on a 3-wavelength lattice: classified as {label} ({details})")
# BD11's box, 168 x 10 sigma at dx = 1: four stripes along y
bd11 = synthetic_run.stripes_mass(168, 4, 0.3, ny=10, noise=0.02, rng=rng)
label, details = pattern.classify_pattern(bd11, 1.0, 1.0)
check(label == "stripes" and abs(details["wavelength"] - 42) < 1e-9, f"BD11 box: {label} {details}")
# hexagons exactly on the grid: Ly chosen so that (4, 7) is at 60 degrees from (8, 0)
dy = 7 / (4 * math.sqrt(3))
Xh, Yh = np.meshgrid(x2, (np.arange(n2) + 0.5) * dy)
hexa = H * (1 + 0.15 * sum(np.cos(k * (math.cos(t) * Xh + math.sin(t) * Yh)) for t in HEXAGON))
label, details = pattern.classify_pattern(hexa, 1.0, dy)
check(label == "hexagons", f"hexagons on the grid (dy = {dy:.4f}): {label} {details}")
check(min(details["ratio_60"], details["ratio_120"]) > 0.9, f"on-grid hexagons: ratios {details}")

# --- subharmonic correlation -------------------------------------------------------------------
cycles = np.arange(0.0, 6.0, 0.5)
# noise of 2% of H per cell against stripes of 20%: |C| ≈ 0.02/(0.02 + 0.02^2) = 0.98
alternating = [synthetic_run.stripes_mass(168, 4, 0.2, c, noise=0.02, rng=rng) for c in cycles]
corr = pattern.subharmonic_correlations(cycles, alternating)
c1 = np.array([c for _, _, c in corr[1]])
c2 = np.array([c for _, _, c in corr[2]])
check(len(c1) == len(cycles) - 2 and len(c2) == len(cycles) - 4, f"pairs {len(c1)}, {len(c2)}")
check(c1.max() < -0.9, f"alternating: C(t, t+1/f) = {np.round(c1, 3)}")
check(c2.min() > 0.9, f"alternating: C(t, t+2/f) = {np.round(c2, 3)}")
check(all(abs(b - a - 1) < 1e-9 for a, b, _ in corr[1]), "pairs are one cycle apart")
harmonic = [synthetic_run.stripes_mass(168, 4, 0.2, 0.0, noise=0.02, rng=rng) for _ in cycles]
c1h = np.array([c for _, _, c in pattern.subharmonic_correlations(cycles, harmonic)[1]])
check(c1h.min() > 0.9, f"harmonic: C(t, t+1/f) = {np.round(c1h, 3)}")
independent = [H + rng.standard_normal(168) for _ in cycles]
ci = pattern.subharmonic_correlations(cycles, independent)
ci = np.array([c for lag in (1, 2) for _, _, c in ci[lag]])
check(np.abs(ci).max() < 0.35 and abs(ci.mean()) < 0.15, f"independent noise: C = {np.round(ci, 3)}")
# peaked stripes (the mass gathered in the peaks, as at ft = 0 in the runs): the even harmonics
# survive a half-wavelength shift, so C of m is well above -1, while the dominant mode's is -1
x = np.arange(168) + 0.5
shape = np.exp(3 * np.cos(2 * math.pi * 4 * x / 168))
peaked = [H * shape / shape.mean() if math.floor(c) % 2 == 0 else H * np.roll(shape, 21) / shape.mean() for c in cycles]
cp = np.array([c for _, _, c in pattern.subharmonic_correlations(cycles, peaked)[1]])
cn = np.array([c for _, _, c in pattern.subharmonic_correlations(cycles, [pattern.mode_component(p, 4) for p in peaked])[1]])
amp = pattern.mode_amplitudes(peaked[0], 84)  # odd: modes 4, 12, 20, ...; even: 8, 16, ...
odd, even = (amp[3::8] ** 2).sum(), (amp[7::8] ** 2).sum()
check(np.allclose(cp, (even - odd) / (even + odd), atol=1e-9) and cp.max() > -0.9,
      f"peaked stripes: C of m = {cp[:2]}, (P_even - P_odd)/(P_even + P_odd) = {(even - odd) / (even + odd):.3f}")
check(np.allclose(cn, -1, atol=1e-9), f"peaked stripes: C of the dominant mode = {cn[:2]}")
# jittered snapshot times (written at the first step past the target) still pair
jitter = cycles + rng.uniform(0, 0.004, cycles.size)
check(len(pattern.subharmonic_correlations(jitter, alternating)[1]) == len(cycles) - 2, "jittered cycles pair")

# --- the command line on a run folder ----------------------------------------------------------
run = os.path.join(outdir, "run")
synthetic_run.write_run(run, [8.0, 8.5, 9.0, 9.5, 10.0, 10.5], nx=60, count=5, amplitude=0.2)
table = os.path.join(outdir, "modes.csv")
buffer = io.StringIO()
stdout, sys.stdout = sys.stdout, buffer
try:
    records = pattern.main([run, "--modes", "6", "--csv", table])
finally:
    sys.stdout = stdout
text = buffer.getvalue()
check([r["stripes"] for r in records] == [5] * 6, f"run folder: stripes {[r['stripes'] for r in records]}")
check("C(t, t + 1/f)" in text and "growth per cycle" in text, "the report has correlations and growth:\n" + text)
with open(table) as f:
    rows = list(csv.DictReader(f))
check(len(rows) == 6 and rows[0]["stripes"] == "5", f"CSV rows {rows[:1]}")
check(abs(float(rows[0]["lambda_star"]) - 60 / (5 * float(rows[0]["H"]))) < 1e-5, "CSV lambda*")
check(float(rows[0]["C_1"]) < -0.9 and float(rows[0]["C_2"]) > 0.9, f"CSV correlations {rows[0]}")
check(float(rows[0]["Cn_1"]) < -0.99 and float(rows[0]["Cn_2"]) > 0.99, f"CSV mode correlations {rows[0]}")
check(rows[-1]["C_1"] == "-", "no partner one cycle after the last snapshot")
# write_run grows the amplitude as 1 + 0.2 ft: one cycle from ft = 8 multiplies it by 2.8/2.6
check(abs(float(rows[2]["A5"]) / float(rows[0]["A5"]) - 2.8 / 2.6) < 0.02, f"growth in the CSV {rows[2]['A5']}")
# a 3D snapshot (BD11's 168 x 10 box): the stripes along y, classified, through the file argument
snap3d = os.path.join(outdir, "box3d.h5")
m3 = synthetic_run.stripes_mass(168, 4, 0.3, ny=10, noise=0.01, rng=rng)
synthetic_run.write_snapshot(snap3d, synthetic_run.layer_fields(m3, 30, 1.0), 250.0)
buffer = io.StringIO()
stdout, sys.stdout = sys.stdout, buffer
try:
    (box,) = pattern.main([snap3d])
finally:
    sys.stdout = stdout
check(box["stripes"] == 4 and box["pattern"] == "stripes" and "class of the last snapshot: stripes" in buffer.getvalue(),
      f"3D snapshot: {box['stripes']} stripes, class {box['pattern']}")
r = subprocess.run([sys.executable, os.path.join(tools, "pattern.py"), run, "--phase", "0.5"],
                   capture_output=True, text=True)
check(r.returncode == 0 and "snap_000005.h5" in r.stdout and "snap_000004.h5" not in r.stdout,
      f"--phase 0.5 keeps the half-cycle snapshots (rc {r.returncode}): {r.stdout} {r.stderr}")
r = subprocess.run([sys.executable, os.path.join(tools, "pattern.py"), os.path.join(outdir, "nothing_here")],
                   capture_output=True, text=True)
check(r.returncode != 0 and "pattern.py:" in r.stderr, f"a missing input fails with a message: {r.stderr}")

finish()
