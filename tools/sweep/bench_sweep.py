#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Wall times of sweeps, measured side by side in one run (docs/benchmarks.md, "Sweeps").

    tools/sweep/bench_sweep.py BUILD_DIR [--rounds N] [--rates N] [--out FILE]

1. The cost of one point with each engine: every tenth rate of the sweep on one local worker,
   drumsim then fmpy, in turn, --rounds times; the mean wall time of a point (its simulation,
   without the pool) and the spread between rounds.
2. The sweep of fig10.py (--rates rates, 200 by default) on 1 and 2 local workers and on a Dask
   LocalCluster of 1 and 2 workers, in turn, --rounds times: the wall time of each (the Dask
   figure includes starting the cluster, given apart), the CPU time of the processes each
   started, and whether the CSVs are equal.
"""
import argparse
import datetime
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import sweep  # noqa: E402
import sweep_backends  # noqa: E402

OMEGA_FIRST, OMEGA_LAST = 0.005, 0.35


def prepare(build, rates, out, *extra):
    argv = [os.path.join(build, "RotatingDrum.fmu"), "--vary",
            "Omega=lin:%r:%r:%d" % (OMEGA_FIRST, OMEGA_LAST, rates), "--output", out, "--no-progress",
            "--drumsim", os.path.join(build, "tools", "drumsim", "drumsim")] + list(extra)
    return sweep.prepare(argv)


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(args, cfg, points):
    """rows, wall time, cluster start, and the CPU time of every process the sweep started (the
    workers and their drumsim runs, counted once they have ended: both backends end theirs)."""
    timing = {}
    t0, c0 = time.perf_counter(), _children_cpu()
    if args.dask:
        rows = sweep_backends.run_dask(cfg, points, args.dask, args.workers, lambda r: None, timing=timing)
    else:
        rows = sweep_backends.run_local(cfg, points, args.workers, lambda r: None)
    return rows, time.perf_counter() - t0, timing.get("start", 0.0), _children_cpu() - c0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("build")
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--rates", type=int, default=200)
    p.add_argument("--out", help="also write the report here")
    a = p.parse_args()
    tmp = tempfile.mkdtemp(prefix="bench_sweep_")
    lines = []

    def say(s):
        print(s, flush=True)
        lines.append(s)

    head = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    say("bench_sweep %s, commit %s, %d cores, load %s" % (
        datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), head.stdout.strip(),
        os.cpu_count(), " ".join("%.2f" % x for x in os.getloadavg())))

    # 1. engines, one worker, every tenth rate
    per = {"drumsim": [], "fmpy": []}
    for _ in range(a.rounds):
        for engine in ("drumsim", "fmpy"):
            args, cfg, names, points = prepare(a.build, a.rates, os.path.join(tmp, "e.csv"),
                                               "--engine", engine, "--workers", "1")
            sub = points[::10]
            rows, wall, _, _ = timed(args, cfg, sub)
            per[engine].append(sum(r["_wall"] for r in rows) / len(rows))
    say("")
    say("| engine | one point, mean over %d rates [ms] | rounds |" % len(points[::10]))
    say("|---|---|---|")
    for engine, v in per.items():
        say("| %s | %.1f | %s |" % (engine, 1e3 * statistics.median(v), ", ".join("%.1f" % (1e3 * x) for x in v)))
    say("fmpy / drumsim per point: %.2f" % (statistics.median(per["fmpy"]) / statistics.median(per["drumsim"])))

    # 2. the whole sweep, four ways, in turn
    ways = [("local", 1, None), ("local", 2, None), ("Dask LocalCluster", 1, "local"), ("Dask LocalCluster", 2, "local")]
    walls = {w: [] for w in ways}
    starts = {w: [] for w in ways}
    cpus = {w: [] for w in ways}
    texts = {}
    for rnd in range(a.rounds):
        for w in ways:
            out = os.path.join(tmp, "s_%s_%d_%d.csv" % (w[0].split()[0], w[1], rnd))
            extra = ["--workers", str(w[1])] + (["--dask", w[2]] if w[2] else [])
            args, cfg, names, points = prepare(a.build, a.rates, out, *extra)
            rows, wall, start, cpu = timed(args, cfg, points)
            sweep.write_csv(out, names, rows)
            with open(out) as f:
                texts[(w, rnd)] = f.read()
            walls[w].append(wall)
            starts[w].append(start)
            cpus[w].append(cpu)
            failed = sum(r["status"] != "ok" for r in rows)
            print("  round %d, %s, %d workers: %.1f s, CPU %.1f s (%d failed)"
                  % (rnd + 1, w[0], w[1], wall, cpu, failed), flush=True)
    say("")
    say("| where | workers | wall time of the %d-rate sweep [s] | of it, starting the cluster [s] "
        "| speed-up over 1 worker | CPU time of its processes [s] |" % a.rates)
    say("|---|---|---|---|---|---|")
    for w in ways:
        base = statistics.median(walls[(w[0], 1, w[2])])
        med = statistics.median(walls[w])
        say("| %s | %d | %.1f (%s) | %s | %.2f | %.1f |" % (
            w[0], w[1], med, ", ".join("%.1f" % x for x in walls[w]),
            "%.1f" % statistics.median(starts[w]) if w[2] else "-", base / med, statistics.median(cpus[w])))
    same = len(set(texts.values())) == 1
    say("the %d CSVs are %s" % (len(texts), "identical, byte for byte" if same else "NOT identical"))
    if a.out:
        with open(a.out, "w") as f:
            f.write("\n".join(lines) + "\n")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
