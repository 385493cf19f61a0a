#!/usr/bin/python3
"""The frequency-sweep figures of BD11 (Figs. 5-9) from a sweep table, one row per f*.

    tools/sweep_figures.py TABLE.csv [-o OUT_DIR]

TABLE.csv has a header line with (at least) the columns
    f_star, ma_max_mean, ma_max_sd, dpdz_max_mean, dpdz_max_sd, dpdx_max_mean, dpdx_max_sd,
    ux_mean, ux_sd, stripes, lambda_star, subharmonic_corr
('#' lines are comments): the BD11 §IV statistics over the sampled cycles, mean and standard
deviation, in the units sigma = M = g = 1 (docs/analysis.md). Writes into OUT_DIR (default: the
table's folder):
  fig5_ma_max_vs_fstar.png     Ma_max against f*                                     (BD11 Fig. 5)
  fig6_pressure_gradients.png  (a) <|dp/dz|_max> against Ma_max,
                               (b) <|dp/dx|_max> against <|dp/dz|_max>               (BD11 Fig. 6)
  fig7_ux_vs_dpdx.png          <|u_x|> against <|dp/dx|_max>                         (BD11 Fig. 7)
  ux_vs_fstar.png              <|u_x|> against f*                                    (not in BD11)
  fig8_lambda_vs_ux.png        lambda* against <|u_x|>                               (BD11 Fig. 8)
  fig9_dispersion.png          lambda* against f*, with lambda* = 1 + 1.1 f*^-1.32 (BD11 Fig. 9)
Error bars: the standard deviations of the table; on lambda* the box quantization (half-way to
the wavelengths of one stripe more and one fewer, tools/pattern.py). Rows whose pattern is not
subharmonic (subharmonic_corr > SUBHARMONIC; the column is meant to hold the dominant mode's
C_n(t, t + 1/f) of tools/pattern.py, -1 for any subharmonic pattern) are drawn as open symbols.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pattern  # noqa: E402

COLUMNS = ("f_star", "ma_max_mean", "ma_max_sd", "dpdz_max_mean", "dpdz_max_sd", "dpdx_max_mean", "dpdx_max_sd",
           "ux_mean", "ux_sd", "stripes", "lambda_star", "subharmonic_corr")
# Drawn when the table has them (granhydro sweep's sweep.csv does): Ma_max over the steps in
# contact with the plate only (docs/output.md, ma_max_contact).
OPTIONAL = ("ma_contact_mean", "ma_contact_sd")
# C(t, t + 1/f) is -1 for a subharmonic pattern (pattern.subharmonic_correlations); above this
# the row's pattern is not called subharmonic and its symbols are open.
SUBHARMONIC = -0.5
# Umbanhowar & Swinney (2000), quoted in BD11 §IV: lambda* = 1 + 1.1 f*^-(1.32 ± 0.03)
FIT_OFFSET, FIT_SCALE, FIT_EXPONENT, FIT_EXPONENT_ERROR = 1.0, 1.1, 1.32, 0.03

LABELS = {"f_star": "f* = f sqrt(H/g)", "ma_max": "Ma_max", "dpdz_max": "<|dp/dz|_max> sigma^3/(M g)",
          "dpdx_max": "<|dp/dx|_max> sigma^3/(M g)", "ux": "<|u_x|>/sqrt(g sigma)", "lambda_star": "lambda* = lambda/H"}


def dispersion_fit(f_star, exponent=FIT_EXPONENT):
    """The experimental dispersion relation lambda*(f*) quoted by BD11 §IV."""
    return FIT_OFFSET + FIT_SCALE * np.asarray(f_star, dtype=np.float64) ** -exponent


def read_table(path):
    """dict column -> float array, rows sorted by f_star; a missing column is a ValueError."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if line.strip() and not line.startswith("#")))
    if not rows:
        raise ValueError(f"{path} has no rows")
    missing = [c for c in COLUMNS if c not in rows[0]]
    if missing:
        raise ValueError(f"{path} lacks the column(s) {', '.join(missing)}")

    def number(text):
        try:
            return float(text)
        except (TypeError, ValueError):
            return math.nan

    present = COLUMNS + tuple(c for c in OPTIONAL if c in rows[0])
    table = {c: np.array([number(r[c]) for r in rows]) for c in present}
    order = np.argsort(table["f_star"])
    return {c: v[order] for c, v in table.items()}


def lambda_error_bars(table):
    """(below, above) of each row's lambda*: its box-quantization band (pattern.quantization_band)."""
    below, above = [], []
    for n, lam in zip(table["stripes"], table["lambda_star"]):
        if not (n >= 1 and np.isfinite(lam)):
            below.append(math.nan)
            above.append(math.nan)
            continue
        box = lam * n  # Lx/H
        low, high = pattern.quantization_band(box, 1.0, int(round(n)))["band"]
        below.append(lam - low)
        above.append(min(high - lam, 10 * lam))  # one stripe: no longer neighbour; cap the bar
    return np.array([below, above])


