"""tools/plot_history.py on a small synthetic history CSV: a PNG appears and reads back."""
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sample_fields as sf  # noqa: E402


def main():
    args = sf.driver_args()  # the writer is not needed here; the common options keep CMake simple
    shutil.rmtree(args.outdir, ignore_errors=True)
    os.makedirs(args.outdir)
    csv_path = os.path.join(args.outdir, "history.csv")
    with open(csv_path, "w") as f:
        f.write("# granhydro history\nstep,time,mass,kinetic_energy,plate_z\n")
        for n in range(50):
            t = 0.02 * n
            f.write(f"{n},{t},{1.0 - 1e-9 * n},{math.exp(-t)},{0.1 * (1 - math.cos(4 * math.pi * t))}\n")
    out = os.path.join(args.outdir, "history.png")
    r = subprocess.run([sys.executable, os.path.join(args.tools, "plot_history.py"), csv_path, "-o", out],
                       capture_output=True, text=True)
    errors = []
    if r.returncode != 0:
        errors.append(f"plot_history.py failed: {r.stderr}")
    elif not os.path.isfile(out) or os.path.getsize(out) == 0:
        errors.append(f"{out} missing or empty")
    else:
        img = mpimg.imread(out)
        if img.shape[1] != 800:  # 8 inches at 100 dpi
            errors.append(f"{out} is {img.shape[1]} pixels wide, expected 800")
    r = subprocess.run([sys.executable, os.path.join(args.tools, "plot_history.py"), csv_path,
                        "--columns", "nope"], capture_output=True, text=True)
    if r.returncode == 0:
        errors.append("an unknown column must fail")
    for e in errors:
        print("FAIL:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
