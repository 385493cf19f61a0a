"""Checks the snapshots and XDMF series written by write_sample_snapshot against the analytic
formulas (sample_fields.py) and against each other: every DataItem names an existing float64
dataset of exactly its Dimensions, the topology counts nodes (cells + 1), times match.
Exits non-zero on any mismatch."""
import os
import shutil
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sample_fields as sf  # noqa: E402


def check_snapshot(path, spec, errors):
    nx, ny, nz, dx, dy, dz, t, step = spec
    with h5py.File(path, "r") as f:
        want = dict(sf.plate_attrs(t, step), dx=dx, dy=dy, dz=dz, nx=nx, ny=ny, nz=nz)
        for key, value in want.items():
            if key not in f.attrs:
                errors.append(f"{path}: attribute {key} missing")
            elif not np.isclose(f.attrs[key], value, rtol=0, atol=1e-12):
                errors.append(f"{path}: attribute {key} = {f.attrs[key]!r}, expected {value!r}")
        if f.attrs.get("step", None) is not None and f.attrs["step"].dtype != np.int64:
            errors.append(f"{path}: step has dtype {f.attrs['step'].dtype}, expected int64")
        for key in ("config", "version"):
            v = f.attrs.get(key)
            if not isinstance(v, (str, bytes)) or len(v) == 0:
                errors.append(f"{path}: attribute {key} is {v!r}, expected a non-empty string")
        if f"step = {step}" not in str(f.attrs.get("config", "")):
            errors.append(f"{path}: config does not contain 'step = {step}'")
        expect = sf.fields(nx, ny, nz, dx, dy, dz, t)
        for name in sf.FIELDS:
            key = f"fields/{name}"
            if key not in f:
                errors.append(f"{path}: dataset /{key} missing")
                continue
            d = f[key]
            if d.shape != (nz, ny, nx) or d.dtype != np.float64:
                errors.append(f"{path}: /{key} is {d.dtype}{d.shape}, expected float64{(nz, ny, nx)}")
                continue
            tol = 0 if name == "index" else 1e-12
            if not np.allclose(d[...], expect[name], rtol=0, atol=tol):
                errors.append(f"{path}: /{key} differs from the analytic field "
                              f"(max error {np.max(np.abs(d[...] - expect[name]))})")


def ints(text):
    return [int(v) for v in text.split()]


def check_grid(grid, xmf_dir, errors):
    """One uniform grid of the temporal collection; returns its time."""
    time = grid.find("Time")
    topo = grid.find("Topology")
    geom = grid.find("Geometry")
    if time is None or topo is None or geom is None:
        errors.append(f"grid {grid.get('Name')}: Time, Topology or Geometry missing")
        return None
    if topo.get("TopologyType") != "3DCoRectMesh":
        errors.append(f"topology type {topo.get('TopologyType')}")
    if geom.get("GeometryType") != "ORIGIN_DXDYDZ":
        errors.append(f"geometry type {geom.get('GeometryType')}")
    nodes = ints(topo.get("Dimensions", ""))
    attrs = grid.findall("Attribute")
    if not attrs:
        errors.append(f"grid {grid.get('Name')} has no Attribute")
    for attr in attrs:
        item = attr.find("DataItem")
        if attr.get("Center") != "Cell" or attr.get("AttributeType") != "Scalar" or item is None:
            errors.append(f"attribute {attr.get('Name')}: not a cell-centred scalar with a DataItem")
            continue
        if (item.get("Format"), item.get("NumberType"), item.get("Precision")) != ("HDF", "Float", "8"):
            errors.append(f"attribute {attr.get('Name')}: DataItem is not HDF Float 8")
        file_name, _, dset = item.text.strip().rpartition(":")
        h5_path = os.path.join(xmf_dir, file_name)
        if not os.path.isfile(h5_path):
            errors.append(f"{item.text}: file {h5_path} does not exist")
            continue
        with h5py.File(h5_path, "r") as f:
            if dset not in f:
                errors.append(f"{item.text}: dataset {dset} not in {h5_path}")
                continue
            shape = list(f[dset].shape)
            if f[dset].dtype != np.float64:
                errors.append(f"{item.text}: dtype {f[dset].dtype}")
            if ints(item.get("Dimensions", "")) != shape:
                errors.append(f"{item.text}: Dimensions {item.get('Dimensions')} != dataset shape {shape}")
            if nodes != [n + 1 for n in shape]:
                errors.append(f"{item.text}: Topology Dimensions {nodes} != dataset shape + 1 {shape}")
            spacing = [float(v) for v in geom.findall("DataItem")[1].text.split()]
            want = [f.attrs["dz"], f.attrs["dy"], f.attrs["dx"]]
            if spacing != want:
                errors.append(f"{item.text}: spacing {spacing} != (dz, dy, dx) {want}")
            origin = [float(v) for v in geom.findall("DataItem")[0].text.split()]
            if origin != [0.0, 0.0, 0.0]:
                errors.append(f"origin {origin}")
            if float(time.get("Value")) != f.attrs["time"]:
                errors.append(f"{item.text}: Time {time.get('Value')} != attribute time {f.attrs['time']}")
    return float(time.get("Value"))


def check_series(xmf_path, expected_times):
    errors = []
    root = ET.parse(xmf_path).getroot()
    if root.tag != "Xdmf" or root.get("Version") != "3.0":
        errors.append(f"root element {root.tag} version {root.get('Version')}")
    coll = root.find("Domain/Grid")
    if coll is None or coll.get("GridType") != "Collection" or coll.get("CollectionType") != "Temporal":
        return errors + ["no temporal collection under Domain"]
    grids = coll.findall("Grid")
    times = [check_grid(g, os.path.dirname(xmf_path), errors) for g in grids]
    if times != expected_times:
        errors.append(f"times {times} != {expected_times}")
    return errors


def main():
    args = sf.driver_args()
    sf.run_writer(args.writer, args.outdir)
    errors = []
    for name, spec in {**sf.SERIES, **sf.OTHERS}.items():
        check_snapshot(os.path.join(args.outdir, name), spec, errors)
    xmf = os.path.join(args.outdir, "series.xmf")
    errors += check_series(xmf, [spec[6] for spec in sf.SERIES.values()])

    # The checker must itself catch a transposed DataItem; otherwise a pass means nothing.
    bad = os.path.join(args.outdir, "bad_series.xmf")
    shutil.copy(xmf, bad)
    with open(bad) as f:
        text = f.read()
    with open(bad, "w") as f:
        f.write(text.replace('Dimensions="5 3 7"', 'Dimensions="7 3 5"', 1))
    if not check_series(bad, [spec[6] for spec in sf.SERIES.values()]):
        errors.append("self-check: a transposed DataItem was not detected")

    for e in errors:
        print("FAIL:", e)
    print(f"{len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
