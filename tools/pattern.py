#!/usr/bin/python3
"""Standing-wave patterns of a shaken layer from its column mass (BD11 §III.A, §IV.D, Figs. 1, 8, 9).

    tools/pattern.py RUN_DIR [--phase 0] [--modes 8] [--csv OUT.csv]
    tools/pattern.py SNAP.h5 [SNAP.h5 ...] [--modes 8] [--csv OUT.csv]

The pattern is read from the column mass m(x, y) = integral of n dz over the whole column (n the
number density, nu = (pi/6) n sigma^3), a number per unit area whose mean is the layer depth H.
Peaks of the pattern are maxima of m, valleys its minima, whatever the layer's height: so the
measure is the same at every phase, on the plate or in flight.

For every snapshot (RUN_DIR: those listed in RUN_DIR/snapshots.txt) the command prints the cycle
ft, the phase, H, the stripe count (the dominant Fourier mode along x), lambda = Lx/count,
lambda* = lambda/H with the box-quantized neighbours, and the mode amplitudes |m_k|/H for
k = 1..K; then the growth per cycle of the leading modes, the subharmonic correlations
C(t, t + 1/f) and C(t, t + 2/f) of m and of its dominant mode, and in 3D the 2D pattern class (stripes, squares, hexagons).
Definitions and thresholds: docs/analysis.md. Importable: every function below, main(argv).
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import side_view  # noqa: E402  (read_snapshot)

# A snapshot's phase matches --phase P, and two snapshots are 1/f or 2/f apart, within this many
# cycles: snapshots are written at the first step past the target time, a tiny fraction of a cycle.
CYCLE_TOLERANCE = 0.02

# 2D classifier (docs/analysis.md, "Stripes, squares, hexagons"). The pattern's wavevectors are
# the local maxima of the power spectrum; one is a partner of the strongest, k1, when it carries
# at least SIMILAR_POWER times k1's power, lies on the ring |k| = |k1| within RING_TOLERANCE
# (relative, or one grid step of k if that is more) and its direction, as a line (±k are one
# mode), is within ANGLE_TOLERANCE of 60, 90 or 120 degrees from k1's. 15 degrees is half the 30
# between 60 and 90: each partner is given to the nearest of the three ideal angles. So wide a
# window is needed because a periodic box only holds the wavevectors (2 pi i/Lx, 2 pi j/Ly): with
# 3 wavelengths per box a hexagon must be drawn on (3, 0), (-1, 3), (-2, -3), partners 11.6 and
# 3.7 degrees and 5% and 20% off the ideal.
RING_TOLERANCE = 0.15
ANGLE_TOLERANCE = 15.0
SIMILAR_POWER = 0.5
# Below this cosine amplitude of the dominant wavevector, relative to H, the layer is called flat.
FLAT_AMPLITUDE = 0.01


def column_mass(nu, dz, sigma=1.0):
    """m[j, i] = sum_k n[k, j, i] dz with n = 6 nu / (pi sigma^3): particles per unit area.

    nu has shape (nz, ny, nx) as in a snapshot. The mean of m over the plate is H = N/(Lx Ly)."""
    n = 6.0 * np.asarray(nu, dtype=np.float64) / (math.pi * sigma ** 3)
    return n.sum(axis=0) * dz


def mass_profile(m):
    """m(x): the column mass averaged over y (BD11's stripes lie along y), shape (nx,)."""
    return np.asarray(m, dtype=np.float64).reshape(-1, np.shape(m)[-1]).mean(axis=0)


def mode_coefficients(m_x):
    """Complex Fourier coefficients c_k, k = 0 .. nx//2, of m(x) = sum_k |c_k| cos(2 pi k x/Lx + arg c_k).

    c_0 is the mean (= H); |c_k| for 0 < k < nx/2 is the amplitude of the cosine, so a pattern
    m = H (1 + a cos(2 pi k x/Lx)) has |c_k|/H = a. The Nyquist coefficient (even nx) is not doubled."""
    m_x = np.asarray(m_x, dtype=np.float64)
    c = np.fft.rfft(m_x) / m_x.size
    c[1:(m_x.size + 1) // 2] *= 2.0
    return c


def mode_amplitudes(m_x, modes):
    """|c_k|/H for k = 1 .. modes (NaN beyond the Nyquist mode), as a float array of length modes."""
    c = mode_coefficients(m_x)
    h = c[0].real
    out = np.full(modes, np.nan)
    top = min(modes, c.size - 1)
    out[:top] = np.abs(c[1:top + 1]) / h
    return out


def stripe_count(m_x):
    """The wavenumber index k >= 1 of the largest |c_k|: how many wavelengths fit in Lx (0 if nx < 2)."""
    c = mode_coefficients(m_x)
    if c.size < 2:
        return 0
    return int(np.argmax(np.abs(c[1:]))) + 1


def lambda_star(length_x, depth, count):
    """lambda* = Lx/(count H), the dimensionless wavelength of BD11 §IV.D (inf for count 0)."""
    return math.inf if count <= 0 else length_x / (count * depth)


def quantization_band(length_x, depth, count):
    """The box-quantized wavelengths around count stripes (BD11's error bars on lambda*, Figs. 8-9).

    A periodic box of length Lx holds only lambda* = Lx/(n H). Returns a dict with
    'lambda_star' (n = count), 'shorter' (n = count + 1), 'longer' (n = count - 1; inf for
    count 1), and 'band' = (low, high), the values half-way to the neighbours: every lambda* in
    the band is nearer to this count's wavelength than to a neighbour's."""
    here = lambda_star(length_x, depth, count)
    shorter = lambda_star(length_x, depth, count + 1)
    longer = lambda_star(length_x, depth, count - 1)
    return {"lambda_star": here, "shorter": shorter, "longer": longer,
            "band": (0.5 * (here + shorter), 0.5 * (here + longer))}


def low_pass(m_x, kmax):
    """m(x) keeping the Fourier modes k <= kmax: smooths cell-scale noise before peak finding."""
    spectrum = np.fft.rfft(np.asarray(m_x, dtype=np.float64))
    spectrum[kmax + 1:] = 0.0
    return np.fft.irfft(spectrum, n=len(m_x))


def peak_positions(m_x, dx, count=None, harmonics=3):
    """x of the peaks of the pattern: maxima of m(x), periodic in x, sorted.

    m is first low-passed to the modes k <= harmonics * count (count: the stripe count unless
    given), so noise at the cell scale makes no extra peaks while the peaks' shapes keep their
    first harmonics. Maxima below the mean H are not peaks; of two maxima closer than half a
    wavelength only the higher is kept. Each position is refined to a fraction of a cell by a
    parabola through the maximum and its two neighbours."""
    m_x = np.asarray(m_x, dtype=np.float64)
    nx = m_x.size
    if count is None:
        count = stripe_count(m_x)
    if count <= 0 or nx < 3:
        return np.array([])
    smooth = low_pass(m_x, min(nx // 2, harmonics * count))
    left, right = np.roll(smooth, 1), np.roll(smooth, -1)
    candidates = np.flatnonzero((smooth > left) & (smooth >= right) & (smooth > smooth.mean()))
    min_gap = 0.5 * nx / count  # cells
    kept = []
    for i in sorted(candidates, key=lambda i: -smooth[i]):
        if all(min(abs(i - j), nx - abs(i - j)) >= min_gap for j in kept):
            kept.append(i)
    positions = []
    for i in kept:
        a, b, c = smooth[(i - 1) % nx], smooth[i], smooth[(i + 1) % nx]
        curvature = a - 2 * b + c
        shift = 0.5 * (a - c) / curvature if curvature < 0 else 0.0
        positions.append(((i + 0.5 + shift) * dx) % (nx * dx))
    return np.sort(np.array(positions))


def pearson(a, b):
    """Pearson correlation of two arrays of the same shape (NaN if either is constant)."""
    a = np.ravel(a) - np.mean(a)
    b = np.ravel(b) - np.mean(b)
    norm = math.sqrt(float(np.dot(a, a)) * float(np.dot(b, b)))
    return float(np.dot(a, b)) / norm if norm > 0 else math.nan


def subharmonic_correlations(cycles, masses, lags=(1, 2), tolerance=CYCLE_TOLERANCE):
    """C(t, t + L/f) of the mean-removed column mass for each lag L (in plate cycles).

    cycles: the snapshots' `cycle` attributes (f t); masses: their m arrays (any shape, all the
    same). Snapshots are paired when their cycles differ by L within `tolerance`. A subharmonic
    pattern (BD11 §III.A: a peak becomes a valley after one cycle) gives C ≈ -1 at L = 1 and
    C ≈ +1 at L = 2; a harmonic one +1 at both; independent noise ≈ 0.
    Returns {L: [(cycle_a, cycle_b, C), ...]} in the order of cycle_a."""
    order = np.argsort(cycles)
    cycles = np.asarray(cycles, dtype=np.float64)
    out = {}
    for lag in lags:
        pairs = []
        for a in order:
            gaps = np.abs(cycles - cycles[a] - lag)
            b = int(np.argmin(gaps))
            if gaps[b] <= tolerance:
                pairs.append((float(cycles[a]), float(cycles[b]), pearson(masses[a], masses[b])))
        out[lag] = pairs
    return out


def mode_component(m, k):
    """The mode-k part |c_k| cos(2 pi k x/Lx + arg c_k) of m(x) (m averaged over y first).

    Its correlation between two snapshots is cos of the mode's phase shift: -1 when the mode's
    peaks become valleys, whatever the pattern's shape. The Pearson C of the whole m is pulled
    toward 0 by the even harmonics of peaked stripes, which a half-wavelength shift leaves in place:
    C = (P_even - P_odd)/(P_even + P_odd) for a subharmonic pattern of stripe count n, P_odd the
    power in the modes n, 3n, 5n, ... and P_even in 2n, 4n, ..."""
    spectrum = np.fft.rfft(mass_profile(m))
    keep = np.zeros_like(spectrum)
    keep[k] = spectrum[k]
    return np.fft.irfft(keep, n=np.shape(m)[-1])


def spectrum_2d(m, dx, dy):
    """Power |c(kx, ky)|^2 of the mean-removed m(x, y), with c = FFT2/(nx ny), on the FFT grid.

    Returns (power of shape (ny, nx), kx, ky), kx and ky the physical wavenumbers (2 pi/length)
    of the columns and rows, in numpy's FFT order. A cosine of amplitude a at (kx, ky) puts
    (a/2)^2 at +k and at -k."""
    m = np.asarray(m, dtype=np.float64)
    ny, nx = m.shape
    c = np.fft.fft2(m - m.mean()) / (nx * ny)
    kx = 2 * math.pi * np.fft.fftfreq(nx, d=dx)
    ky = 2 * math.pi * np.fft.fftfreq(ny, d=dy)
    return np.abs(c) ** 2, kx, ky


def _neighbourhood_sum(power):
    """Each bin's power plus its 8 neighbours' (periodic): a wavevector that falls between grid
    points (a field that is not periodic in the box) leaks into its neighbours, so the power of a
    spectral peak is counted over the 3 x 3 block around it."""
    total = np.zeros_like(power)
    for sj in (-1, 0, 1):
        for si in (-1, 0, 1):
            total += np.roll(np.roll(power, sj, axis=0), si, axis=1)
    return total


def _local_maxima(power):
    """Mask of the bins at least as strong as their 8 neighbours (periodic) and non-zero."""
    peak = power > 0
    for sj in (-1, 0, 1):
        for si in (-1, 0, 1):
            if sj or si:
                peak &= power >= np.roll(np.roll(power, sj, axis=0), si, axis=1)
    return peak


def classify_pattern(m, dx, dy, ring_tolerance=RING_TOLERANCE, angle_tolerance=ANGLE_TOLERANCE,
                     similar_power=SIMILAR_POWER, flat_amplitude=FLAT_AMPLITUDE):
    """'stripes', 'squares', 'hexagons', 'mixed' or 'flat' for the column mass m(x, y), shape (ny, nx).

    k1 is the strongest wavevector. Its partners (module constants above) are the other spectral
    peaks on its ring with >= similar_power x its power, each assigned to 60, 90 or 120 degrees:
      hexagons  if there are partners at both 60 and 120 degrees (three wavevectors at 60);
      squares   otherwise, if there is a partner at 90 degrees (two orthogonal wavevectors);
      mixed     otherwise, if any other peak on the ring has >= similar_power x P(k1) (e.g. two
                wavevectors at 60 degrees without the third: rhombs);
      stripes   otherwise (the power sits in the single wavevector ±k1);
      flat      if k1's cosine amplitude is below flat_amplitude x H.
    Powers are 3 x 3 block sums around each peak. Returns (label, details): k1, its wavelength and
    amplitude/H, and ratio_60, ratio_90, ratio_120, ratio_other, the strongest peak's power at
    each angle (on the ring; ratio_other: at any angle but 0) over k1's."""
    m = np.asarray(m, dtype=np.float64)
    depth = m.mean()
    power, kx, ky = spectrum_2d(m, dx, dy)
    block = _neighbourhood_sum(power)
    j1, i1 = np.unravel_index(int(np.argmax(power)), power.shape)
    k1 = np.array([kx[i1], ky[j1]])
    p1, r1 = block[j1, i1], math.hypot(*k1)
    details = {"k1": (float(k1[0]), float(k1[1])), "wavelength": 2 * math.pi / r1 if r1 > 0 else math.inf,
               "amplitude": 2 * math.sqrt(p1) / depth if depth > 0 else math.nan}
    kxx, kyy = np.meshgrid(kx, ky)
    step = 2 * math.pi / min(m.shape[1] * dx, m.shape[0] * dy)  # the coarser grid step of k
    tolerance = max(ring_tolerance * r1, step)
    peaks = _local_maxima(power) & (np.abs(np.hypot(kxx, kyy) - r1) <= tolerance)
    # direction of each wavevector relative to k1, as a line: in [0, 180) degrees
    relative = (np.degrees(np.arctan2(kyy, kxx) - math.atan2(k1[1], k1[0]))) % 180.0
    windows = {"60": np.abs(relative - 60.0) <= angle_tolerance, "90": np.abs(relative - 90.0) <= angle_tolerance,
               "120": np.abs(relative - 120.0) <= angle_tolerance,
               "other": (relative > angle_tolerance) & (relative < 180.0 - angle_tolerance)}  # any but ±k1
    for name, window in windows.items():
        window = window & peaks
        details["ratio_" + name] = float(block[window].max() / p1) if window.any() and p1 > 0 else 0.0
    if not details["amplitude"] >= flat_amplitude:
        label = "flat"
    elif min(details["ratio_60"], details["ratio_120"]) >= similar_power:
        label = "hexagons"
    elif details["ratio_90"] >= similar_power:
        label = "squares"
    elif details["ratio_other"] >= similar_power:
        label = "mixed"  # a second strong wavevector, but not at 90 degrees nor a 60-degree triad
    else:
        label = "stripes"
    details["label"] = label
    return label, details


def analyse_snapshot(path, modes=8, sigma=1.0):
    """Everything the table prints for one snapshot, as a dict (m included, for correlations)."""
    nu, attrs = side_view.read_snapshot(path, "nu")
    m = column_mass(nu, attrs["dz"], sigma)
    m_x = mass_profile(m)
    depth = float(m_x.mean())
    length_x = nu.shape[2] * attrs["dx"]
    count = stripe_count(m_x)
    record = {"name": os.path.basename(path), "cycle": float(attrs.get("cycle", math.nan)),
              "phase": float(attrs.get("phase", math.nan)), "H": depth, "Lx": length_x,
              "stripes": count, "lambda": length_x / count if count else math.inf,
              "amplitudes": mode_amplitudes(m_x, modes), "peaks": peak_positions(m_x, attrs["dx"], count),
              "m": m, "pattern": None}
    record.update(quantization_band(length_x, depth, count))
    if nu.shape[1] > 1 and nu.shape[2] > 1:
        record["pattern"] = classify_pattern(m, attrs["dx"], attrs["dy"])[0]
    return record


def phase_matches(phase, wanted, tolerance=CYCLE_TOLERANCE):
    """True if phase equals wanted modulo 1, within tolerance (0.99 matches 0)."""
    d = (phase - wanted) % 1.0
    return min(d, 1.0 - d) <= tolerance


def growth_per_cycle(records, mode):
    """[(cycle, A_k(cycle)/A_k(cycle - 1))] between snapshots one cycle apart (same phase)."""
    cycles = np.array([r["cycle"] for r in records])
    out = []
    for r in records:
        gaps = np.abs(cycles - (r["cycle"] - 1.0))
        j = int(np.argmin(gaps))
        if gaps[j] <= CYCLE_TOLERANCE:
            before = records[j]["amplitudes"][mode - 1]
            out.append((r["cycle"], r["amplitudes"][mode - 1] / before if before > 0 else math.nan))
    return out


def leading_modes(records, how_many=3):
    """The modes with the largest amplitudes in the last snapshot, largest first."""
    last = np.nan_to_num(records[-1]["amplitudes"], nan=-1.0)
    return [int(k) + 1 for k in np.argsort(-last)[:how_many]]


def snapshot_paths(inputs):
    """The snapshots named by the command line: RUN_DIR (via snapshots.txt) or .h5 files."""
    if len(inputs) == 1 and os.path.isdir(inputs[0]):
        index = os.path.join(inputs[0], "snapshots.txt")
        with open(index) as f:
            names = [line.split()[0] for line in f if line.strip()]
        if not names:
            raise OSError(f"{index} lists no snapshots")
        return [os.path.join(inputs[0], n) for n in names]
    return list(inputs)


def _fmt(x, spec=".4g"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def print_report(records, modes, out=None):
    w = (out or sys.stdout).write
    head = f"{'snapshot':>16} {'cycle':>7} {'phase':>5} {'H':>6} {'n':>3} {'lambda':>7} {'lambda*':>7}" \
           f" {'band':>13}  " + " ".join(f"{'A' + str(k):>8}" for k in range(1, modes + 1))
    w("# A_k = |m_k|/H, the cosine amplitude of mode k of the column mass, relative to H\n" + head + "\n")
    for r in records:
        band = f"{r['band'][0]:.2f}-{r['band'][1]:.2f}" if r["stripes"] > 1 else f">{r['band'][0]:.2f}"
        w(f"{r['name']:>16} {r['cycle']:7.3f} {round(r['phase'], 2) % 1.0:5.2f} {r['H']:6.3f} {r['stripes']:3d}"
          f" {_fmt(r['lambda'], '7.2f')} {_fmt(r['lambda_star'], '7.3f')} {band:>13}  "
          + " ".join(_fmt(a, "8.2e") for a in r["amplitudes"]) + "\n")
    last = records[-1]
    w(f"\nlast snapshot {last['name']}: {last['stripes']} stripes, lambda = {last['lambda']:.2f} sigma, "
      f"lambda* = {last['lambda_star']:.3f} (neighbours {last['shorter']:.3f}, {last['longer']:.3f}); "
      f"peaks at x = {', '.join(f'{x:.1f}' for x in last['peaks'])}\n")
    if last["pattern"]:
        w(f"2D pattern class of the last snapshot: {last['pattern']}\n")
    lead = leading_modes(records)
    for phase in sorted({round(r["phase"], 2) % 1.0 for r in records}):
        same = [r for r in records if phase_matches(r["phase"], phase)]
        rows = {k: dict(growth_per_cycle(same, k)) for k in lead}
        cycles = sorted({c for g in rows.values() for c in g})
        if not cycles:
            continue
        w(f"\ngrowth per cycle A_k(c)/A_k(c-1), phase {phase:.2f}, leading modes {lead}\n")
        w(f"{'cycle':>7} " + " ".join(f"{'k=' + str(k):>8}" for k in lead) + "\n")
        for c in cycles:
            w(f"{c:7.3f} " + " ".join(_fmt(rows[k].get(c, math.nan), "8.3f") for k in lead) + "\n")
    cycles = [r["cycle"] for r in records]
    corr = subharmonic_correlations(cycles, [r["m"] for r in records])
    n = last["stripes"]
    corr_mode = subharmonic_correlations(cycles, [mode_component(r["m"], n) for r in records])
    for what, table in (("m - H", corr), (f"mode k = {n} of m", corr_mode)):
        for lag, pairs in table.items():
            if pairs:
                values = np.array([p[2] for p in pairs])
                w(f"\nC(t, t + {lag}/f) of {what}: mean {np.nanmean(values):+.3f} over {len(pairs)} pairs; last:"
                  + "".join(f"  {a:.2f}->{b:.2f} {c:+.3f}" for a, b, c in pairs[-4:]) + "\n")
    return corr, corr_mode


def write_csv(path, records, modes, corr, corr_mode):
    """One row per snapshot; C_L and Cn_L: the correlation of m, and of its dominant mode, with
    the snapshot L cycles later ('-' if none)."""
    after = {lag: {a: c for a, _, c in pairs} for lag, pairs in corr.items()}
    after_mode = {lag: {a: c for a, _, c in pairs} for lag, pairs in corr_mode.items()}
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["snapshot", "cycle", "phase", "H", "stripes", "lambda", "lambda_star", "band_low",
                      "band_high"] + [f"A{k}" for k in range(1, modes + 1)] + ["C_1", "C_2", "Cn_1", "Cn_2", "pattern"])
        for r in records:
            out.writerow([r["name"], f"{r['cycle']:.6g}", f"{r['phase']:.6g}", f"{r['H']:.6g}", r["stripes"],
                          f"{r['lambda']:.6g}", f"{r['lambda_star']:.6g}", f"{r['band'][0]:.6g}",
                          f"{r['band'][1]:.6g}"] + [f"{a:.6g}" for a in r["amplitudes"]]
                         + [_fmt(after.get(lag, {}).get(r["cycle"]), ".6g") for lag in (1, 2)]
                         + [_fmt(after_mode.get(lag, {}).get(r["cycle"]), ".6g") for lag in (1, 2)]
                         + [r["pattern"] or ""])


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("inputs", nargs="+", help="a run folder (with snapshots.txt) or snapshot files")
    p.add_argument("--phase", type=float, default=None,
                   help="only snapshots at this phase ft mod 1 (within %.2f cycles)" % CYCLE_TOLERANCE)
    p.add_argument("--modes", type=int, default=8, help="mode amplitudes k = 1..K to print (default 8)")
    p.add_argument("--csv", help="also write the table, one row per snapshot, to this CSV file")
    p.add_argument("--sigma", type=float, default=1.0, help="grain diameter in the snapshot's units (default 1)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    records = []
    for path in snapshot_paths(args.inputs):
        if not os.path.isfile(path):
            print(f"pattern.py: skipping {path}: not written yet", file=sys.stderr)
            continue
        r = analyse_snapshot(path, args.modes, args.sigma)
        if args.phase is None or phase_matches(r["phase"], args.phase):
            records.append(r)
    if not records:
        raise OSError("no snapshots to analyse" + (f" at phase {args.phase}" if args.phase is not None else ""))
    records.sort(key=lambda r: r["cycle"])
    corr, corr_mode = print_report(records, args.modes)
    if args.csv:
        write_csv(args.csv, records, args.modes, corr, corr_mode)
    return records


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError) as e:
        sys.exit(f"pattern.py: {e}")
