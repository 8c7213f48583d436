# SPDX-License-Identifier: BSD-2-Clause
"""What the figure scripts of tools/reproduction share: the paths of the built tools, running a
program with a clear error, and reading drumsim's CSV into columns."""
import csv
import math
import os
import subprocess
import sys

DEG = 180.0 / math.pi
HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))


def tool(build_dir, *parts):
    path = os.path.join(build_dir, *parts)
    if not os.access(path, os.X_OK) and not os.path.isfile(path):
        raise SystemExit(f"{os.path.basename(sys.argv[0])}: {path} is missing; build it first "
                         f"(cmake --build {build_dir})")
    return path


def write_table(out_dir, name, lines, echo=True):
    """Writes the lines of a figure's numbers to OUT_DIR/name, one a line, and prints them."""
    with open(os.path.join(out_dir, name), "w") as f:
        f.write("\n".join(lines) + "\n")
    if echo:
        print("\n".join(lines))


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise SystemExit(f"{os.path.basename(sys.argv[0])}: {' '.join(cmd)} exited {r.returncode}:\n{r.stderr.strip()}")
    return r.stdout


def read_csv(path_or_text, text=False):
    lines = (path_or_text.splitlines() if text else open(path_or_text, newline="").read().splitlines())
    rows = [r for r in csv.reader(lines) if r and not r[0].startswith("#")]
    names = [n.strip() for n in rows[0]]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        for n, v in zip(names, r):
            cols[n].append(float(v))
    return cols


def drumsim_run(build_dir, out_csv, *args):
    """Runs RotatingDrum.fmu through drumsim and returns the columns it wrote."""
    run([tool(build_dir, "tools", "drumsim", "drumsim"), "run", tool(build_dir, "RotatingDrum.fmu"),
         *args, "--output-file", out_csv])
    return read_csv(out_csv)


def stops(t, flowing):
    """Times at which the flow stops (flowing goes from nonzero to 0)."""
    return [t[i] for i in range(1, len(t)) if flowing[i - 1] and not flowing[i]]
