#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Accuracy and work-precision of the flowing-regime integrators (solver = auto, projection,
cvode): grid-converged avalanche statistics, the errors at the defaults, the orders, the
work-precision plots and Omega_c per grid. Runs build/tools/bench/drum_bench (the model through
drum.h), one run at a time under nice, caches every key=value line in build/wp_study/runs.json
and renders docs/accuracy.md (the generated tables, then the hand-written reading
tools/bench/accuracy/wp_notes.md appended unchanged) and the plots docs/accuracy/wp_proj_*.png.

  .venv/bin/python tools/bench/accuracy/wp_study.py [conv] [wp] [time] [omc] [report]

With no stage named, all of them run (a cached run is not repeated; --force reruns).
CPU times are drum_bench's own (the CPU time of the advance loop); runs under REPEAT_BELOW s
are timed three times, and the work-precision runs are then retimed in interleaved rounds
(stage retime); the minimum is kept, the least disturbed by the other work on the machine.
"""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BUILD = os.path.join(TOP, "build")
BENCH = os.path.join(BUILD, "tools/bench/drum_bench")
WORK = os.path.join(BUILD, "wp_study")
CACHE = os.path.join(WORK, "runs.json")
REPEAT_BELOW = 2.0
DATE = "2026-12-20"

# The refinement study: T per Omega (several whole cycles; statistics over cycles 1..n-2).
CONV_T = {0.01: 250, 0.02: 200, 0.05: 60}
CONV_N = [200, 400, 800, 1600, 3200]
CFL_CHECK_N = 800
WP_T = 200  # the work-precision runs, Omega = 0.02 (the same T as the refinement at 0.02)
WP_N = [50, 100, 200, 400, 800, 1600]
WP_FINE = {"cvode": 3200, "projection, order 1": 3200}  # past 1600: where cvode reaches 0.003 deg
RETIME_ROUNDS = 5  # interleaved timing rounds for the runs under RETIME_BELOW s
RETIME_BELOW = 5.0
WP_METHODS = [("cvode", ["solver=3"]), ("projection, order 1", ["solver=2", "order=1"]),
              ("projection, order 2", ["solver=2", "order=2"]), ("auto (default)", ["solver=1"])]
LEVELS = [0.1, 0.03, 0.01, 0.003]
OMC_N = [100, 200, 400, 800]
OMC_EXTRA = [(200, ("cfl=0.2",)), (200, ("cfl=0.1",))] + [(n, ("order=1",)) for n in OMC_N]  # dt, order
OMC_T = 120  # the run after the first release: T = OMC_OFFSET / Omega + OMC_T, sampling 0.05 s
OMC_OFFSET = 0.0873
OMC_LO, OMC_HI, OMC_ITERS = 0.06, 0.3, 6
STATS = ["theta_stop", "period", "duration"]


def parse_kv(line):
    d = {}
    for tok in line.split():
        k, _, v = tok.partition("=")
        if _:
            try:
                d[k] = float(v)
            except ValueError:
                d[k] = v
    return d


class Cache:
    def __init__(self, force):
        os.makedirs(WORK, exist_ok=True)
        self.db = json.load(open(CACHE)) if os.path.exists(CACHE) else {}
        self.force = force
        self.fresh = set()

    def run(self, args, timing=True):
        key = " ".join(args)
        if key in self.db and (not self.force or key in self.fresh):
            return self.db[key]
        cpus, kv, lines = [], None, []
        for rep in range(3):
            p = subprocess.run(["nice", BENCH] + args, capture_output=True, text=True)
            line = [ln for ln in p.stdout.splitlines() if "cpu=" in ln]
            if not line:
                raise RuntimeError(f"drum_bench {key}: {p.stderr.strip()[-300:]}")
            d = parse_kv(line[-1])
            kv = kv or d
            lines.append(line[-1])
            cpus.append(d["cpu"])
            if not timing or d["cpu"] >= REPEAT_BELOW:
                break
        rec = dict(args=args, kv=kv, line=lines[0], cpus=cpus, cpu=min(cpus))
        self.db[key] = rec
        self.fresh.add(key)
        self.save()
        print(f"  cpu={rec['cpu']:8.3f}  {key}", flush=True)
        return rec

    def save(self):
        json.dump(self.db, open(CACHE + ".tmp", "w"), indent=0)
        os.replace(CACHE + ".tmp", CACHE)

    def retime(self, args):
        """One more timing of a cached run (same steps required); keeps the minimum."""
        rec = self.db[" ".join(args)]
        p = subprocess.run(["nice", BENCH] + args, capture_output=True, text=True)
        d = parse_kv([ln for ln in p.stdout.splitlines() if "cpu=" in ln][-1])
        if d["steps"] != rec["kv"]["steps"]:
            raise RuntimeError("steps differ on a rerun: " + " ".join(args))
        rec["cpus"].append(d["cpu"])
        rec["cpu"] = min(rec["cpus"])


def conv_args(om, n, cfl=0.4, extra=("solver=2", "order=2")):
    return [f"T={CONV_T[om]}", "h=0.01", f"N={n}", f"Omega={om}", f"cfl={cfl}"] + list(extra)


def default_args(om, solver):
    return [f"T={CONV_T[om]}", "h=0.01", f"Omega={om}", f"solver={solver}"]


def wp_args(n, extra, cfl=None):
    a = [f"T={WP_T}", "h=0.01", f"N={n}", "Omega=0.02"] + list(extra)
    return a + ([f"cfl={cfl}"] if cfl else [])


def conv_levels(C):
    return [n for n in CONV_N if " ".join(conv_args(0.05, n)) in C.db or n <= 1600]


def stage_conv(C, levels):
    for om in CONV_T:
        for n in levels:
            C.run(conv_args(om, n), timing=False)
        C.run(conv_args(om, CFL_CHECK_N, cfl=0.2), timing=False)
        C.run(default_args(om, 1))
        C.run(default_args(om, 3))
        C.run(conv_args(om, 200))


WP_COARSE = {"projection, order 2": 24, "auto (default)": 24}  # below 50: where they reach 0.1 deg


def wp_ns(name):
    return ([WP_COARSE[name]] if name in WP_COARSE else []) + WP_N + ([WP_FINE[name]] if name in WP_FINE else [])


def stage_wp(C):
    for name, extra in WP_METHODS:
        for n in wp_ns(name):
            C.run(wp_args(n, extra))
    for rtol in ("1e-5", "1e-8"):
        for n in (200, 800):
            C.run(wp_args(n, ["solver=3", f"rtol={rtol}"]))


TIME_SETS = [(400, 1), (400, 2), (200, 2)]  # (N, order); N = 200 order 2: the defaults' time error


def stage_retime(C):
    """Interleaved rounds over the methods, so that a slow spell of the machine hits all alike;
    the long runs get one more timing."""
    runs = [wp_args(n, extra) for name, extra in WP_METHODS for n in wp_ns(name)]
    for r in range(RETIME_ROUNDS):
        for a in runs:
            rec = C.db[" ".join(a)]
            if rec["cpu"] < RETIME_BELOW or (r == 0 and len(rec["cpus"]) < 2):
                C.retime(a)
        C.save()
        print(f"  retime round {r + 1} done", flush=True)


def stage_time(C):
    for n, order in TIME_SETS:
        for cfl in (0.4, 0.2, 0.1):
            C.run(wp_args(n, ["solver=2", f"order={order}"], cfl=cfl), timing=False)


def omc_args(n, om, extra=()):
    a = [f"T={OMC_OFFSET / om + OMC_T:.6g}", "h=0.05", f"N={n}", f"Omega={om:.6g}", "solver=2", "order=2"]
    if any(e.startswith("order=") for e in extra):
        a = a[:-1]
    return a + list(extra)


def avalanching(rec):
    """Avalanching persists: the pile came to rest in the second half of the run after the
    first release (the criterion the earlier Omega_c figures of the cvode method used)."""
    om = rec["kv"]["Omega"]
    return rec["kv"].get("last_stop", 0.0) > OMC_OFFSET / om + OMC_T / 2


def omc_settings():
    return [(n, ()) for n in OMC_N] + OMC_EXTRA


def stage_omc(C):
    for n, extra in omc_settings():
        lo, hi = OMC_LO, OMC_HI
        assert avalanching(C.run(omc_args(n, lo, extra), timing=False)), (n, lo)
        assert not avalanching(C.run(omc_args(n, hi, extra), timing=False)), (n, hi)
        for _ in range(OMC_ITERS):
            mid = float(f"{math.sqrt(lo * hi):.6g}")
            if avalanching(C.run(omc_args(n, mid, extra), timing=False)):
                lo = mid
            else:
                hi = mid


def omc_bracket(C, n, extra=()):
    lo, hi = OMC_LO, OMC_HI
    probes = []
    for om in (lo, hi):
        rec = C.db.get(" ".join(omc_args(n, om, extra)))
        if rec is None:
            return None
        probes.append((om, rec["kv"].get("last_stop", 0.0), avalanching(rec)))
    for _ in range(OMC_ITERS):
        mid = float(f"{math.sqrt(lo * hi):.6g}")
        rec = C.db.get(" ".join(omc_args(n, mid, extra)))
        if rec is None:
            return None
        probes.append((mid, rec["kv"].get("last_stop", 0.0), avalanching(rec)))
        if avalanching(rec):
            lo = mid
        else:
            hi = mid
    return lo, hi, probes


# ---------------------------------------------------------------- analysis

def richardson(ns, qs):
    """Extrapolation of q(N) to N -> inf from the last three levels with the observed order,
    and its uncertainty: the largest of the distances from the extrapolation to the
    extrapolation of the previous three levels, to first-order Richardson from the last two
    and to the finest level (the correction is trusted no more than its own size). Where the
    last differences change sign or give an order outside [0.5, 4], the estimate is the middle of
    the finest level and first-order Richardson, and the uncertainty their distance."""
    def triple(a, b, c):
        d1, d2 = a - b, b - c
        if d1 == 0 or d2 == 0 or d1 / d2 <= 0:
            return None, None
        p = math.log2(d1 / d2)
        if not 0.5 <= p <= 4:
            return None, p
        return c - d2 / (2 ** p - 1), p
    est, p = triple(*qs[-3:])
    r1 = 2 * qs[-1] - qs[-2]
    if est is None:
        est = 0.5 * (qs[-1] + r1)
        unc = abs(qs[-1] - r1)
        return est, unc, p, False
    cands = [abs(est - r1), abs(est - qs[-1])]
    if len(qs) >= 4:
        prev, _ = triple(*qs[-4:-1])
        cands.append(abs(est - prev) if prev is not None else abs(qs[-1] - qs[-2]))
    return est, max(cands), p, True


def converged(C):
    out = {}
    for om in CONV_T:
        ns = [n for n in CONV_N if " ".join(conv_args(om, n)) in C.db]
        recs = [C.db[" ".join(conv_args(om, n))]["kv"] for n in ns]
        for s in STATS:
            qs = [r[s] for r in recs]
            est, unc, p, ok = richardson(ns, qs)
            out[(om, s)] = dict(ns=ns, qs=qs, est=est, unc=unc, p=p, ok=ok)
    return out


def loglog_at(xs, ys, y0):
    """CPU (x) at which the error curve (y, by increasing cost) first reaches y0, interpolated
    log-log between the neighbouring points; extrapolated along the last two points (flag)."""
    pts = sorted(zip(xs, ys))
    for (x1, y1), (x2, y2) in zip(pts, pts[1:]):
        if y1 > y0 >= y2 and y1 > 0 and y2 > 0:
            t = (math.log(y0) - math.log(y1)) / (math.log(y2) - math.log(y1))
            return math.exp(math.log(x1) + t * (math.log(x2) - math.log(x1))), ""
    if pts and pts[0][1] <= y0:
        return pts[0][0], "<="
    (x1, y1), (x2, y2) = pts[-2], pts[-1]
    if y2 < y1:
        t = (math.log(y0) - math.log(y1)) / (math.log(y2) - math.log(y1))
        return math.exp(math.log(x1) + t * (math.log(x2) - math.log(x1))), "extrapolated"
    return None, "not reached"


def f(x, d=4):
    if x is None:
        return "-"
    if x == 0:
        return "0"
    if abs(x) >= 1e-3 and abs(x) < 1e4:
        return f"{x:.{d}g}"
    return f"{x:.{max(d - 1, 1)}e}"


def order(qa, qb, qc):
    d1, d2 = qa - qb, qb - qc
    if d1 == 0 or d2 == 0 or d1 / d2 <= 0:
        return None
    return math.log2(d1 / d2)


def report(C, out_md, png_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    L = []
    rev = subprocess.run(["git", "-C", TOP, "log", "-1", "--format=%h", "--", "src", "include"],
                         capture_output=True, text=True).stdout.strip()
    cmd = ".venv/bin/python tools/bench/accuracy/wp_study.py"
    cv = converged(C)
    L.append(f"Made by `{cmd} --fine conv wp retime time omc report` on {DATE}, with src/ and include/ "
             f"of commit `{rev}` "
             "(the stages run drum_bench one at a time under `nice`; `wp_study.py report` re-renders "
             "from the cache `build/wp_study/runs.json`, which holds every run's key=value line). "
             "Every run: W = 0.11 m, h = 0.01 s, the other parameters at their defaults unless named; "
             "statistics are drum_bench's means over the cycles 1..n-2.\n")

    # converged values
    L.append("### Grid-converged values\n")
    L.append(f"Made by `{cmd} --fine conv report` on {DATE}.\n")
    L.append("Projection stepper, order 2, cfl 0.4, refined in N (dt shrinks with dx at fixed cfl, so "
             "the refinement takes the time error with it). Estimate: Richardson extrapolation of the "
             "last three levels with their observed order p; uncertainty: the largest of its distances "
             "to the extrapolation of the previous three levels, to first-order Richardson from the "
             "last two and to the finest level. Where the last differences change sign (p shown as "
             "`-` or negative), the value has converged to its noise: the estimate is the middle of the "
             "finest level and first-order Richardson, the uncertainty their distance.\n")
    L.append("| Omega [rad/s] | T [s] | quantity | " + " | ".join(f"N={n}" for n in cv[(0.02, 'theta_stop')]['ns'])
             + " | p (last 3) | converged | uncertainty | cfl 0.2 - cfl 0.4 at N=%d |" % CFL_CHECK_N)
    L.append("|---" * (7 + len(cv[(0.02, 'theta_stop')]['ns'])) + "|")
    for om in CONV_T:
        half = C.db.get(" ".join(conv_args(om, CFL_CHECK_N, cfl=0.2)))
        base = C.db.get(" ".join(conv_args(om, CFL_CHECK_N)))
        for s in STATS:
            r = cv[(om, s)]
            dd = (half["kv"][s] - base["kv"][s]) if half and base else None
            L.append(f"| {om} | {CONV_T[om]} | {s} | " + " | ".join(f"{q:.6f}" for q in r["qs"]) +
                     f" | {f(r['p'], 3)} | {r['est']:.6f} | {f(r['unc'], 2)} | {f(dd, 2)} |")
    L.append("")

    # errors at the defaults
    aims = {"theta_stop": ("abs", 0.01, "deg"), "period": ("rel", 0.05, "%"), "duration": ("rel", 0.2, "%")}
    L.append("### Errors at the defaults against the converged values\n")
    L.append(f"Made by `{cmd} conv report` on {DATE} (same T per Omega as the refinement).\n")
    L.append("N = 200, cfl 0.4, rtol 1e-6, u_reg 1e-4. Aims: theta_stop within 0.01 deg, "
             "period within 0.05 %, duration within 0.2 %. The error is the run minus the converged "
             "value; a pass needs |error| + uncertainty of the converged value under the aim.\n")
    L.append("| Omega | solver | theta_stop err [deg] | period err [%] | duration err [%] | CPU [s] | verdict |")
    L.append("|---|---|---|---|---|---|---|")
    for om in CONV_T:
        for name, args in (("auto (default)", default_args(om, 1)), ("projection order 2", conv_args(om, 200)),
                           ("cvode", default_args(om, 3))):
            rec = C.db.get(" ".join(args))
            if not rec:
                continue
            cells, verdict = [], []
            for s in STATS:
                kind, aim, unit = aims[s]
                c = cv[(om, s)]
                e = rec["kv"][s] - c["est"]
                u = c["unc"]
                if kind == "rel":
                    e, u = 100 * e / c["est"], 100 * u / c["est"]
                ok = abs(e) + u <= aim
                cells.append(f"{e:+.2g} (± {u:.1g})")
                verdict.append(f"{s} {'pass' if ok else 'FAIL'}")
            L.append(f"| {om} | {name} | " + " | ".join(cells) + f" | {rec['cpu']:.3g} | {', '.join(verdict)} |")
    L.append("")

    # orders
    L.append("### Orders of convergence (Omega = 0.02, T = %d s)\n" % WP_T)
    L.append(f"Made by `{cmd} wp time report` on {DATE}.\n")
    L.append("Observed order p = log2((q(N) - q(2N)) / (q(2N) - q(4N))) from successive levels; "
             "`-` where the differences change sign (the error is at its noise level there).\n")
    L.append("Space, at fixed cfl 0.4 (dt proportional to dx, so this is the order of the whole scheme):\n")
    L.append("| method | quantity | " + " | ".join(f"N={a},{2*a},{4*a}" for a in WP_N[:-2]) + " |")
    L.append("|---|---|" + "---|" * (len(WP_N) - 2))
    for name, extra in WP_METHODS[1:3]:
        for s in STATS[:2]:
            qs = [C.db[" ".join(wp_args(n, extra))]["kv"][s] for n in WP_N]
            ps = [order(*qs[i:i + 3]) for i in range(len(qs) - 2)]
            L.append(f"| {name} | {s} | " + " | ".join(f(p, 2) for p in ps) + " |")
    L.append("")
    L.append("Time, at fixed N, cfl 0.4, 0.2, 0.1 (the last column: the cfl 0.4 run's error against the "
             "converged value, for scale):\n")
    L.append("| N | method | quantity | cfl 0.4 | cfl 0.2 | cfl 0.1 | q(0.4) - q(0.2) | q(0.2) - q(0.1) | p | "
             "cfl 0.4 error |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for n, order_ in TIME_SETS:
        recs = [C.db.get(" ".join(wp_args(n, ["solver=2", f"order={order_}"], cfl=c))) for c in (0.4, 0.2, 0.1)]
        if None in recs:
            continue
        for s in STATS:
            qs = [r["kv"][s] for r in recs]
            L.append(f"| {n} | order {order_} | {s} | " + " | ".join(f"{q:.6f}" for q in qs) +
                     f" | {f(qs[0] - qs[1], 3)} | {f(qs[1] - qs[2], 3)} | {f(order(*qs), 2)} | "
                     f"{f(qs[0] - cv[(0.02, s)]['est'], 3)} |")
    L.append("")

    # work-precision
    ref = {s: cv[(0.02, s)]["est"] for s in STATS}
    L.append("### Work-precision (Omega = 0.02, T = %d s, N = %s; cvode and order 1 also 3200, auto and order 2 also 24)\n"
             % (WP_T, ", ".join(map(str, WP_N))))
    L.append(f"Made by `{cmd} wp retime report` on {DATE}.\n")
    L.append("Errors against the converged values above. CPU per simulated second = drum_bench's cpu / T. "
             "All the runs of this table and of the plots were made on one machine in one sitting and "
             f"then retimed in {RETIME_ROUNDS} interleaved rounds over all the methods (`wp_study.py retime`; "
             "runs over 5 s CPU: twice); the CPU is the minimum of a run's timings. So the cost ratios "
             "are side by side; the absolute CPU figures are not portable (the machine's speed varies "
             "by up to two-fold over a day).\n")
    L.append(f"The converged values' uncertainties: theta_stop {f(cv[(0.02, 'theta_stop')]['unc'], 2)} deg, "
             f"period {f(100 * cv[(0.02, 'period')]['unc'] / ref['period'], 2)} %, duration "
             f"{f(100 * cv[(0.02, 'duration')]['unc'] / ref['duration'], 2)} %; smaller errors below are not "
             "resolved (shaded in the plots).\n")
    L.append("| method | N | rtol | CPU/sim s [ms] | steps | theta_stop err [deg] | period err [%] | duration err [%] |")
    L.append("|---|---|---|---|---|---|---|---|")
    curves = {}
    for name, extra in WP_METHODS + [("cvode rtol 1e-5", ["solver=3", "rtol=1e-5"]),
                                     ("cvode rtol 1e-8", ["solver=3", "rtol=1e-8"])]:
        ns = wp_ns(name) if "rtol" not in name else [200, 800]
        xs, es, ps = [], [], []
        for n in ns:
            rec = C.db.get(" ".join(wp_args(n, extra)))
            if not rec:
                continue
            kv = rec["kv"]
            x = rec["cpu"] / WP_T
            e = abs(kv["theta_stop"] - ref["theta_stop"])
            pe = abs(kv["period"] - ref["period"]) / ref["period"] * 100
            de = (kv["duration"] - ref["duration"]) / ref["duration"] * 100
            xs.append(x), es.append(e), ps.append(pe)
            L.append(f"| {name} | {n} | {kv.get('rtol', '-') if 'cvode' in name else '-'} | {1e3 * x:.3g} | "
                     f"{int(kv['steps'])} | {f(kv['theta_stop'] - ref['theta_stop'], 3)} | "
                     f"{f((kv['period'] - ref['period']) / ref['period'] * 100, 3)} | {f(de, 3)} |")
        curves[name] = (ns, xs, es, ps)
    L.append("")
    for fname, what in (("wp_proj_theta_stop.png", "theta_stop error"), ("wp_proj_period.png", "period error")):
        L.append(f"![{what} against CPU per simulated second](accuracy/{fname})\n")
        L.append(f"{what[0].upper() + what[1:]} against CPU per simulated second, Omega = 0.02, T = {WP_T} s; "
                 f"made by `{cmd} wp retime report` on {DATE}.\n")
    L.append("CPU per simulated second at each theta_stop error level, interpolated log-log along each "
             "curve (N = 50 to 1600, 3200 for cvode, 24 for auto and order 2); the aim is auto at least 10 times cheaper than cvode at every level:\n")
    L.append("| theta_stop error [deg] | cvode [ms/s] | auto [ms/s] | projection order 2 [ms/s] | cvode / auto |")
    L.append("|---|---|---|---|---|")
    for lev in LEVELS:
        row = []
        vals = {}
        for name in ("cvode", "auto (default)", "projection, order 2"):
            _, xs, es, _ = curves[name]
            x, flag = loglog_at(xs, es, lev)
            vals[name] = x
            row.append(("-" if x is None else f"{1e3 * x:.3g}") + (f" ({flag})" if flag else ""))
        ratio = vals["cvode"] / vals["auto (default)"] if vals["cvode"] and vals["auto (default)"] else None
        L.append(f"| {lev} | " + " | ".join(row) + f" | {f(ratio, 3)} |")
    L.append("")
    L.append("The same for the period error:\n")
    L.append("| period error [%] | cvode [ms/s] | auto [ms/s] | cvode / auto |")
    L.append("|---|---|---|---|")
    for lev in (0.3, 0.1, 0.05, 0.02):
        vals, row = {}, []
        for name in ("cvode", "auto (default)"):
            _, xs, _, ps = curves[name]
            x, flag = loglog_at(xs, ps, lev)
            vals[name] = x
            row.append(("-" if x is None else f"{1e3 * x:.3g}") + (f" ({flag})" if flag else ""))
        ratio = vals["cvode"] / vals["auto (default)"] if vals["cvode"] and vals["auto (default)"] else None
        L.append(f"| {lev} | " + " | ".join(row) + f" | {f(ratio, 3)} |")
    L.append("")

    os.makedirs(png_dir, exist_ok=True)
    for idx, (fname, label) in enumerate((("wp_proj_theta_stop.png", "|theta_stop error| [deg]"),
                                          ("wp_proj_period.png", "|period error| [%]"))):
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        for name, mk in zip(curves, "osD^xv"):
            ns, xs, es, ps = curves[name]
            ys = es if idx == 0 else ps
            xs2 = [x * 1e3 for x, y in zip(xs, ys) if y > 0]
            ys2 = [y for y in ys if y > 0]
            ax.loglog(xs2, ys2, marker=mk, label=name, ls="-" if "rtol" not in name else ":")
            if "rtol" not in name:
                for n, x, y in zip(ns, xs, ys):
                    if y > 0:
                        ax.annotate(str(n), (x * 1e3, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
        if idx == 0:
            for lev in LEVELS:
                ax.axhline(lev, color="0.8", lw=0.6, zorder=0)
        unc = cv[(0.02, "theta_stop")]["unc"] if idx == 0 else 100 * cv[(0.02, "period")]["unc"] / ref["period"]
        ymin = min(min(y for c in curves.values() for y in (c[2] if idx == 0 else c[3]) if y > 0), unc) / 3
        ax.set_ylim(ymin, ax.get_ylim()[1])
        ax.axhspan(ymin, unc, color="0.9", zorder=0)
        ax.text(ax.get_xlim()[0] * 1.1, unc * 0.9, "below the converged value's uncertainty", fontsize=7,
                color="0.4", va="top")
        ax.set_xlabel("CPU per simulated second [ms/s]")
        ax.set_ylabel(label)
        ax.set_title(f"Omega = 0.02 rad/s, W = 0.11 m, T = {WP_T} s (labels: N)", fontsize=9)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(png_dir, fname), dpi=110)
        plt.close(fig)

    # Omega_c
    L.append("### Omega_c per grid (projection stepper)\n")
    L.append(f"Made by `{cmd} omc report` on {DATE}.\n")
    L.append(f"From rest, T = {OMC_OFFSET}/Omega + {OMC_T} s, sampling 0.05 s; a run counts as avalanching when "
             f"the pile came to rest in the second half of the {OMC_T} s after the first release (last_stop > "
             f"{OMC_OFFSET}/Omega + {OMC_T // 2} s), the criterion of the cvode figures in docs/benchmarks.md. "
             f"Geometric bisection from [{OMC_LO}, {OMC_HI}] rad/s, {OMC_ITERS} probes.\n")
    L.append("| N | setting | Omega_c between [rad/s] | probes (Omega: last stop [s]; C: flows on for good, after a last stop if one is given) | CPU of the probes [s] |")
    L.append("|---|---|---|---|---|")
    for n, extra in omc_settings():
        br = omc_bracket(C, n, extra)
        if br is None:
            continue
        lo, hi, probes = br
        cpu = sum(C.db[" ".join(omc_args(n, o, extra))]["cpu"] for o, _, _ in probes)
        L.append(f"| {n} | {' '.join(extra) or 'order=2 cfl=0.4'} | {lo:.4g} and {hi:.4g} | " +
                 ", ".join(f"{o:.4g}: " + (f"{ls:.1f}" if av else "C" if ls < 0 else f"{ls:.1f} C")
                           for o, ls, av in probes) +
                 f" | {cpu:.3g} |")
    L.append("")
    tot = sum(r["cpu"] * len(r["cpus"]) for r in C.db.values())
    L.append(f"All the runs of this section: {tot / 60:.1f} CPU minutes.\n")
    head = ["# Accuracy and work-precision", "",
            "The avalanche statistics of the three integrators of the flowing regime (parameter `solver`: "
            "1 auto, the default; 2 projection; 3 cvode), measured against grid-converged values. "
            "The tables and plots of the first part are generated; the reading after them "
            "(tools/bench/accuracy/wp_notes.md) is written by hand and quotes them.", "",
            "## The study", ""]
    notes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "wp_notes.md")
    body = "\n".join(head + L) + "\n"
    if os.path.exists(notes):
        body += "\n" + open(notes).read()
    open(out_md, "w").write(body)
    print("\n".join(L))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("stages", nargs="*", default=["conv", "wp", "retime", "time", "omc", "report"])
    ap.add_argument("--force", action="store_true")
    ap.add_argument("--fine", action="store_true", help="add the N = 3200 level to the refinement")
    a = ap.parse_args()
    C = Cache(a.force)
    levels = CONV_N if a.fine else CONV_N[:-1]
    for st in a.stages:
        print(f"== {st}", flush=True)
        if st == "conv":
            stage_conv(C, levels)
        elif st == "wp":
            stage_wp(C)
        elif st == "retime":
            stage_retime(C)
        elif st == "time":
            stage_time(C)
        elif st == "omc":
            stage_omc(C)
        elif st == "report":
            report(C, os.path.join(TOP, "docs/accuracy.md"), os.path.join(TOP, "docs/accuracy"))


if __name__ == "__main__":
    sys.exit(main())
