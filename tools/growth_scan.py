#!/usr/bin/python3
"""The pattern's growth against a control parameter (Gamma_c, docs/validation.md): one row per run.

    tools/growth_scan.py LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--phase 0] [--from 2] [--to 12]
                         [--modes 8] [-o OUT.png]

For each run, from its snapshots at --phase (tools/pattern.py's column mass and modes): the
pattern amplitude A(c) = max_k |c_k|/H at each cycle c, and its mean growth per cycle between
cycles --from and --to, exp of the least-squares slope of ln A(c) (above 1: the pattern grows, the
drive is above onset; below 1 it decays), with the final amplitude, stripe count and the dominant
mode's C(t, t + 1/f). -o draws ln A against the cycle for every run. Importable: amplitude_series(),
growth_rate().
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pattern  # noqa: E402


def amplitude_series(records):
    """[(cycle, max_k A_k, k of the maximum)] of the records, in cycle order."""
    out = []
    for r in sorted(records, key=lambda r: r["cycle"]):
        a = np.nan_to_num(r["amplitudes"], nan=-1.0)
        k = int(np.argmax(a))
        out.append((r["cycle"], float(a[k]), k + 1))
    return out


def growth_rate(series, start, stop):
    """exp(slope of ln A against the cycle) over start <= c <= stop; NaN with fewer than 2 points."""
    pts = [(c, math.log(a)) for c, a, _ in series if start - 1e-9 <= c <= stop + 1e-9 and a > 0]
    if len(pts) < 2:
        return math.nan
    c, y = np.array(pts).T
    return float(math.exp(np.polyfit(c, y, 1)[0]))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", help="LABEL=RUN_DIR (split at the last =)")
    p.add_argument("--phase", type=float, default=0.0)
    p.add_argument("--from", dest="start", type=float, default=2.0)
    p.add_argument("--to", dest="stop", type=float, default=12.0)
    p.add_argument("--modes", type=int, default=8)
    p.add_argument("-o", "--output")
    a = p.parse_args(argv)
    print(f"| run | growth per cycle, cycles {a.start:g}-{a.stop:g} | A at the first / last snapshot | "
          "stripes at the end | C_n(t, t + 1/f), last pair |")
    print("|---|---|---|---|---|")
    rows = []
    if a.output:
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for spec in a.runs:
        label, _, folder = spec.rpartition("=")
        paths = [q for q in pattern.snapshot_paths([folder])]
        recs = [pattern.analyse_snapshot(q, a.modes) for q in paths]
        recs = [r for r in recs if pattern.phase_matches(r["phase"], a.phase)]
        if not recs:
            raise ValueError(f"{folder}: no snapshot at phase {a.phase}")
        s = amplitude_series(recs)
        g = growth_rate(s, a.start, a.stop)
        k = recs[-1]["stripes"]
        corr = pattern.subharmonic_correlations([r["cycle"] for r in recs],
                                                [pattern.mode_component(r["m"], k) for r in recs], lags=(1,))[1]
        c1 = corr[-1][2] if corr else math.nan
        rows.append((label, g, s))
        print(f"| {label} | {g:.3g} | {s[0][1]:.2g} / {s[-1][1]:.2g} | {k} | {c1:+.3f} |")
        if a.output:
            ax.semilogy([c for c, _, _ in s], [x for _, x, _ in s], "o-", markersize=3, label=label)
    if a.output:
        ax.set_xlabel("cycle ft")
        ax.set_ylabel("pattern amplitude max_k |c_k|/H")
        ax.set_title(f"growth of the pattern (phase {a.phase:g})", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.output, dpi=100)
        plt.close(fig)
    return rows


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"growth_scan.py: {e}")
