#!/usr/bin/python3
"""The Mach-number sensitivity table of docs/validation.md from run folders, one row each.

    tools/mach_sensitivity.py LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--cycles 6] [--x peak|valley]

For each run, over its last --cycles completed cycles of cycles.csv (mean ± sample sd):
  * Ma_max over every step of the cycle (BD11's definition, cycles.csv `ma_max_1pct`);
  * Ma_max over the steps in contact with the plate only (`ma_max_contact`; for a run older than
    that column, recomputed from history.csv's rows with plate_force > 1% of the layer's weight,
    marked "≈" since history rows are every output.history_steps steps);
and at its last snapshot at each of --phases (default 0 and 0.1: BD11 Fig. 2's ft = 1.0 and 1.1),
in the column of the pattern's peak (or valley; a 1D column is its own): nu at the plate (lowest
cell), the shock height z_mach (tools/shock.py) and Ma above the shock, the largest Ma within
ABOVE sigma over z_mach ("—" where the run has no snapshot at that phase).
Prints a Markdown table. Importable: contact_maxima(), mean_sd(), run_row().
"""
import argparse
import csv
import glob
import math
import os
import sys
import tomllib

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shock  # noqa: E402

ABOVE = 5.0  # sigma above the shock searched for its Mach number
CONTACT = 0.01  # in contact: plate force above this fraction of the layer's weight (cycle_stats.hpp)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean_sd(values):
    """(mean, sample sd) of a list; sd 0 for one value, (nan, nan) for none."""
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return math.nan, math.nan
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, sd


def contact_maxima(history, weight, cycles):
    """{cycle: max ma_1pct over history rows in contact} for the given cycle indices.

    A row at cycle c (f t) belongs to cycle floor(c - 1e-9), as cycles.csv counts them."""
    out = {}
    for r in history:
        c = float(r["cycle"])
        idx = math.floor(c - 1e-9)
        if idx in cycles and float(r["plate_force"]) / weight > CONTACT and float(r["step"]) > 0:
            out[idx] = max(out.get(idx, 0.0), float(r["ma_1pct"]))
    return out


def profile_numbers(path, where):
    """(ft, nu at the plate, z_mach, Ma above the shock) of one snapshot's column."""
    with h5py.File(path, "r") as h:
        ft = float(h.attrs["cycle"])
    x = None if where == "peak" else shock.column_x(path, where)
    z, prof, _, _ = shock.profiles(path, x)
    res = shock.shock_height(z, prof["nu"], prof["Ma"])
    above = (z > res["z_mach"]) & (z <= res["z_mach"] + ABOVE)
    return ft, float(prof["nu"][0]), res["z_mach"], float(np.max(prof["Ma"][above])) if above.any() else math.nan


def gravity(folder):
    """drive.g of the run's config.toml (1 if the file or the key is missing)."""
    try:
        with open(os.path.join(folder, "config.toml"), "rb") as f:
            return float(tomllib.load(f).get("drive", {}).get("g", 1.0))
    except OSError:
        return 1.0


def run_row(folder, last=6, where="peak", phases=(0.0, 0.1)):
    """dict of the table's numbers for one run folder."""
    rows = read_rows(os.path.join(folder, "cycles.csv"))[-last:]
    cyc = [int(r["cycle"]) for r in rows]
    row = {"cycles": f"{cyc[0]}-{cyc[-1]}" if cyc else "-"}
    row["ma_all"] = mean_sd([float(r["ma_max_1pct"]) for r in rows])
    if rows and "ma_max_contact" in rows[0]:
        row["ma_contact"] = mean_sd([float(r["ma_max_contact"]) for r in rows])
        row["approx"] = False
    else:
        history = read_rows(os.path.join(folder, "history.csv"))
        weight = float(history[0]["mass"]) * gravity(folder)
        m = contact_maxima(history, weight, set(cyc))
        row["ma_contact"] = mean_sd([m.get(c, math.nan) for c in cyc])
        row["approx"] = True
    snaps = {ph: [] for ph in phases}
    for p in sorted(glob.glob(os.path.join(folder, "snap_*.h5"))):
        with h5py.File(p, "r") as h:
            c = float(h.attrs["cycle"])
        for ph in phases:
            d = (c - ph) % 1.0
            if min(d, 1 - d) < 1e-3:
                snaps[ph].append((c, p))
    row["profiles"] = {ph: profile_numbers(max(s)[1], where) if s else (math.nan,) * 4 for ph, s in snaps.items()}
    return row


def fmt(ms, digits=3):
    m, sd = ms
    return "—" if math.isnan(m) else f"{m:.{digits}g} ± {sd:.2g}"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", help="LABEL=RUN_DIR (split at the last =)")
    p.add_argument("--cycles", type=int, default=6)
    p.add_argument("--x", default="peak", help="peak or valley: the column of the profile")
    p.add_argument("--phases", default="0,0.1", help="phases ft mod 1 of the profiles, comma-separated")
    a = p.parse_args(argv)
    phases = tuple(float(x) for x in a.phases.split(","))
    head = "| run | cycles | Ma_max, every step | Ma_max, in contact |"
    for ph in phases:
        head += f" ft ≡ {ph:g}: ft, ν plate, shock z (σ), Ma above |"
    print(head)
    print("|---" * (4 + len(phases)) + "|")
    rows = []
    for spec in a.runs:
        label, _, folder = spec.rpartition("=")
        r = run_row(folder, a.cycles, a.x, phases)
        rows.append((label, r))
        line = f"| {label} | {r['cycles']} | {fmt(r['ma_all'])} | {'≈ ' if r['approx'] else ''}{fmt(r['ma_contact'])} |"
        for ph in phases:
            ft, nu, zs, ma = r["profiles"][ph]
            line += " — |" if math.isnan(ft) else f" {ft:.2f}, {nu:.2f}, {zs:.1f}, {ma:.2g} |"
        print(line)
    return rows


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError, IndexError) as e:
        sys.exit(f"mach_sensitivity.py: {e}")
