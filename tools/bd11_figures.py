#!/usr/bin/python3
"""BD11-style figures of one run: Figs. 1-4 of Bougie & Duckert (2011) and the growth of the pattern.

    tools/bd11_figures.py RUN_DIR [-o OUT_DIR] [--cycle C] [--modes 4] [--zmax 50]
                          [--window-x 84] [--window-z 25]

Reads RUN_DIR/snapshots.txt and writes into OUT_DIR (default RUN_DIR/figures):
  fig1_side_views.png     nu in the x-z plane over two consecutive cycles, at ft = S, S + 0.25, ...
                          S + 1.75 or the nearest phases written (lab frame, plate as a thick line,
                          white = empty to black = 0.65, as BD11 Fig. 1); S = the last two whole cycles
  fig2_shock_profiles.png 10 nu and Ma against z at the pattern's peak and valley (largest and
                          smallest column mass) at ft = C and C + 0.1 where written, with the shock
                          height (tools/shock.py) marked (BD11 Fig. 2)
  fig3_nu_p.png           nu and p sigma^2/(M g) at ft = C - 0.2 ... C + 0.2 in BD11's window
                          0 <= x <= 84 sigma, 0 <= z <= 25 sigma, lab frame (BD11 Fig. 3)
  fig4_dpdx_ux.png        dp/dx sigma^3/(M g) and u_x/sqrt(g sigma) at the same times, blue < 0 <
                          red, colour scales centred at 0 (BD11 Fig. 4)
  mode_growth.png         |m_k|/H of the leading modes against the cycle ft, log scale, one line
                          per mode and phase (tools/pattern.py)
C is the latest whole cycle with snapshots near it (or --cycle). A figure whose phases were not
written is skipped with a message; the others are still made. Prints the files written.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import h5py  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pattern  # noqa: E402
import shock  # noqa: E402
import side_view  # noqa: E402

FIG1_STEP = 0.25                      # BD11 Fig. 1: ft = 0, 0.25, ..., 1.75
FIG2_OFFSETS = (0.0, 0.1)             # BD11 Fig. 2: ft = 1.0 and 1.1
FIG34_OFFSETS = (-0.2, -0.1, 0.0, 0.1, 0.2)  # BD11 Figs. 3-4: ft = 0.8 ... 1.2
MATCH = 0.02                          # cycles: how far a snapshot may be from an exact target phase
NU_COLOURS = dict(cmap="Greys", vmin=0.0, vmax=side_view.NU_RANGE[1])  # BD11: white empty, black 0.65
SIGNED_COLOURS = "RdBu_r"             # BD11 Fig. 4: blue negative, white zero, red positive


def run_entries(run_dir):
    """[{path, name, cycle, phase, plate_z}] of the snapshots of snapshots.txt, in cycle order."""
    entries = []
    for path in pattern.snapshot_paths([run_dir]):
        if not os.path.isfile(path):
            print(f"bd11_figures.py: skipping {path}: not written yet", file=sys.stderr)
            continue
        with h5py.File(path, "r") as f:
            entries.append({"path": path, "name": os.path.basename(path), "cycle": float(f.attrs["cycle"]),
                            "phase": float(f.attrs["phase"]), "plate_z": float(f.attrs.get("plate_z", 0.0))})
    if not entries:
        raise OSError(f"{run_dir}: no snapshots")
    return sorted(entries, key=lambda e: e["cycle"])


def nearest(entries, target, tolerance):
    """The entry whose cycle is nearest to target, if within tolerance, else None."""
    best = min(entries, key=lambda e: abs(e["cycle"] - target))
    return best if abs(best["cycle"] - target) <= tolerance else None


def centre_cycle(entries, offsets, wanted=None):
    """The whole cycle C (wanted, else the latest) that has the most of C + offsets written."""
    if wanted is not None:
        return wanted
    last = math.floor(entries[-1]["cycle"] + MATCH)
    candidates = range(last, math.floor(entries[0]["cycle"]) - 1, -1)
    return max(candidates, key=lambda c: sum(nearest(entries, c + o, MATCH) is not None for o in offsets))


def _lab_plane(path, field):
    data, attrs = side_view.read_snapshot(path, field)
    plane = data[:, side_view.middle_y_index(data.shape[1], attrs["dy"]), :]
    x = np.arange(plane.shape[1] + 1) * attrs["dx"]
    z = attrs.get("plate_z", 0.0) + np.arange(plane.shape[0] + 1) * attrs["dz"]
    return plane, x, z, attrs


def figure1(entries, start, zmax):
    """Side views of nu over cycles [start, start + 2), one panel per BD11 phase written."""
    chosen = []
    for j in range(int(round(2 / FIG1_STEP))):
        e = nearest(entries, start + j * FIG1_STEP, FIG1_STEP / 2)
        if e is not None and e not in chosen:
            chosen.append(e)
    if not chosen:
        return None
    plane, x, _, attrs = _lab_plane(chosen[0]["path"], "nu")
    width = x[-1]
    fig, axes = plt.subplots(len(chosen), 1, figsize=(9, 0.6 + len(chosen) * max(0.8, 8.0 * zmax / width)),
                             sharex=True, squeeze=False, layout="constrained")
    mesh = None
    for ax, e in zip(axes[:, 0], chosen):
        plane, x, z, attrs = _lab_plane(e["path"], "nu")
        mesh = ax.pcolormesh(x, z, plane, shading="flat", **NU_COLOURS)
        ax.plot([0, width], [e["plate_z"]] * 2, color="k", linewidth=3, solid_capstyle="butt")
        ax.set_xlim(0, width)
        ax.set_ylim(-0.5, zmax)
        ax.set_ylabel(f"ft = {e['cycle']:.2f}", rotation=0, ha="right", va="center", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0, 0].set_title(f"volume fraction nu at y = Ly/2, lab frame, z up to {zmax:g} sigma (BD11 Fig. 1)",
                         fontsize=9)
    axes[-1, 0].set_xlabel("x  [sigma]")
    fig.colorbar(mesh, ax=axes[:, 0].tolist(), label="nu", shrink=0.6, aspect=30)
    return fig


def figure2(entries, centre, zmax=30.0):
    """10 nu and Ma at the peak and the valley at ft = centre (+ 0.1), shock heights marked."""
    rows = [e for e in (nearest(entries, centre + o, MATCH) for o in FIG2_OFFSETS) if e is not None]
    if not rows:
        return None
    nu, attrs = side_view.read_snapshot(rows[0]["path"], "nu")
    m_x = pattern.mass_profile(pattern.column_mass(nu, attrs["dz"]))
    columns = [("peak", (int(np.argmax(m_x)) + 0.5) * attrs["dx"]),
               ("valley", (int(np.argmin(m_x)) + 0.5) * attrs["dx"])]
    fig, axes = plt.subplots(len(rows), 2, figsize=(9, 5.5 * len(rows)), squeeze=False, sharey=True)
    for r, e in enumerate(rows):
        for c, (what, x) in enumerate(columns):
            z, prof, a, (i, _) = shock.profiles(e["path"], x)
            result = shock.shock_height(z, prof["nu"], prof["Ma"])
            shock.draw_profile(axes[r, c], z, prof["nu"], prof["Ma"], result,
                               f"ft = {e['cycle']:.2f}, x = {(i + 0.5) * a['dx']:.1f} sigma ({what})")
            axes[r, c].set_ylim(-0.5, zmax)
    fig.suptitle("10 nu (solid) and Ma (dashed) above the plate (BD11 Fig. 2)", fontsize=10)
    fig.tight_layout()
    return fig


def _window(plane, x, z, wx, wz):
    """The cells with x < wx and lab-frame z < wz (edges), to set colour ranges from."""
    i = np.searchsorted(x, wx)
    k = np.searchsorted(z, wz)
    return plane[:max(k, 1), :max(i, 1)]


def figure_maps(entries, centre, fields, signed, wx, wz, title):
    """Rows ft = centre + FIG34_OFFSETS (those written), one column per field, BD11's window."""
    rows = [e for e in (nearest(entries, centre + o, MATCH) for o in FIG34_OFFSETS) if e is not None]
    if not rows:
        return None
    planes = {(r["name"], f): _lab_plane(r["path"], f) for r in rows for f in fields + ("nu",)}
    ranges = {}
    for f in fields:
        inside = []
        for r in rows:
            plane, x, z, _ = planes[(r["name"], f)]
            nu = _window(planes[(r["name"], "nu")][0], x, z, wx, wz)
            values = _window(plane, x, z, wx, wz)
            # colour limits from the layer, not from the floor-density gas above it
            inside.append(values[nu >= shock.LAYER_NU] if (nu >= shock.LAYER_NU).any() else values.ravel())
        values = np.concatenate(inside)
        values = values[np.isfinite(values)]
        top = float(np.max(np.abs(values))) if values.size else 1.0
        top = top if top > 0 else 1.0
        if f == "nu":
            ranges[f] = (NU_COLOURS["vmin"], NU_COLOURS["vmax"])
        else:
            ranges[f] = (-top, top) if f in signed else (0.0, top)
    row_height = max(1.2, 5.2 * wz / wx)
    fig, axes = plt.subplots(len(rows), len(fields), figsize=(5.2 * len(fields), 0.9 + len(rows) * row_height),
                             squeeze=False, sharex=True, sharey=True, layout="constrained")
    for c, f in enumerate(fields):
        cmap = SIGNED_COLOURS if f in signed else "Greys"
        mesh = None
        for r, e in enumerate(rows):
            ax = axes[r, c]
            plane, x, z, _ = planes[(e["name"], f)]
            mesh = ax.pcolormesh(x, z, plane, shading="flat", cmap=cmap, vmin=ranges[f][0], vmax=ranges[f][1])
            ax.plot([0, wx], [e["plate_z"]] * 2, color="k", linewidth=3, solid_capstyle="butt")
            ax.set_xlim(0, wx)
            ax.set_ylim(-0.5, wz)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
            if c == 0:
                ax.set_ylabel(f"ft = {e['cycle']:.2f}\nz [sigma]", fontsize=8)
        axes[-1, c].set_xlabel("x  [sigma]")
        axes[0, c].set_title(LABELS.get(f, f), fontsize=9)
        fig.colorbar(mesh, ax=axes[:, c].tolist(), shrink=0.7, aspect=30)
    fig.suptitle(title, fontsize=10)
    return fig


