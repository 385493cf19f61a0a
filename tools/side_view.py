#!/usr/bin/python3
"""Side view of one granhydro snapshot in the lab frame.

    tools/side_view.py SNAPSHOT.h5 [-o OUT.png] [--field nu] [--zmax 50]

Draws the field (default nu, the volume fraction) in the x-z plane at the y index closest to
Ly/2. The solver works in the container frame, which moves with the plate; here every height is
shifted up by the snapshot's plate_z so that successive frames show the bed bouncing, and the
plate is drawn as a thick dark line at z = plate_z. A 1D column (nx = 1) is drawn as the profile
field(z) instead. Importable: read_snapshot(), draw(), main(argv).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import h5py  # noqa: E402

NU_RANGE = (0.0, 0.65)  # dilute to random close packing
FIGSIZE = (8.0, 6.0)    # inches; with the default dpi = 100 the PNG is 800 x 600 pixels


def read_snapshot(path, field="nu"):
    """Returns (data with shape (nz, ny, nx), dict of the root attributes as Python values)."""
    with h5py.File(path, "r") as f:
        key = "fields/" + field
        if key not in f:
            names = sorted(f["fields"].keys()) if "fields" in f else []
            raise KeyError(f"{path} has no field {field!r} (fields: {', '.join(names)})")
        data = np.asarray(f[key][...], dtype=np.float64)
        attrs = {}
        for k, v in f.attrs.items():
            attrs[k] = v.decode() if isinstance(v, bytes) else (v.item() if hasattr(v, "item") else v)
    return data, attrs


def middle_y_index(ny, dy):
    """Index of the cell centre (j + 1/2) dy closest to Ly/2 (the lower one on a tie)."""
    centres = (np.arange(ny) + 0.5) * dy
    return int(np.argmin(np.abs(centres - 0.5 * ny * dy)))


def colour_range(field, values):
    if field == "nu":
        return NU_RANGE
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return (0.0, 1.0)
    lo, hi = float(finite.min()), float(finite.max())
    return (lo, hi) if hi > lo else (lo - 0.5, lo + 0.5)


def title_of(attrs, field):
    return (f"{field}   t = {attrs.get('time', float('nan')):.4g}   "
            f"cycle = {attrs.get('cycle', float('nan')):.3f}   "
            f"phase ft = {attrs.get('phase', float('nan')):.3f}")


def _z_limits(plate_z, top, zmax):
    upper = top if zmax is None else zmax
    lower = min(0.0, plate_z) - 0.03 * max(upper, 1e-12)  # room to see the plate line
    return lower, upper


def draw_plane(ax, fig, data2d, attrs, field, zmax):
    """data2d has shape (nz, nx); pcolormesh over cell edges, heights in the lab frame."""
    nz, nx = data2d.shape
    dx, dz, plate_z = attrs["dx"], attrs["dz"], attrs.get("plate_z", 0.0)
    x_edges = np.arange(nx + 1) * dx
    z_edges = plate_z + np.arange(nz + 1) * dz
    vmin, vmax = colour_range(field, data2d)
    mesh = ax.pcolormesh(x_edges, z_edges, data2d, cmap="viridis", vmin=vmin, vmax=vmax, shading="flat")
    fig.colorbar(mesh, ax=ax, label=field)
    ax.plot([0, nx * dx], [plate_z, plate_z], color="0.1", linewidth=4, solid_capstyle="butt")
    ax.set_xlim(0, nx * dx)
    ax.set_ylim(*_z_limits(plate_z, z_edges[-1], zmax))
    ax.set_aspect("equal")
    ax.set_xlabel("x  [sigma]")
    ax.set_ylabel("z (lab frame)  [sigma]")


def draw_column(ax, profile, attrs, field, zmax):
    """A 1D column: the profile field(z) with z vertical, as in the 2D view."""
    nz = profile.size
    dz, plate_z = attrs["dz"], attrs.get("plate_z", 0.0)
    z = plate_z + (np.arange(nz) + 0.5) * dz
    ax.plot(profile, z, color="tab:blue")
    lo, hi = colour_range(field, profile)
    ax.axhline(plate_z, color="0.1", linewidth=4)
    ax.set_xlim(lo, hi)
    ax.set_ylim(*_z_limits(plate_z, plate_z + nz * dz, zmax))
    ax.set_xlabel(field)
    ax.set_ylabel("z (lab frame)  [sigma]")
    ax.grid(True, alpha=0.3)


def draw(data, attrs, field="nu", zmax=None, dpi=100):
    """Returns a matplotlib Figure of the side view of data (shape (nz, ny, nx))."""
    nz, ny, nx = data.shape
    fig, ax = plt.subplots(figsize=FIGSIZE, dpi=dpi)
    if nx == 1:
        draw_column(ax, data[:, middle_y_index(ny, attrs["dy"]), 0], attrs, field, zmax)
    else:
        draw_plane(ax, fig, data[:, middle_y_index(ny, attrs["dy"]), :], attrs, field, zmax)
    ax.set_title(title_of(attrs, field))
    return fig


def default_output(snapshot):
    return os.path.splitext(snapshot)[0] + ".png"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("snapshot", help="a granhydro snapshot (.h5)")
    p.add_argument("-o", "--output", help="PNG to write (default: the snapshot's name with .png)")
    p.add_argument("--field", default="nu", help="dataset under /fields (default nu)")
    p.add_argument("--zmax", type=float, default=None,
                   help="top of the view in the lab frame, sigma (default: the top of the domain)")
    p.add_argument("--dpi", type=int, default=100, help="resolution; the PNG is 8 x 6 inches")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    data, attrs = read_snapshot(args.snapshot, args.field)
    fig = draw(data, attrs, args.field, args.zmax, args.dpi)
    out = args.output or default_output(args.snapshot)
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)
    return out


if __name__ == "__main__":
    try:
        print(main())
    except (OSError, KeyError) as e:
        sys.exit(f"side_view.py: {e}")
