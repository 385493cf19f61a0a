"""The analytic snapshots of tests/io/write_sample_snapshot.cpp, restated for the Python checks.

Keep the constants and formulas in step with that file.
"""
import argparse
import math
import os
import shutil
import subprocess

import numpy as np

AMPLITUDE = 0.1  # plate amplitude A
FREQUENCY = 2.0  # plate frequency f

# name -> (nx, ny, nz, dx, dy, dz, time, step)
SERIES = {
    "snap_000000.h5": (7, 3, 5, 0.5, 0.75, 0.25, 0.0, 0),
    "snap_000001.h5": (7, 3, 5, 0.5, 0.75, 0.25, 0.3125, 100),
}
OTHERS = {
    "slab.h5": (16, 1, 12, 1.0, 1.0, 1.0, 0.125, 7),
    "column.h5": (1, 1, 40, 1.0, 1.0, 0.5, 0.2, 9),
}
FIELDS = ("nu", "T", "index")


def plate_attrs(t, step):
    w = 2 * math.pi * FREQUENCY
    cycle = FREQUENCY * t
    return {
        "time": t,
        "cycle": cycle,
        "phase": cycle - math.floor(cycle),
        "step": step,
        "plate_z": AMPLITUDE * (1 - math.cos(w * t)),
        "plate_v": AMPLITUDE * w * math.sin(w * t),
        "g_eff": 1 + AMPLITUDE * w * w * math.cos(w * t),
    }


def fields(nx, ny, nz, dx, dy, dz, t):
    """Arrays of shape (nz, ny, nx), indexed [k, j, i]."""
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    x, y, z = (i + 0.5) * dx, (j + 0.5) * dy, (k + 0.5) * dz
    lx, lz = nx * dx, nz * dz
    return {
        "nu": 0.3 + (0.2 * np.sin(2 * np.pi * x / lx) + 0.05) * np.cos(np.pi * z / lz) + 0.1 * t,
        "T": 1 + x + 10 * y + 100 * z + t,
        "index": (i + 100 * j + 10000 * k).astype(np.float64),
    }


def driver_args():
    p = argparse.ArgumentParser()
    p.add_argument("--writer", required=True, help="the write_sample_snapshot executable")
    p.add_argument("--outdir", required=True, help="a scratch directory (recreated)")
    p.add_argument("--tools", required=True, help="the repository's tools/ directory")
    return p.parse_args()


def run_writer(writer, outdir):
    """Recreate outdir and fill it with the sample snapshots."""
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    subprocess.run([writer, outdir], check=True)