LABELS = {"nu": "volume fraction nu", "p": "p sigma^2/(M g)", "dpdx": "dp/dx sigma^3/(M g)",
          "ux": "u_x/sqrt(g sigma)  (relative to the plate)"}


def figure_mode_growth(entries, modes):
    """|m_k|/H against the cycle for the `modes` leading modes of the last snapshot."""
    records = [pattern.analyse_snapshot(e["path"], modes=max(16, modes)) for e in entries]
    lead = pattern.leading_modes(records, modes)
    phases = sorted({round(r["phase"] % 1.0, 2) % 1.0 for r in records})
    styles = ["-o", "--s", ":^", "-.v"]
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for n, k in enumerate(lead):
        for p, phase in enumerate(phases):
            same = [r for r in records if pattern.phase_matches(r["phase"], phase)]
            amp = np.array([r["amplitudes"][k - 1] for r in same])
            ax.semilogy([r["cycle"] for r in same], np.where(amp > 0, amp, np.nan), styles[p % len(styles)],
                        color=f"C{n}", markersize=3, linewidth=1,
                        label=f"k = {k} (lambda* = {records[-1]['Lx'] / (k * records[-1]['H']):.2f})"
                              + (f", phase {phase:.2f}" if len(phases) > 1 else ""))
    ax.set_xlabel("cycle ft")
    ax.set_ylabel("|m_k| / H  (column-mass mode amplitude)")
    ax.set_title(f"growth of the leading modes; last: {records[-1]['stripes']} stripes, "
                 f"lambda* = {records[-1]['lambda_star']:.2f}", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2 if len(phases) > 1 else 1)
    fig.tight_layout()
    return fig


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir")
    p.add_argument("-o", "--out-dir", help="folder for the PNGs (default RUN_DIR/figures)")
    p.add_argument("--cycle", type=int, default=None,
                   help="the whole cycle C of Figs. 2-4 (default: the latest with snapshots near it); "
                        "Fig. 1 starts at C - 1")
    p.add_argument("--modes", type=int, default=4, help="leading modes in mode_growth.png (default 4)")
    p.add_argument("--zmax", type=float, default=50.0, help="top of Fig. 1, lab frame, sigma (BD11: 50)")
    p.add_argument("--window-x", type=float, default=84.0, help="width of the Figs. 3-4 window, sigma (BD11: 84)")
    p.add_argument("--window-z", type=float, default=25.0, help="height of the Figs. 3-4 window, sigma (BD11: 25)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    entries = run_entries(args.run_dir)
    out_dir = args.out_dir or os.path.join(args.run_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    width = side_view.read_snapshot(entries[0]["path"], "nu")[1]
    wx = min(args.window_x, width["nx"] * width["dx"])
    centre = centre_cycle(entries, FIG34_OFFSETS + FIG2_OFFSETS, args.cycle)
    start = centre - 1 if args.cycle is not None else max(math.floor(entries[-1]["cycle"] + MATCH) - 2,
                                                          math.floor(entries[0]["cycle"]))
    figures = [
        ("fig1_side_views.png", lambda: figure1(entries, start, args.zmax)),
        ("fig2_shock_profiles.png", lambda: figure2(entries, centre)),
        ("fig3_nu_p.png", lambda: figure_maps(entries, centre, ("nu", "p"), (), wx, args.window_z,
                                              "volume fraction and pressure (BD11 Fig. 3)")),
        ("fig4_dpdx_ux.png", lambda: figure_maps(entries, centre, ("dpdx", "ux"), ("dpdx", "ux"), wx, args.window_z,
                                                 "horizontal pressure gradient and velocity (BD11 Fig. 4)")),
        ("mode_growth.png", lambda: figure_mode_growth(entries, args.modes)),
    ]
    written = []
    for name, make in figures:
        fig = make()
        if fig is None:
            print(f"bd11_figures.py: {name} skipped: none of its phases was written", file=sys.stderr)
            continue
        path = os.path.join(out_dir, name)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


if __name__ == "__main__":
    try:
        print("\n".join(main()))
    except (OSError, KeyError) as e:
        sys.exit(f"bd11_figures.py: {e}")
