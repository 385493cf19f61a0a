#!/usr/bin/python3
"""Side views of several snapshots of a run stacked as panels, like BD11's Fig. 1.

    tools/cycle_panels.py RUN_DIR [-o OUT.png] [--field nu] [--zmax 40] [--last 11]

Reads RUN_DIR/snapshots.txt (written by `granhydro run`), takes its last N snapshots (default
11: one cycle at output.snapshot_phase = 0.1, or half a cycle at 0.05) and draws each in the lab
frame (heights shifted by plate_z, the plate as a dark line), sharing one colour scale.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import side_view  # noqa: E402


def snapshot_list(run_dir):
    path = os.path.join(run_dir, "snapshots.txt")
    with open(path) as f:
        names = [line.split()[0] for line in f if line.strip()]
    if not names:
        raise OSError(f"{path} lists no snapshots")
    return [os.path.join(run_dir, n) for n in names]


def draw(paths, field="nu", zmax=None):
    data0, attrs0 = side_view.read_snapshot(paths[0], field)
    nz, ny, nx = data0.shape
    width = nx * attrs0["dx"]
    top = zmax if zmax is not None else nz * attrs0["dz"]
    panel_h = max(0.6, 9.0 * top / width)
    fig, axes = plt.subplots(len(paths), 1, figsize=(10, panel_h * len(paths) + 0.6), sharex=True, squeeze=False,
                             layout="constrained")
    vmin, vmax = side_view.NU_RANGE if field == "nu" else (None, None)
    mesh = None
    for ax, path in zip(axes[:, 0], paths):
        data, attrs = side_view.read_snapshot(path, field)
        plane = data[:, side_view.middle_y_index(ny, attrs["dy"]), :]
        zp = attrs.get("plate_z", 0.0)
        x = np.arange(nx + 1) * attrs["dx"]
        z = zp + np.arange(nz + 1) * attrs["dz"]
        mesh = ax.pcolormesh(x, z, plane, cmap="viridis", vmin=vmin, vmax=vmax, shading="flat")
        ax.plot([0, width], [zp, zp], color="0.1", linewidth=3, solid_capstyle="butt")
        ax.set_ylim(-0.5, top)
        ax.set_xlim(0, width)
        ax.set_ylabel(f"ft={attrs['cycle']:.2f}", rotation=0, ha="right", va="center", fontsize=8)
        ax.set_yticks([])
    axes[-1, 0].set_xlabel("x  [sigma]   (each panel: z from 0 to %.0f sigma, lab frame)" % top)
    fig.colorbar(mesh, ax=axes[:, 0].tolist(), label=field, shrink=0.6, aspect=30)
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir")
    p.add_argument("-o", "--output", help="PNG to write (default RUN_DIR/cycle_panels.png)")
    p.add_argument("--field", default="nu")
    p.add_argument("--zmax", type=float, default=None, help="top of each panel, sigma")
    p.add_argument("--last", type=int, default=11, help="how many of the last snapshots to draw")
    args = p.parse_args(argv)
    paths = snapshot_list(args.run_dir)[-args.last:]
    fig = draw(paths, args.field, args.zmax)
    out = args.output or os.path.join(args.run_dir, "cycle_panels.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


if __name__ == "__main__":
    try:
        print(main())
    except (OSError, KeyError) as e:
        sys.exit(f"cycle_panels.py: {e}")