def _points(ax, x, y, xerr, yerr, subharmonic, label=None):
    for mask, face in ((subharmonic, "k"), (~subharmonic, "none")):
        if mask.any():
            ax.errorbar(x[mask], y[mask], xerr=None if xerr is None else _select(xerr, mask),
                        yerr=None if yerr is None else _select(yerr, mask), fmt="o", color="k",
                        markerfacecolor=face, capsize=3, markersize=5, linewidth=1,
                        label=label if face == "k" else "not subharmonic")


def _select(err, mask):
    err = np.asarray(err)
    return err[..., mask]


def _axes(xlabel, ylabel, title):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    return fig, ax


def figures(t):
    """[(file name, Figure)] of the sweep figures."""
    sub = t["subharmonic_corr"] <= SUBHARMONIC
    lam_err = lambda_error_bars(t)
    out = []

    fig, ax = _axes(LABELS["f_star"], LABELS["ma_max"], "maximum Mach number against frequency (BD11 Fig. 5)")
    _points(ax, t["f_star"], t["ma_max_mean"], None, t["ma_max_sd"], sub, label="over every step (BD11)")
    if "ma_contact_mean" in t:
        ax.errorbar(t["f_star"], t["ma_contact_mean"], yerr=t.get("ma_contact_sd"), fmt="s", color="tab:blue",
                    markerfacecolor="none", capsize=3, markersize=5, linewidth=1, label="in contact with the plate")
        ax.legend(fontsize=8)
    out.append(("fig5_ma_max_vs_fstar.png", fig))

    fig, (a, b) = plt.subplots(2, 1, figsize=(6, 8))
    _points(a, t["ma_max_mean"], t["dpdz_max_mean"], t["ma_max_sd"], t["dpdz_max_sd"], sub)
    a.set_xlabel(LABELS["ma_max"])
    a.set_ylabel(LABELS["dpdz_max"])
    a.set_title("(a) vertical pressure gradient against Ma_max (BD11 Fig. 6a)", fontsize=10)
    _points(b, t["dpdz_max_mean"], t["dpdx_max_mean"], t["dpdz_max_sd"], t["dpdx_max_sd"], sub)
    b.set_xlabel(LABELS["dpdz_max"])
    b.set_ylabel(LABELS["dpdx_max"])
    b.set_title("(b) horizontal against vertical pressure gradient (BD11 Fig. 6b)", fontsize=10)
    for axis in (a, b):
        axis.grid(True, alpha=0.3)
    fig.tight_layout()
    out.append(("fig6_pressure_gradients.png", fig))

    fig, ax = _axes(LABELS["dpdx_max"], LABELS["ux"],
                    "horizontal speed against horizontal pressure gradient (BD11 Fig. 7)")
    _points(ax, t["dpdx_max_mean"], t["ux_mean"], t["dpdx_max_sd"], t["ux_sd"], sub)
    out.append(("fig7_ux_vs_dpdx.png", fig))

    fig, ax = _axes(LABELS["f_star"], LABELS["ux"], "horizontal speed against frequency")
    _points(ax, t["f_star"], t["ux_mean"], None, t["ux_sd"], sub)
    out.append(("ux_vs_fstar.png", fig))

    fig, ax = _axes(LABELS["ux"], LABELS["lambda_star"], "wavelength against horizontal speed (BD11 Fig. 8)")
    _points(ax, t["ux_mean"], t["lambda_star"], t["ux_sd"], lam_err, sub)
    out.append(("fig8_lambda_vs_ux.png", fig))

    fig, ax = _axes(LABELS["f_star"], LABELS["lambda_star"], "dispersion relation (BD11 Fig. 9)")
    finite = t["f_star"][np.isfinite(t["f_star"]) & (t["f_star"] > 0)]
    grid = np.linspace(0.9 * finite.min(), 1.1 * finite.max(), 200)
    ax.fill_between(grid, dispersion_fit(grid, FIT_EXPONENT - FIT_EXPONENT_ERROR),
                    dispersion_fit(grid, FIT_EXPONENT + FIT_EXPONENT_ERROR), color="0.85", linewidth=0)
    ax.plot(grid, dispersion_fit(grid), "k-", linewidth=1.2, label="1 + 1.1 f*^-1.32 (Umbanhowar & Swinney)")
    _points(ax, t["f_star"], t["lambda_star"], None, lam_err, sub, label="simulation")
    ax.legend(fontsize=8)
    out.append(("fig9_dispersion.png", fig))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("table", help="the sweep table (CSV)")
    p.add_argument("-o", "--out-dir", help="folder for the PNGs (default: the table's folder)")
    args = p.parse_args(argv)
    table = read_table(args.table)
    out_dir = args.out_dir or os.path.dirname(os.path.abspath(args.table))
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for name, fig in figures(table):
        path = os.path.join(out_dir, name)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


if __name__ == "__main__":
    try:
        print("\n".join(main()))
    except (OSError, ValueError) as e:
        sys.exit(f"sweep_figures.py: {e}")
