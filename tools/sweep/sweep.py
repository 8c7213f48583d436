#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Parameter sweeps of RotatingDrum.fmu: one CSV row of cycle statistics per point.

    tools/sweep/sweep.py build/RotatingDrum.fmu --vary Omega=lin:0.01:0.35:200 --output sweep.csv
    tools/sweep/sweep.py build/RotatingDrum.fmu --vary W=0.1,0.11 --vary Omega=geom:0.01:0.3:20 \
        --workers 2 --dask local --output grid.csv
    tools/sweep/sweep.py build/RotatingDrum.fmu --vary Omega=lin:0.01:0.35:200 --engine fmpy \
        --dask tcp://HOST:8786 --output sweep.csv

See tools/sweep/README.md. Exit status: 0 every point ran, 1 some point failed (its row says
why; the others are written all the same), 2 bad input (one line naming the value).
"""
import argparse
import csv
import math
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import sweep_backends  # noqa: E402
import sweep_point  # noqa: E402
import sweep_spec  # noqa: E402
from sweep_spec import SpecError  # noqa: E402

STAT_COLUMNS = ["status", "reason", "t_cut", "t_end", "regime", "avalanches", "cycles",
                "theta_max", "theta_mean", "theta_min", "theta_stop", "period", "torque_mean"]


def parser():
    p = argparse.ArgumentParser(prog="sweep.py", description="Sweep RotatingDrum.fmu over a grid of values.")
    p.add_argument("fmu", help="the .fmu file")
    p.add_argument("--vary", action="append", default=[], metavar="NAME=LIST",
                   help="values of a parameter or input: a,b,c or lin:FIRST:LAST:COUNT or geom:FIRST:LAST:COUNT "
                        "(plain numbers in the variable's unit); several --vary make a grid")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a value held at every point")
    p.add_argument("--output", required=True, metavar="CSV", help="the CSV to write")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: the cores)")
    p.add_argument("--dask", metavar="local|ADDRESS",
                   help="run on Dask: 'local' starts a LocalCluster of --workers workers; an address "
                        "(tcp://HOST:8786) uses that scheduler's workers")
    p.add_argument("--scheduler-timeout", type=float, default=10.0, metavar="S",
                   help="how long to try to reach a scheduler (default 10 s)")
    p.add_argument("--engine", choices=sorted(sweep_point.ENGINES), default="drumsim",
                   help="what runs each point (default drumsim)")
    p.add_argument("--drumsim", metavar="PATH",
                   help="the drumsim binary (default: $DRUMSIM, else tools/drumsim/drumsim beside the FMU, else PATH)")
    p.add_argument("--step", type=float, default=0.1, help="communication step at rest, s (default 0.1)")
    p.add_argument("--fine", type=float, default=0.01, help="communication step while the pile flows, s (default 0.01)")
    p.add_argument("--cut-turn", type=float, default=0.5, metavar="RAD",
                   help="transient skipped after the first release, in drum turn (default 0.5 rad)")
    p.add_argument("--min-cut", type=float, default=20.0, metavar="S", help="... and at least this long (default 20 s)")
    p.add_argument("--window-turn", type=float, default=2.0, metavar="RAD",
                   help="statistics window after the transient, in drum turn (default 2 rad)")
    p.add_argument("--min-window", type=float, default=100.0, metavar="S", help="... and at least this long (default 100 s)")
    p.add_argument("--stop-time", type=float, metavar="S", help="a fixed run length instead of the turn rule")
    p.add_argument("--transient", type=float, metavar="S", help="with --stop-time: the transient skipped, s")
    p.add_argument("--timeout", type=float, default=600.0, metavar="S", help="limit of one point, s (drumsim engine)")
    p.add_argument("--no-progress", action="store_true", help="never draw the progress line")
    return p


def find_drumsim(args):
    cands = [args.drumsim] if args.drumsim else (
        [os.environ["DRUMSIM"]] if os.environ.get("DRUMSIM") else
        [os.path.join(os.path.dirname(os.path.abspath(args.fmu)), "tools", "drumsim", "drumsim"),
         shutil.which("drumsim")])
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
    raise SpecError("drumsim not found (looked for %s): give --drumsim PATH or use --engine fmpy"
                    % ", ".join(c for c in cands if c) or "drumsim on PATH")


def check_numbers(args, variables, points):
    for name in ("step", "fine", "timeout", "scheduler_timeout"):
        v = getattr(args, name)
        if not (v > 0 and math.isfinite(v)):
            raise SpecError("--%s %r: must be a number above 0" % (name.replace("_", "-"), v))
    for name in ("cut_turn", "min_cut", "window_turn", "min_window"):
        v = getattr(args, name)
        if not (v >= 0 and math.isfinite(v)):
            raise SpecError("--%s %r: must be a number >= 0" % (name.replace("_", "-"), v))
    k = args.step / args.fine
    if abs(k - round(k)) > 1e-9 * k or round(k) < 1:
        raise SpecError("--fine %r: the step %r must be a whole number of fine steps" % (args.fine, args.step))
    if args.workers < 1:
        raise SpecError("--workers %d: at least 1" % args.workers)
    if (args.stop_time is None) != (args.transient is None):
        raise SpecError("--stop-time and --transient go together")
    if args.stop_time is not None and not (0 <= args.transient < args.stop_time):
        raise SpecError("--transient %r: must lie in [0, --stop-time %r)" % (args.transient, args.stop_time))
    if args.stop_time is None:
        for p in points:
            om = p.get("Omega", variables["Omega"].start)
            if om == 0:
                raise SpecError("Omega=0: a pile at rest never releases, so the turn rule has no end; "
                                "give --stop-time and --transient")


def config(args, variables):
    cfg = sweep_point.fmu_config(args.fmu)
    cfg.update({
        "engine": args.engine, "drumsim": find_drumsim(args) if args.engine == "drumsim" else None,
        "defaults": {n: variables[n].start for n in ("Omega", "theta_start", "theta_0")},
        "step": args.step, "fine": args.fine, "timeout": args.timeout,
        "cut_turn": args.cut_turn, "min_cut": args.min_cut,
        "window_turn": args.window_turn, "min_window": args.min_window,
        "stop_time": args.stop_time, "transient": args.transient,
    })
    return cfg


def _cell(v):
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def write_csv(path, names, rows):
    """Every value as the shortest text that reads back to the same double, so that two sweeps'
    files are equal exactly when their numbers are."""
    header = ["index"] + names + STAT_COLUMNS
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow([_cell(r.get(c, float("nan"))) for c in header])


class Progress:
    def __init__(self, total, enabled):
        self.total, self.done, self.failed = total, 0, 0
        self.enabled = enabled and sys.stderr.isatty()

    def __call__(self, row):
        self.done += 1
        self.failed += row["status"] != "ok"
        if self.enabled:
            sys.stderr.write("\rsweep: %d/%d points, %d failed " % (self.done, self.total, self.failed))
            sys.stderr.flush()

    def end(self):
        if self.enabled:
            sys.stderr.write("\n")


def prepare(argv):
    """(args, cfg, names, points) or SpecError."""
    args = parser().parse_args(argv)
    if not os.path.isfile(args.fmu):
        raise SpecError("%s: no such FMU file" % args.fmu)
    variables = sweep_spec.read_variables(args.fmu)
    for name in ("Omega", "theta_start", "theta_0"):
        if name not in variables:
            raise SpecError("%s has no variable %s: the sweep is for RotatingDrum.fmu" % (args.fmu, name))
    fixed_names = [sweep_spec.split_assignment(s, "--set")[0] for s in args.set]
    names, points = sweep_spec.build_points(variables, args.vary, args.set)
    check_numbers(args, variables, points)
    cfg = config(args, variables)
    return args, cfg, names + [n for n in fixed_names if n not in names], points


def run(args, cfg, points):
    """The rows, in the order of the points, and the wall time of the sweep."""
    progress = Progress(len(points), not args.no_progress)
    started = time.perf_counter()
    try:
        if args.dask:
            rows = sweep_backends.run_dask(cfg, points, args.dask, args.workers, progress, args.scheduler_timeout)
        else:
            rows = sweep_backends.run_local(cfg, points, args.workers, progress)
    finally:
        progress.end()
    return rows, time.perf_counter() - started


def main(argv=None):
    try:
        args, cfg, names, points = prepare(argv)
        rows, wall = run(args, cfg, points)
    except (SpecError, sweep_backends.BackendError) as e:
        print("sweep: %s" % e, file=sys.stderr)
        return 2
    write_csv(args.output, names, rows)
    failed = sum(r["status"] != "ok" for r in rows)
    where = ("Dask scheduler %s" % args.dask if args.dask and args.dask != "local" else
             "%d %s worker%s" % (args.workers, "Dask LocalCluster" if args.dask else "local",
                                 "" if args.workers == 1 else "s"))
    print("sweep: %d points (%d failed) in %.1f s on %s, engine %s -> %s"
          % (len(rows), failed, wall, where, args.engine, args.output), file=sys.stderr)
    for r in rows:
        if r["status"] != "ok":
            print("sweep: point %d failed: %s" % (r["index"], r["reason"]), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
