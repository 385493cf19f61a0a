#!/usr/bin/python3
"""Vertical profiles of nu and Ma through a shaken layer, and the height of its shock (BD11 §III.B, Fig. 2).

    tools/shock.py SNAPSHOT.h5 [--x X|peak|valley] [--y Y] [-o OUT.png] [--zmax 30]

Takes the column of cells nearest (x, y) (default: x at the pattern's peak, the largest column
mass; y the middle of the box), prints the shock height by its two signatures, the Ma = 1
crossing and the kink in nu, and with -o draws 10 nu (solid) and Ma (dashed) against the height
above the plate, as BD11's Fig. 2 does. Heights are in the container frame: z = 0 is the plate.

Shock height (docs/analysis.md, "Shock height"):
  * the compressed layer is the run of subsonic cells (Ma < 1) that holds the densest cell, or,
    when the densest cell is still supersonic (the layer is landing), the run of subsonic cells
    below it nearest to it: the grains already brought to rest on the plate;
  * z_mach, the shock height, is the top of that run: the z where Ma, linearly interpolated
    between cell centres, rises through 1;
  * z_kink is the largest |d2 nu/dz2| within KINK_WINDOW cells of z_mach, refined to a fraction
    of a cell by the centroid of |d2 nu/dz2| over that cell and its same-signed neighbours.
z_mach is the one used for figures and tables: a level crossing is sub-cell accurate and robust,
while a second difference multiplies cell-scale noise by 1/dz^2. z_kink is returned as BD11's
second signature ("a discontinuity in the derivative of nu ... at the same height"): the two
agreeing within a cell or two says the crossing is a shock, not a subsonic-supersonic transition
in the dilute gas. Importable: profiles(), shock_height(), draw_profile(), main(argv).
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
import side_view  # noqa: E402

KINK_WINDOW = 3  # cells either side of the Ma = 1 crossing searched for the kink in nu
# The Ma axis of a drawing spans the Mach numbers of the layer, cells with nu above this: the
# floor-density gas far above it moves at thousands of (its own, tiny) sound speeds.
LAYER_NU = 1e-3


def nearest_index(position, spacing, count):
    """Index of the cell whose centre (i + 1/2) spacing is nearest to position (clamped to the box)."""
    return int(min(max(math.floor(position / spacing), 0), count - 1))


def profiles(path, x=None, y=None, fields=("nu", "Ma")):
    """(z, {field: profile}, attrs, (i, j)) for the column nearest (x, y) in a snapshot.

    z are the cell centres above the plate (container frame). x None: the pattern's peak (the
    column of largest column mass, averaged over y); y None: the middle of the box in y."""
    data = {}
    attrs = None
    for name in fields:
        data[name], attrs = side_view.read_snapshot(path, name)
    nz, ny, nx = data[fields[0]].shape
    if x is None:
        nu = data["nu"] if "nu" in data else side_view.read_snapshot(path, "nu")[0]
        i = int(np.argmax(pattern.mass_profile(pattern.column_mass(nu, attrs["dz"]))))
    else:
        i = nearest_index(x, attrs["dx"], nx)
    j = side_view.middle_y_index(ny, attrs["dy"]) if y is None else nearest_index(y, attrs["dy"], ny)
    z = (np.arange(nz) + 0.5) * attrs["dz"]
    return z, {name: values[:, j, i] for name, values in data.items()}, attrs, (i, j)


def compressed_layer(nu, Ma):
    """(bottom, top) cell indices of the compressed layer (docs above), or None if there is none."""
    k_dense = int(np.argmax(nu))
    subsonic = np.asarray(Ma) < 1.0
    if subsonic[k_dense]:
        top = k_dense
    else:
        below = np.flatnonzero(subsonic[:k_dense])
        if below.size == 0:
            return None  # nothing is at rest on the plate yet: no shock
        top = int(below[-1])
    while top + 1 < len(nu) and subsonic[top + 1]:
        top += 1
    bottom = top
    while bottom > 0 and subsonic[bottom - 1]:
        bottom -= 1
    return bottom, top


def kink_height(z, nu, lo, hi):
    """Height of the largest |d2 nu/dz2| among the cells lo..hi (interior cells only), or NaN."""
    nu = np.asarray(nu, dtype=np.float64)
    lo, hi = max(lo, 1), min(hi, len(nu) - 2)
    if hi < lo:
        return math.nan
    d2 = np.zeros_like(nu)
    d2[1:-1] = nu[2:] - 2 * nu[1:-1] + nu[:-2]
    k = lo + int(np.argmax(np.abs(d2[lo:hi + 1])))
    # A slope change between two centres shows in both their second differences, in proportion
    # to its distance from each: the centroid of |d2| recovers where it is.
    cells = [c for c in (k - 1, k, k + 1) if 1 <= c <= len(nu) - 2 and d2[c] * d2[k] > 0]
    weights = np.abs(d2[cells])
    return float(np.dot(weights, np.asarray(z)[cells]) / weights.sum())


def shock_height(z, nu, Ma, window=KINK_WINDOW):
    """The shock above the compressed layer of one column (definitions in the module docstring).

    Returns a dict: z_mach (the shock height; NaN if no shock), z_kink (NaN if no shock),
    k_dense and z_dense (the densest cell), nu_max, layer ((bottom, top) cell indices of the
    compressed layer, or None), landing (True when the densest cell is still supersonic)."""
    z = np.asarray(z, dtype=np.float64)
    nu = np.asarray(nu, dtype=np.float64)
    Ma = np.asarray(Ma, dtype=np.float64)
    k_dense = int(np.argmax(nu))
    result = {"z_mach": math.nan, "z_kink": math.nan, "k_dense": k_dense, "z_dense": float(z[k_dense]),
              "nu_max": float(nu[k_dense]), "layer": compressed_layer(nu, Ma), "landing": bool(Ma[k_dense] >= 1.0)}
    if result["layer"] is None or result["layer"][1] + 1 >= len(z):
        return result
    k = result["layer"][1]  # last subsonic cell; k + 1 is supersonic
    result["z_mach"] = float(z[k] + (1.0 - Ma[k]) * (z[k + 1] - z[k]) / (Ma[k + 1] - Ma[k]))
    cell = int(round((result["z_mach"] - z[0]) / (z[1] - z[0])))
    result["z_kink"] = kink_height(z, nu, cell - window, cell + window)
    return result


def draw_profile(ax, z, nu, Ma, result=None, title=""):
    """BD11 Fig. 2 in one panel: 10 nu solid, Ma dashed, height vertical, the plate as a thick
    line at z = 0, and the shock heights as horizontal lines (Ma = 1 crossing solid red, kink dotted)."""
    ax.plot(10 * np.asarray(nu), z, color="k", linestyle="-", label="10 nu")
    ax.plot(Ma, z, color="k", linestyle="--", label="Ma")
    ax.axvline(1.0, color="0.6", linewidth=0.8)
    ax.axhline(0.0, color="k", linewidth=4)
    if result is not None and not math.isnan(result["z_mach"]):
        ax.axhline(result["z_mach"], color="tab:red", linewidth=1,
                   label=f"Ma = 1 at z = {result['z_mach']:.2f}")
        if not math.isnan(result["z_kink"]):
            ax.axhline(result["z_kink"], color="tab:blue", linewidth=1, linestyle=":",
                       label=f"nu kink at z = {result['z_kink']:.2f}")
    layer = np.asarray(Ma)[np.asarray(nu) >= LAYER_NU]
    ax.set_xlim(0.0, 1.1 * max(10 * float(np.max(nu)), float(layer.max()) if layer.size else 0.0, 2.0))
    ax.set_ylabel("z above the plate  [sigma]")
    ax.set_xlabel("10 nu,  Ma")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(True, alpha=0.3)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("snapshot")
    p.add_argument("--x", default="peak", help="x of the column, sigma, or 'peak' / 'valley' of the column mass")
    p.add_argument("--y", type=float, default=None, help="y of the column, sigma (default: the middle)")
    p.add_argument("-o", "--output", help="draw the profiles into this PNG")
    p.add_argument("--zmax", type=float, default=30.0, help="top of the drawing, sigma (default 30)")
    return p.parse_args(argv)


def column_x(path, where):
    """x for --x: a number, or the peak / valley (largest / smallest column mass)."""
    if where not in ("peak", "valley"):
        return float(where)
    nu, attrs = side_view.read_snapshot(path, "nu")
    m_x = pattern.mass_profile(pattern.column_mass(nu, attrs["dz"]))
    i = int(np.argmax(m_x) if where == "peak" else np.argmin(m_x))
    return (i + 0.5) * attrs["dx"]


def main(argv=None):
    args = parse_args(argv)
    x = column_x(args.snapshot, args.x)
    z, prof, attrs, (i, j) = profiles(args.snapshot, x, args.y)
    result = shock_height(z, prof["nu"], prof["Ma"])
    where = f"x = {(i + 0.5) * attrs['dx']:.1f}, y = {(j + 0.5) * attrs['dy']:.1f}"
    print(f"{os.path.basename(args.snapshot)}  ft = {attrs.get('cycle', math.nan):.3f}  column {where}")
    print(f"densest cell z = {result['z_dense']:.2f} (nu = {result['nu_max']:.3f}, "
          f"{'supersonic: landing' if result['landing'] else 'subsonic'}); compressed layer cells {result['layer']}")
    print(f"shock height: Ma = 1 crossing z = {result['z_mach']:.3f}, nu kink z = {result['z_kink']:.3f}")
    if args.output:
        fig, ax = plt.subplots(figsize=(4.5, 6.0))
        draw_profile(ax, z, prof["nu"], prof["Ma"], result, f"ft = {attrs.get('cycle', math.nan):.2f}, {where}")
        ax.set_ylim(-0.5, args.zmax)
        fig.tight_layout()
        fig.savefig(args.output, dpi=100)
        plt.close(fig)
    return result


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"shock.py: {e}")
