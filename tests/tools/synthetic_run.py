"""Synthetic snapshots and run folders for the tests of the analysis tools (tools/pattern.py,
shock.py, bd11_figures.py), written with h5py in the layout of docs/output.md, so the tests need
neither the solver nor its C++ writer.

The layer: column mass m(x) = H (1 + a s(x) cos(2 pi n x/Lx)), s = (-1)^floor(ft) so that peaks
become valleys every cycle (subharmonic); nu uniform in z over a layer of thickness `thick`
starting at z = 0 (so sum_k n dz = m exactly), then the floor value above.
"""
import math
import os

import h5py
import numpy as np

FIELDS = ("nu", "ux", "uy", "uz", "T", "p", "Ma", "dpdx", "dpdz")
NU_FLOOR = 1e-6


def plate(ft, f_star=0.25, gamma=2.2, depth=5.4):
    """plate_z, plate_v, g_eff at cycle ft for the drive of BD11 (units sigma = M = g = 1)."""
    f = f_star / math.sqrt(depth)
    w = 2 * math.pi * f
    amp = gamma / w ** 2
    return amp * (1 - math.cos(w * ft / f)), amp * w * math.sin(w * ft / f), 1 + gamma * math.cos(w * ft / f), f


def layer_fields(m, nz, dz, thick=6.0):
    """Fields of shape (nz, ny, nx) for a column mass m of shape (ny, nx): nu carries m exactly."""
    ny, nx = m.shape
    z = (np.arange(nz) + 0.5) * dz
    inside = (z < thick)[:, None, None]
    cells = int(np.count_nonzero(z < thick))
    nu = np.where(inside, (math.pi / 6) * m[None, :, :] / (cells * dz), NU_FLOOR)
    # a subsonic dense layer under supersonic gas, a pressure that falls with height, a horizontal
    # flow of both signs: enough structure for every panel to have something to draw
    x = np.arange(nx) + 0.5
    ux = np.broadcast_to(0.3 * np.sin(2 * math.pi * 3 * x / nx), (nz, ny, nx)).copy()
    Ma = np.where(inside, 0.3, 3.0) * np.ones((nz, ny, nx))
    p = nu * (1.0 + 0.1 * z[:, None, None])
    dpdx = np.gradient(p, axis=2)
    dpdz = np.gradient(p, dz, axis=0)
    zeros = np.zeros((nz, ny, nx))
    return {"nu": nu, "ux": ux, "uy": zeros, "uz": zeros, "T": 0.1 + zeros, "p": p, "Ma": Ma,
            "dpdx": dpdx, "dpdz": dpdz}


def write_snapshot(path, fields, ft, dx=1.0, dy=1.0, dz=1.0, step=0):
    nz, ny, nx = fields["nu"].shape
    zp, vp, g, f = plate(ft)
    with h5py.File(path, "w") as h:
        for name, values in fields.items():
            h.create_dataset("fields/" + name, data=np.asarray(values, dtype=np.float64))
        attrs = {"time": ft / f, "cycle": ft, "phase": ft - math.floor(ft), "step": step, "plate_z": zp,
                 "plate_v": vp, "g_eff": g, "dx": dx, "dy": dy, "dz": dz}
        for k, v in attrs.items():
            h.attrs[k] = v
        for k, v in (("nx", nx), ("ny", ny), ("nz", nz)):
            h.attrs[k] = np.int32(v)
        h.attrs["config"] = "# synthetic\n"
        h.attrs["version"] = "synthetic"
        h.attrs["format"] = "granhydro-snapshot"
        h.attrs["format_version"] = 1


def stripes_mass(nx, count, amplitude, ft=0.0, depth=5.4, noise=0.0, rng=None, ny=1, offset=0.0):
    """m(x) of shape (ny, nx) with `count` subharmonic stripes; white noise of sd `noise` x H."""
    x = np.arange(nx) + 0.5
    sign = -1.0 if math.floor(ft + 1e-9) % 2 else 1.0
    m = depth * (1 + sign * amplitude * np.cos(2 * math.pi * count * (x - offset) / nx))
    m = np.broadcast_to(m, (ny, nx)).copy()
    if noise:
        m += depth * noise * rng.standard_normal(m.shape)
    return m


def write_run(folder, cycles, nx=48, nz=30, count=3, amplitude=0.3, seed=5):
    """A run folder: one snapshot per entry of `cycles` and snapshots.txt. Returns the paths."""
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(seed)
    lines, paths = [], []
    for n, ft in enumerate(cycles):
        m = stripes_mass(nx, count, amplitude * (1 + 0.2 * ft), ft, noise=0.01, rng=rng)
        name = f"snap_{n:06d}.h5"
        path = os.path.join(folder, name)
        write_snapshot(path, layer_fields(m, nz, 1.0), ft, step=100 * n)
        lines.append(f"{name} {ft / plate(ft)[3]:.17g}\n")
        paths.append(path)
    with open(os.path.join(folder, "snapshots.txt"), "w") as f:
        f.writelines(lines)
    return paths
