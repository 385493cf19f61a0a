#!/usr/bin/python3
"""Time series of a granhydro history file.

    tools/plot_history.py HISTORY.csv -o OUT.png [--columns a,b,c] [--x time]

HISTORY.csv: one header line of column names, then one row per sample; lines starting with '#'
are comments. The x axis is the column named by --x, else 'time' or 't' if present, else the first
column. Every other column (or those given by --columns) gets its own panel, sharing x.
Importable: read_history(), draw(), main(argv).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_history(path):
    """Returns (column names, dict name -> float array); non-numeric cells become NaN."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if line.strip() and not line.startswith("#"))]
    if not rows:
        raise ValueError(f"{path} is empty")
    names = [n.strip() for n in rows[0]]

    def number(text):
        try:
            return float(text)
        except ValueError:
            return float("nan")

    table = np.array([[number(c) for c in r] + [np.nan] * (len(names) - len(r)) for r in rows[1:]],
                     dtype=np.float64).reshape(-1, len(names))
    return names, {n: table[:, k] for k, n in enumerate(names)}


def x_column(names, wanted=None):
    if wanted:
        if wanted not in names:
            raise ValueError(f"no column {wanted!r} (columns: {', '.join(names)})")
        return wanted
    for candidate in ("time", "t"):
        if candidate in names:
            return candidate
    return names[0]


def draw(names, columns, xname, ynames, title=""):
    fig, axes = plt.subplots(len(ynames), 1, figsize=(8.0, 1.8 + 1.6 * len(ynames)), sharex=True,
                             squeeze=False)
    for ax, y in zip(axes[:, 0], ynames):
        ax.plot(columns[xname], columns[y], linewidth=1)
        ax.set_ylabel(y)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel(xname)
    axes[0, 0].set_title(title)
    fig.tight_layout()
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("history", help="history CSV file")
    p.add_argument("-o", "--output", help="PNG to write (default: the CSV's name with .png)")
    p.add_argument("--columns", help="comma-separated columns to plot (default: all but x)")
    p.add_argument("--x", help="the x column (default: time, t or the first column)")
    args = p.parse_args(argv)
    names, columns = read_history(args.history)
    xname = x_column(names, args.x)
    ynames = args.columns.split(",") if args.columns else [n for n in names if n != xname]
    missing = [y for y in ynames if y not in columns]
    if missing or not ynames:
        raise ValueError(f"columns {missing or '(none)'} not in {args.history} (columns: {', '.join(names)})")
    fig = draw(names, columns, xname, ynames, os.path.basename(args.history))
    out = args.output or os.path.splitext(args.history)[0] + ".png"
    fig.savefig(out)
    plt.close(fig)
    return out


if __name__ == "__main__":
    try:
        print(main())
    except (OSError, ValueError) as e:
        sys.exit(f"plot_history.py: {e}")
