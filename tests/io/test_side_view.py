"""tools/side_view.py (and tools/cycle_panels.py) on the sample snapshots: a 3D box, a quasi-2D slab (ny = 1) and a 1D column
(nx = 1), through the import API and once through the command line (default output name).
Each PNG must exist, be non-empty and read back with the expected pixel size."""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sample_fields as sf  # noqa: E402


def check_png(path, width, height, errors):
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        errors.append(f"{path}: missing or empty")
        return
    img = mpimg.imread(path)
    if img.shape[0] != height or img.shape[1] != width:
        errors.append(f"{path}: {img.shape[1]} x {img.shape[0]} pixels, expected {width} x {height}")


def main():
    args = sf.driver_args()
    sf.run_writer(args.writer, args.outdir)
    sys.path.insert(0, args.tools)
    import side_view  # noqa: E402

    errors = []
    d = args.outdir
    cases = [("snap_000001.h5", ["--field", "nu"]), ("slab.h5", ["--zmax", "20"]),
             ("column.h5", []), ("snap_000000.h5", ["--field", "T", "--dpi", "50"])]
    for name, extra in cases:
        out = os.path.join(d, name.replace(".h5", "_view.png"))
        try:
            side_view.main([os.path.join(d, name), "-o", out] + extra)
        except Exception as e:  # report every case, not just the first failure
            errors.append(f"{name} {extra}: {type(e).__name__}: {e}")
            continue
        scale = 0.5 if "--dpi" in extra else 1.0
        check_png(out, int(800 * scale), int(600 * scale), errors)

    snap = os.path.join(d, "slab.h5")
    r = subprocess.run([sys.executable, os.path.join(args.tools, "side_view.py"), snap],
                       capture_output=True, text=True)
    if r.returncode != 0:
        errors.append(f"command line failed: {r.stderr}")
    check_png(os.path.join(d, "slab.png"), 800, 600, errors)

    r = subprocess.run([sys.executable, os.path.join(args.tools, "side_view.py"), snap, "--field", "nope"],
                       capture_output=True, text=True)
    if r.returncode == 0 or "nope" not in r.stderr:
        errors.append(f"an unknown field must fail with a message, got rc {r.returncode}: {r.stderr}")

    # tools/cycle_panels.py: panels of the series listed in snapshots.txt (as `granhydro run` writes it)
    with open(os.path.join(d, "snapshots.txt"), "w") as f:
        f.write("snap_000000.h5 0.0\nsnap_000001.h5 0.5\n")
    import cycle_panels  # noqa: E402
    out = cycle_panels.main([d, "--zmax", "4"])
    if out != os.path.join(d, "cycle_panels.png") or not os.path.isfile(out) or os.path.getsize(out) == 0:
        errors.append(f"cycle_panels.py wrote no picture ({out})")
    else:
        img = mpimg.imread(out)
        if img.shape[1] != 1000 or img.shape[0] < 100:
            errors.append(f"cycle_panels.png is {img.shape[1]} x {img.shape[0]} pixels, expected 1000 wide")
    os.remove(os.path.join(d, "snapshots.txt"))
    try:
        cycle_panels.main([d])
        errors.append("cycle_panels.py without snapshots.txt must fail")
    except OSError:
        pass

    assert side_view.middle_y_index(3, 0.75) == 1 and side_view.middle_y_index(1, 1.0) == 0
    for e in errors:
        print("FAIL:", e)
    print(f"{len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
