"""The harness the tests of tools/ share: their command line, their checks and their exit code.

    test_X.py TOOLS_DIR OUT_DIR

setup() puts TOOLS_DIR (the tools under test) and this folder (synthetic_run) on sys.path and
creates OUT_DIR; check() records a failed expectation and goes on, so one run reports them all;
finish() prints the count and exits non-zero if any failed.
"""
import os
import sys

errors = []


def setup(argv):
    """(tools, outdir) from argv, both importable/created."""
    tools, outdir = argv[1], argv[2]
    sys.path.insert(0, tools)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(outdir, exist_ok=True)
    return tools, outdir


def check(cond, what):
    if not cond:
        print("FAIL " + what)
        errors.append(what)


def finish():
    print(f"{len(errors)} failed")
    sys.exit(1 if errors else 0)
