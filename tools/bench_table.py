#!/usr/bin/python3
"""Markdown tables of granhydro's benchmark results (Google Benchmark JSON), for docs/performance.md.

    tools/bench_table.py BENCH.json [MORE.json ...] [-o TABLE.md] [--device TEXT] [--run-log RUN.log]
                         [--targets 336x20x320=1e9,256x256x256=1.5e9]

Reads the JSON that `--benchmark_format=json` (or `--benchmark_out=FILE`) writes, from
benchmarks/granhydro_bench and benchmarks/granhydro_step_bench, and prints:

- full step (BM_Step/<grid>): time per step and cell-updates/s against the issue's targets;
- where a step goes (the s_<group> counters of BM_Step: seconds per step of each kernel group);
- kernels (every benchmark with a `bytes` counter): time per call, cells/s, GB/s and the fraction
  of the copy bandwidth that BM_Copy measured in the same files (1.0 = as fast as a plain copy);
- with --run-log: the summary line of a `granhydro run` (its whole-run cell-updates/s).

Standard library only, so it runs wherever the check runs. Importable: load(), tables(), main(argv).
"""
import argparse
import json
import re
import sys

GRID = re.compile(r"^\d+x\d+x\d+$")
UNIT_S = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
DEFAULT_TARGETS = "336x20x320=1e9,256x256x256=1.5e9"


def sci(x, digits=3):
    """1.23e9 style (no '+', no leading zeros in the exponent); plain for 0.01 <= |x| < 1000."""
    if x is None:
        return "—"
    if x == 0 or 0.01 <= abs(x) < 1000:
        return f"{x:.{digits}g}"
    mant, exp = f"{x:.{digits - 1}e}".split("e")
    return f"{mant}e{int(exp)}"


def seconds(x):
    """A duration with a unit that keeps three significant digits readable."""
    if x is None:
        return "—"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if abs(x) >= scale:
            return f"{x / scale:.3g} {unit}"
    return f"{x / 1e-9:.3g} ns"


def parse_name(name):
    """'BM_Step/336x20x320/iterations:40/real_time' -> ('BM_Step', '336x20x320', 'the rest')."""
    parts = [p for p in name.split("/") if not (p == "real_time" or ":" in p)]
    grid = next((p for p in parts[1:] if GRID.match(p)), "")
    args = "/".join(p for p in parts[1:] if p != grid)
    return parts[0], grid, args


def load(paths):
    """Rows (dicts) of every plain benchmark run in the files, and their contexts."""
    rows, contexts = [], []
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        if not isinstance(doc, dict) or "benchmarks" not in doc:
            raise ValueError(f"{path}: not Google Benchmark JSON (no 'benchmarks' list)")
        contexts.append(doc.get("context", {}))
        for b in doc["benchmarks"]:
            if b.get("run_type", "iteration") != "iteration":
                continue  # aggregates of --benchmark_repetitions: the plain runs are enough
            base, grid, args = parse_name(b.get("run_name") or b["name"])
            unit = UNIT_S.get(b.get("time_unit", "ns"), 1e-9)
            rows.append({
                "base": base, "grid": grid, "args": args, "file": path,
                "error": b.get("error_message") if b.get("error_occurred") else None,
                "iterations": b.get("iterations"),
                "time": b["real_time"] * unit if "real_time" in b else None,
                "cells": b.get("cells"), "bytes": b.get("bytes"),
                "groups": {k[2:]: v for k, v in b.items() if k.startswith("s_") and isinstance(v, (int, float))},
            })
    if not rows:
        raise ValueError("no benchmark runs in " + ", ".join(paths))
    return rows, contexts


def parse_targets(text):
    out = {}
    for item in filter(None, (t.strip() for t in (text or "").split(","))):
        grid, _, value = item.partition("=")
        if not GRID.match(grid.strip()):
            raise ValueError(f"bad target {item!r} (want NXxNYxNZ=RATE)")
        out[grid.strip()] = float(value)
    return out


def run_summary(path):
    """(grid text, cells, steps, wall, rate, finished) from a `granhydro run` log, or None."""
    grid = cells = None
    with open(path, errors="replace") as f:
        text = f.read()
    m = re.search(r"grid (\d+ x \d+ x \d+) .*?, (\d+) cells", text)
    if m:
        grid, cells = m.group(1), int(m.group(2))
    m = re.search(r"granhydro: (done|stopped early) at .*?: (\d+) steps in ([\d:]+), ([0-9.eE+-]+) cell-updates/s",
                  text)
    if not m:
        return None
    return grid, cells, int(m.group(2)), m.group(3), float(m.group(4)), m.group(1) == "done"


