"""tools/bench_table.py on small Google Benchmark JSON samples: the tables the GPU check writes.

    test_bench_table.py TOOLS_DIR OUT_DIR
"""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
tools, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
tool = os.path.join(tools, "bench_table.py")
kernels, step, run_log = (os.path.join(here, f) for f in ("sample_kernels.json", "sample_step.json", "sample_run.log"))
out = os.path.join(outdir, "table.md")

errors = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        errors.append(what)


r = subprocess.run([sys.executable, tool, kernels, step, "--device", "Sample GPU", "--run-log", run_log, "-o", out],
                   capture_output=True, text=True)
check(r.returncode == 0, f"exit 0 on the samples (got {r.returncode}: {r.stderr.strip()})")
text = open(out).read() if os.path.exists(out) else ""
lines = text.splitlines()


def row(*starts):
    """The table line whose cells begin with the given texts."""
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= len(starts) and all(c.startswith(s) for c, s in zip(cells, starts)):
            return cells
    return None


check(lines[:1] == ["# granhydro benchmark tables: Sample GPU"], "title names the device")
check("granhydro_exec_space: Cuda" in text, "context of the step benchmark (exec space) is printed")
r336 = row("336 × 20 × 320")
check(r336 == ["336 × 20 × 320", "2.15e6", "40", "1.79 ms", "**1.20e9**", "1.00e9", "**yes**"],
      f"BD11 grid: cell-updates/s against the 1e9 target, met (got {r336})")
r256 = row("256 × 256 × 256")
check(r256 is not None and r256[4] == "**1.00e9**" and r256[5] == "1.50e9" and r256[6] == "no",
      f"256^3: below the 1.5e9 target (got {r256})")
check("Copy bandwidth (BM_Copy): **2.00e3 GB/s**" in text, "copy bandwidth in GB/s")
check(row("`Copy/24`", "bench_kernels state")[-1] == "1.00", "the copy is 1.00 of itself")
prim = row("`Primitives`", "bench_kernels state")
check(prim == ["`Primitives`", "bench_kernels state", "2.5 ms", "2.00e10", "1.00e3", "0.50"],
      f"kernel at half the copy rate: 0.50, aggregates ignored (got {prim})")
check(row("`UpdateStage`", "bench_kernels state", "error: sample failure") is not None, "a failed benchmark says why")
flux = row("`InviscidFlux_z`", "256 × 256 × 256")
check(flux is not None and flux[4] == "500" and flux[5] == "0.25", f"kernel on a grid: 500 GB/s = 0.25 (got {flux})")
inv = row("`inviscid_flux`")
check(inv == ["`inviscid_flux`", "900 µs (50.0%)", "8 ms (50.0%)"], f"step groups: time and share (got {inv})")
check(row("BD11 3D (stopped early)", "336 x 20 x 320", "2.15e6", "9000", "0:01:45", "1.84e8") is not None,
      "whole-run summary line")

# targets are a parameter; broken input fails with a message, not a traceback
r = subprocess.run([sys.executable, tool, step, "--targets", "256x256x256=5e8"], capture_output=True, text=True)
check(r.returncode == 0 and "| 5.00e8 | **yes** |" in r.stdout, "--targets changes the target")
bad = os.path.join(outdir, "truncated.json")
with open(bad, "w") as f:
    f.write(open(step).read()[:300])
r = subprocess.run([sys.executable, tool, bad], capture_output=True, text=True)
check(r.returncode == 1 and "bench_table:" in r.stderr and "Traceback" not in r.stderr,
      "truncated JSON: exit 1 with a message")
r = subprocess.run([sys.executable, tool, run_log], capture_output=True, text=True)
check(r.returncode == 1, "not JSON at all: exit 1")

if errors:
    print(f"{len(errors)} check(s) failed; table:\n{text}")
    sys.exit(1)
print("bench_table: all checks passed")