def tables(rows, contexts, device=None, targets=None, run_log=None):
    targets = parse_targets(DEFAULT_TARGETS) if targets is None else targets
    ctx = next((c for c in contexts if "granhydro_exec_space" in c), contexts[0] if contexts else {})
    out = ["# granhydro benchmark tables" + (f": {device}" if device else ""), ""]
    facts = [f"{k}: {ctx[k]}" for k in ("date", "host_name", "granhydro_version", "granhydro_exec_space",
                                        "num_cpus") if k in ctx]
    if facts:
        out += ["; ".join(facts), ""]

    copy = next((r for r in rows if r["base"] == "BM_Copy" and r["bytes"] and not r["error"]), None)
    copy_bw = copy["bytes"] if copy else None

    steps = [r for r in rows if r["base"] == "BM_Step"]
    if steps:
        out += ["## Full step (both RK stages, transport, boundaries, dt, diagnostics)", "",
                "| grid | cells | steps timed | time per step | cell-updates/s | target | met |",
                "|---|---|---|---|---|---|---|"]
        for r in steps:
            n = [int(v) for v in r["grid"].split("x")] if r["grid"] else None
            cells = n[0] * n[1] * n[2] if n else None
            t = targets.get(r["grid"])
            if r["error"]:
                out.append(f"| {r['grid']} | {cells or '—'} | — | — | error: {r['error']} | {sci(t)} | no |")
                continue
            met = "—" if t is None or r["cells"] is None else ("**yes**" if r["cells"] >= t else "no")
            out.append(f"| {r['grid'].replace('x', ' × ')} | {sci(cells)} | {r['iterations']} | {seconds(r['time'])} "
                       f"| **{sci(r['cells'])}** | {sci(t)} | {met} |")
        out.append("")
        groups = sorted({g for r in steps for g in r["groups"]})
        if groups:
            out += ["### Where a step goes (the run's kernel table: time per step, share)", "",
                    "| group | " + " | ".join(r["grid"].replace("x", " × ") for r in steps) + " |",
                    "|---|" + "---|" * len(steps)]
            for g in sorted(groups, key=lambda g: -max(r["groups"].get(g, 0) for r in steps)):
                cells = []
                for r in steps:
                    total = sum(r["groups"].values())
                    v = r["groups"].get(g)
                    cells.append("—" if v is None else f"{seconds(v)} ({100 * v / total:.1f}%)" if total else seconds(v))
                out.append(f"| `{g}` | " + " | ".join(cells) + " |")
            out.append("")

    kernels = [r for r in rows if r["base"] != "BM_Step" and (r["bytes"] is not None or r["cells"] is not None
                                                            or r["error"])]
    if kernels:
        out += ["## Kernels (bytes: the minimum traffic, each array element read or written once)", "",
                f"Copy bandwidth (BM_Copy): **{sci(copy_bw / 1e9) if copy_bw else '—'} GB/s**"
                + ("" if copy_bw else " — no BM_Copy in the input, so no fractions"), "",
                "| kernel | grid | time per call | cells/s | GB/s | fraction of copy |",
                "|---|---|---|---|---|---|"]
        for r in kernels:
            name = r["base"][3:] if r["base"].startswith("BM_") else r["base"]
            if r["args"]:
                name += "/" + r["args"]
            grid = r["grid"].replace("x", " × ") if r["grid"] else "bench_kernels state"
            if r["error"]:
                out.append(f"| `{name}` | {grid} | error: {r['error']} | — | — | — |")
                continue
            gbs = r["bytes"] / 1e9 if r["bytes"] else None
            frac = f"{r['bytes'] / copy_bw:.2f}" if r["bytes"] and copy_bw else "—"
            out.append(f"| `{name}` | {grid} | {seconds(r['time'])} | {sci(r['cells'])} | {sci(gbs)} | {frac} |")
        out.append("")

    if run_log:
        s = run_summary(run_log)
        out += ["## Whole run (`granhydro run`, its summary line; output and checkpoints included)", ""]
        if s is None:
            out += [f"no summary line in {run_log} (the run did not finish)", ""]
        else:
            grid, cells, nsteps, wall, rate, done = s
            out += ["| run | grid | cells | steps | wall | cell-updates/s |", "|---|---|---|---|---|---|",
                    f"| BD11 3D{'' if done else ' (stopped early)'} | {grid or '—'} | {sci(cells)} | {nsteps} | {wall} "
                    f"| {sci(rate)} |", ""]
    return "\n".join(out)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("json", nargs="+", help="Google Benchmark JSON files")
    p.add_argument("-o", "--output", help="markdown file to write (default: stdout)")
    p.add_argument("--device", help="what ran it, for the title (e.g. from nvidia-smi)")
    p.add_argument("--run-log", help="stdout of a `granhydro run`, for its summary line")
    p.add_argument("--targets", default=DEFAULT_TARGETS, help="GRID=cell-updates/s,... (default: %(default)s)")
    a = p.parse_args(argv)
    try:
        rows, contexts = load(a.json)
        text = tables(rows, contexts, a.device, parse_targets(a.targets), a.run_log)
    except (OSError, ValueError, KeyError) as e:
        print(f"bench_table: {e}", file=sys.stderr)
        return 1
    if a.output:
        with open(a.output, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
