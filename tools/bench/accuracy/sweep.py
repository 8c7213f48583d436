#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Error against run time of the cvode method (solver = 3): references, the sweep, Omega_c.

Its page renders into BUILD/accuracy/accuracy.md (with the plots in BUILD/accuracy/accuracy/);
docs/accuracy.md is made by wp_study.py and keeps a summary of this study's results as
measured at cc38eae. Its runs pin solver=3 (cvode) and pick CVODE's linear-solver variants
of src/study with drum_bench's variant=0..4.

Runs the production model through tools/bench/drum_bench (the benchmark's loop with an
input switch and theta(t) series), drum_bench itself for one cross-check, and the explicit
exact-Coulomb scheme tools/bench/explicit/explicit_ref, all as subprocesses that print one
key=value line. Every timed point is run `--reps` times (default 3) and the median CPU time
is kept (CPU time of the advance loop, measured inside the programs).

Usage (from the repository root, after `cmake -S . -B build && cmake --build build`):
    .venv/bin/python tools/bench/accuracy/sweep.py [--build build] [--jobs 2] [stage ...]
stages: refs sweep check cost omegac report (default: all, in that order; omegac includes the
fine-sampled diagnostics of the last active faces, also runnable alone as ocdiag). Results are
cached in BUILD/accuracy/runs.json (keyed by program and arguments), so `report` alone
re-renders the page and its plots without running anything; --force
reruns. --quick: a smoke version (coarse references, few points; writes to BUILD only).
"""
import argparse
import hashlib
import json
import math
import os
import statistics
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
DEG = 180.0 / math.pi

SCENES = {
    "s1": dict(title="(1) Omega = 0.01 rad/s, episodic avalanching", args=["Omega=0.01", "T=80"], cyc=True),
    "s2": dict(title="(2) Omega = 0.05 rad/s, avalanching", args=["Omega=0.05", "T=25"], cyc=True),
    "s3": dict(title="(3) Omega = 0.3 rad/s from rest, continuous flow", args=["Omega=0.3", "T=20", "tmean=10"],
               cyc=False),
    "s4": dict(title="(4) Omega switching 0.005 <-> 0.3 rad/s every 5 s",
               args=["Omega=0.005", "Omega2=0.3", "switch=5", "T=40", "tmean=20"], cyc=False),
    "s5": dict(title="(5) W = 0.017 m, Omega = 0.02 rad/s (relaxation into continuous flow)",
               args=["W=0.017", "Omega=0.02", "T=40", "tmean=20"], cyc=False),
}
REF = ["N=1600", "rtol=1e-10", "u_reg=1e-5"]
REF2 = ["N=800", "rtol=1e-10", "u_reg=1e-5"]
RTOLS = ["1e-3", "1e-4", "1e-5", "1e-6", "1e-7", "1e-8", "1e-9"]
NS = [24, 50, 100, 200, 400, 800, 1600]  # N must be even: 24 in place of 25
VARIANTS = {0: "BDF band (default)", 1: "BDF band + exact theta coupling", 2: "BDF GMRES, band-preconditioned",
            3: "Adams, fixed point", 4: "BDF band, natural order (plain)"}
VAR_RTOLS = ["1e-4", "1e-6", "1e-8"]
CFLS = ["0.5", "0.25", "0.125", "0.0625"]
UREGS = ["1e-3", "3e-4", "1e-4", "3e-5", "1e-5"]
LONG_RUN = 20.0  # CPU seconds beyond which a point is timed once (marked with a dagger)
MEASURES = [("theta20", "max abs theta err, t <= 20 s [deg]"), ("theta_stop", "theta_stop [deg]"),
            ("theta_stop1", "theta_stop, 1st avalanche [deg]"), ("theta_max", "theta_max [deg]"),
            ("period", "period [s]"), ("duration", "duration [s]"), ("flux", "mean flux (rel.)"),
            ("torque", "mean torque (rel.)")]


def parse_kv(line):
    out = {}
    for tok in line.split():
        if "=" in tok:
            k, v = tok.split("=", 1)
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = v
    return out


class Runner:
    def __init__(self, build, jobs, force, reps):
        self.build = build
        self.work = os.path.join(build, "accuracy")
        os.makedirs(os.path.join(self.work, "series"), exist_ok=True)
        self.bins = {"cvode": os.path.join(build, "tools/bench/drum_bench"),
                     "explicit": os.path.join(build, "tools/bench/explicit/explicit_ref"),
                     "bench": os.path.join(build, "tools/bench/drum_bench")}
        self.cache_path = os.path.join(self.work, "runs.json")
        self.cache = json.load(open(self.cache_path)) if os.path.exists(self.cache_path) else {}
        self.lock = threading.Lock()
        self.jobs, self.force, self.reps = jobs, force, reps

    def key(self, prog, args):
        return prog + " " + " ".join(args)

    def get(self, prog, args):
        return self.cache.get(self.key(prog, args))

    def run(self, prog, args, reps=None, timeout=900, series=True):
        reps = self.reps if reps is None else reps
        key = self.key(prog, args)
        with self.lock:
            rec = self.cache.get(key)
            if rec and not self.force and (not rec.get("ok") or len(rec["cpus"]) >= reps or
                                           (rec["cpus"] and rec["cpus"][0] > LONG_RUN)):
                return rec
        h = hashlib.sha1(key.encode()).hexdigest()[:16]
        spath = os.path.join(self.work, "series", h + ".txt")
        cmd = [self.bins[prog]] + list(args) + ([f"series={spath}"] if series and prog != "bench" else [])
        # the study is of the cvode method: the model's default integrator is auto
        if prog in ("cvode", "bench") and not any(a.startswith("solver=") for a in args):
            cmd.append("solver=3")
        cpus, kv, ok, err = [], None, True, ""
        t0 = time.time()
        for r in range(reps):
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
            except subprocess.TimeoutExpired:
                ok, err = False, f"timeout after {timeout} s"
                break
            lines = [ln for ln in p.stdout.splitlines() if "cpu=" in ln]
            if not lines:
                ok, err = False, (p.stderr.strip().splitlines() or ["no output"])[-1]
                break
            d = parse_kv(lines[-1])
            if r == 0:
                kv = d
                err = "; ".join(sorted(set(p.stderr.strip().splitlines())))[:300]
            elif kv and d.get("steps") != kv.get("steps"):
                err += " [steps differ between repeats]"
            cpus.append(d["cpu"])
            if d.get("status", 0) != 0:
                ok = False
                break
            if d["cpu"] > LONG_RUN:  # one repeat is enough to time a long run
                break
        rec = dict(prog=prog, args=list(args), kv=kv, cpus=cpus, cpu=statistics.median(cpus) if cpus else None,
                   ok=ok and kv is not None, stderr=err, series=spath if (series and prog != "bench") else None,
                   wall=time.time() - t0)
        with self.lock:
            self.cache[key] = rec
            tmp = self.cache_path + ".tmp"
            json.dump(self.cache, open(tmp, "w"), indent=0)
            os.replace(tmp, self.cache_path)
        print(f"  [{rec['wall']:7.1f} s] {key}: cpu={rec['cpu']} ok={rec['ok']} {err[:80]}", flush=True)
        return rec

    def run_many(self, jobs):
        """jobs: list of (prog, args, reps, timeout[, series])."""
        with ThreadPoolExecutor(self.jobs) as ex:
            futs = [ex.submit(self.run, *j) for j in jobs]
            return [f.result() for f in futs]


def load_series(rec):
    if not rec or not rec.get("series") or not os.path.exists(rec["series"]):
        return None
    a = np.loadtxt(rec["series"])
    ev = {"release": [], "stop": []}
    with open(rec["series"] + ".events") as f:
        for ln in f:
            k, t, th = ln.split()
            ev[k].append((float(t), float(th)))
    return a, ev


def errors(rec, ref, scene):
    """Error measures of rec against ref (both drum_bench/explicit_ref records)."""
    e = {}
    if not rec or not rec.get("ok") or not ref or not ref.get("ok"):
        return None
    sa, sr = load_series(rec), load_series(ref)
    a, r = sa[0], sr[0]
    n = min(len(a), len(r))
    m = (a[:n, 0] <= 20.0 + 1e-9)
    e["theta20"] = float(np.max(np.abs(a[:n, 1][m] - r[:n, 1][m]))) * DEG
    k, kr = rec["kv"], ref["kv"]
    e["cycles_match"] = k.get("cycles") == kr.get("cycles") and k.get("avalanches") == kr.get("avalanches")
    for q in ["theta_stop", "theta_stop1", "theta_max", "period", "duration"]:
        if q in k and q in kr:
            e[q] = abs(k[q] - kr[q])
    fk, tk = ("mean_flux_cyc", "mean_torque_cyc") if SCENES[scene]["cyc"] else ("mean_flux", "mean_torque")
    if fk in k and fk in kr:
        e["flux"] = abs(k[fk] / kr[fk] - 1.0)
        e["torque"] = abs(k[tk] / kr[tk] - 1.0)
    return e


def diff_stats(ka, kb):
    """Differences of the statistics between two key=value records (no series)."""
    out = {}
    for q in ["theta_stop", "theta_stop1", "theta_max", "theta_min", "period", "duration", "mean_flux_ratio"]:
        if q in ka and q in kb:
            out[q] = ka[q] - kb[q]
    return out


# ----------------------------------------------------------------------------- stages

def plan(quick):
    p = {}
    p["ref"] = REF if not quick else ["N=200", "rtol=1e-8", "u_reg=1e-5"]
    p["ref2"] = REF2 if not quick else ["N=100", "rtol=1e-8", "u_reg=1e-5"]
    p["ref3"] = ["N=3200", "rtol=1e-10", "u_reg=1e-5"] if not quick else ["N=400", "rtol=1e-8", "u_reg=1e-5"]
    p["ref3_scenes"] = ["s1", "s2"] if not quick else []
    p["rtols"] = RTOLS if not quick else ["1e-4", "1e-6"]
    p["ns"] = NS if not quick else [50, 100]
    p["var_rtols"] = VAR_RTOLS if not quick else ["1e-6"]
    p["cfls"] = CFLS if not quick else ["0.5", "0.25"]
    p["uregs"] = UREGS if not quick else ["1e-4", "1e-5"]
    p["scenes"] = list(SCENES) if not quick else ["s2", "s3"]
    p["oc_ns"] = [100, 200, 400, 800, 1600] if not quick else [100]
    p["oc_ex_ns"] = [100, 200, 400, 800] if not quick else [100]
    p["oc_uregs"] = ["1e-3", "3e-4", "1e-4", "3e-5", "1e-5"] if not quick else ["1e-4"]
    p["oc_iter"] = 6 if not quick else 3
    p["oc_bracket"] = (0.06, 0.3)
    return p


def solver_variants(R):
    """The variants this build has (DRUM_P_solver's range), default first."""
    out = [0]
    for v in sorted(VARIANTS)[1:]:
        p = subprocess.run([R.bins["cvode"], "T=0.01", "solver=3", f"variant={v}"], capture_output=True, text=True)
        if "cpu=" in p.stdout:
            out.append(v)
    return out


def stage_refs(R, P):
    jobs = []
    for s in P["scenes"]:
        a = SCENES[s]["args"]
        jobs.append(("cvode", a + P["ref"], 1, 7200))
        jobs.append(("cvode", a + P["ref2"], 1, 7200))
        # the same semi-discretisation at tight tolerance: the temporal part of the error
        jobs.append(("cvode", a + ["N=200", "rtol=1e-10"], 1, 3600))
        if s in P["ref3_scenes"]:  # one finer level, to see what the reference itself is worth
            jobs.append(("cvode", a + P["ref3"], 1, 7200))
    jobs.sort(key=lambda j: -grid(j[1]))  # the long ones first, so that the workers stay busy
    R.run_many(jobs)


def grid(args):
    return sum(int(x[2:]) for x in args if x.startswith("N="))


def sweep_jobs(R, P):
    jobs = []
    var = solver_variants(R)
    for s in P["scenes"]:
        a = SCENES[s]["args"]
        for rt in P["rtols"]:
            jobs.append(("cvode", a + ["N=200", f"rtol={rt}"], None, 900))
        for n in P["ns"]:
            jobs.append(("cvode", a + [f"N={n}", "rtol=1e-6"], None, 900))
        for v in var[1:]:
            for rt in P["var_rtols"]:
                jobs.append(("cvode", a + ["N=200", f"rtol={rt}", "solver=3", f"variant={v}"], None, 300))
        for n in P["ns"]:
            jobs.append(("explicit", a + [f"N={n}", "cfl=0.5"], None, 900))
        for c in P["cfls"]:
            jobs.append(("explicit", a + ["N=200", f"cfl={c}"], None, 900))
        for u in P["uregs"]:
            jobs.append(("cvode", a + ["N=200", "rtol=1e-9", f"u_reg={u}"], None, 900))
    return jobs, var


def stage_sweep(R, P):
    jobs, _ = sweep_jobs(R, P)
    jobs.sort(key=lambda j: -grid(j[1]))
    R.run_many(jobs)


def stage_check(R, P):
    """drum_bench itself against explicit_ref at N = 200 (the cross-check), and the
    explicit scheme at the reference grid."""
    jobs = []
    for s in ["s1", "s2"]:
        a = [x for x in SCENES[s]["args"]]
        jobs.append(("bench", a + ["N=200"], 1, 600))
        jobs.append(("explicit", a + ["N=1600", "cfl=0.5"], 1, 3600))
        jobs.append(("explicit", a + ["N=1600", "cfl=0.25"], 1, 3600))
    R.run_many(jobs)


COST_T = [5, 10, 20, 40, 80]


def stage_cost(R, P):
    jobs = [("cvode", ["Omega=0", "T=1e6", "h=1"], None, 60, False),
            ("explicit", ["Omega=0", "T=1e6", "h=1"], None, 60, False)]
    for T in COST_T:
        jobs.append(("cvode", ["Omega=0.05", f"T={T}", "N=200"], None, 600, False))
    R.run_many(jobs)


def omega_c(R, prog, extra, lo, hi, iters):
    """Bisection (geometric) for the lowest rate at which the flow no longer stops in the
    second half of a 120 s run after the first release (the criterion of docs/accuracy.md)."""
    probes = []
    for _ in range(iters):
        mid = math.sqrt(lo * hi)
        T = 0.0873 / mid + 120.0
        rec = R.run(prog, oc_args(mid, extra), 1, 3600, False)
        last = rec["kv"]["last_stop"] if rec["ok"] else float("nan")
        cont = last <= T - 60.0
        probes.append((mid, last, cont, rec["cpu"]))
        if cont:
            hi = mid
        else:
            lo = mid
    return lo, hi, probes


def oc_args(mid, extra):
    T = 0.0873 / mid + 120.0
    return [f"Omega={mid:.6g}", f"T={T:.6g}", "h=0.05", "diag=1", f"tmean={T - 60.0:.6g}"] + extra


def oc_tasks(P):
    t = [("cvode", [f"N={n}"]) for n in P["oc_ns"]]
    t += [("cvode", ["N=200", f"u_reg={u}"]) for u in P["oc_uregs"] if u != "1e-4"]
    t += [("explicit", [f"N={n}"]) for n in P["oc_ex_ns"]]
    t += [("cvode", ["N=200", "rtol=1e-8"]), ("explicit", ["N=200", "cfl=0.25"]), ("explicit", ["N=200", "cfl=0.125"])]
    return t


OCDIAG = [("cvode", ["N=200"]), ("cvode", ["N=800"]), ("cvode", ["N=1600"]), ("cvode", ["N=200", "u_reg=1e-5"]),
          ("explicit", ["N=200"]), ("explicit", ["N=800"])]


def ocdiag_args(w, extra):
    return [f"Omega={w:.6g}", f"T={0.0873 / w + 30:.6g}", "h=0.002", "diag=1", "tmean=0"] + extra


def ocdiag_points(R, P):
    """(prog, extra, highest avalanching probe) for the OCDIAG settings whose bisection is cached."""
    out = []
    for prog, extra in OCDIAG:
        if [prog, extra] not in [[p, e] for p, e in oc_tasks(P)]:
            continue
        (lo, hi), below = P["oc_bracket"], []
        for _ in range(P["oc_iter"]):
            mid = math.sqrt(lo * hi)
            r = R.get(prog, oc_args(mid, extra))
            if not r:
                break
            T = 0.0873 / mid + 120.0
            if r["kv"]["last_stop"] <= T - 60.0:
                hi = mid
            else:
                lo = mid
                below.append(mid)
        if below:
            out.append((prog, extra, max(below)))
    return out


def stage_ocdiag(R, P):
    R.run_many([(prog, ocdiag_args(w, extra), 1, 3600, False) for prog, extra, w in ocdiag_points(R, P)])


def stage_omegac(R, P):
    tasks = oc_tasks(P)
    with ThreadPoolExecutor(R.jobs) as ex:
        futs = [ex.submit(omega_c, R, prog, extra, *P["oc_bracket"], P["oc_iter"]) for prog, extra in tasks]
        res = [f.result() for f in futs]
    return res


# ----------------------------------------------------------------------------- report

def fmt(x, p=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if x == 0:
        return "0"
    return f"{x:.{p}g}" if abs(x) >= 1e-3 and abs(x) < 1e4 else f"{x:.{p - 1}e}"


def slope(xs, ys):
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    m = (ys > 0) & np.isfinite(ys)
    if m.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(xs[m]), np.log(ys[m]), 1)[0])


def report(R, P, out_md, out_png, cmdline):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out_png, exist_ok=True)
    _, var = sweep_jobs(R, P)
    L = []
    w = L.append
    refs = {s: R.get("cvode", SCENES[s]["args"] + P["ref"]) for s in P["scenes"]}
    refs2 = {s: R.get("cvode", SCENES[s]["args"] + P["ref2"]) for s in P["scenes"]}
    tref = {s: R.get("cvode", SCENES[s]["args"] + ["N=200", "rtol=1e-10"]) for s in P["scenes"]}

    def rows_for(s):
        a = SCENES[s]["args"]
        rows = []
        for rt in P["rtols"]:
            rows.append(("rtol", f"BDF band, N=200, rtol={rt}", R.get("cvode", a + ["N=200", f"rtol={rt}"]), float(rt)))
        for n in P["ns"]:
            rows.append(("N", f"BDF band, N={n}, rtol=1e-6", R.get("cvode", a + [f"N={n}", "rtol=1e-6"]), n))
        for v in var[1:]:
            for rt in P["var_rtols"]:
                rows.append((f"v{v}", f"{VARIANTS[v]}, N=200, rtol={rt}",
                             R.get("cvode", a + ["N=200", f"rtol={rt}", "solver=3", f"variant={v}"]), float(rt)))
        for n in P["ns"]:
            rows.append(("exN", f"explicit, N={n}, cfl=0.5", R.get("explicit", a + [f"N={n}", "cfl=0.5"]), n))
        for c in P["cfls"]:
            rows.append(("excfl", f"explicit, N=200, cfl={c}", R.get("explicit", a + ["N=200", f"cfl={c}"]), float(c)))
        for u in P["uregs"]:
            rows.append(("ureg", f"BDF band, N=200, rtol=1e-9, u_reg={u}",
                         R.get("cvode", a + ["N=200", "rtol=1e-9", f"u_reg={u}"]), float(u)))
        return rows

    w("# Error against run time\n")
    w("Generated by `tools/bench/accuracy/sweep.py`; every number below comes from the runs "
      "that command makes. To regenerate:\n")
    w("```\ncmake -S . -B build && cmake --build build\n" + cmdline + "\n```\n")
    if R.commit:
        w(f"Measured at commit `{R.commit}` (src/ and include/ of that commit, with the tools of this folder).\n")
    w("The raw key=value lines and the theta(t) series are cached in `build/accuracy/` (`runs.json`); "
      "`sweep.py report` re-renders this page from the cache. CPU times are the CPU time of the advance loop "
      f"(measured inside the programs), the median of {R.reps} repeats, on this machine with two cores shared "
      "with other work (two runs at a time).\n")
    w("## Programs and scenes\n")
    w("- `drum_bench` (tools/bench/drum_bench.c): the production model through `drum.h`, on the benchmark's loop "
      "(sampling step h = 0.01 s, statistics over the whole cycles after the first), with an input that switches "
      "every `switch` seconds and theta, flux and torque written on the sampling grid. The cross-check section "
      "compares its avalanche statistics with explicit_ref's.")
    w("- `explicit_ref` (tools/bench/explicit/explicit_ref.c): the same semi-discrete model (same grid, same pile "
      "frame, M2 = sum x_i^2 dx) by a fixed-step explicit scheme with exact per-face Coulomb stick-slip projection "
      "and the unregularised D(U); no CVODE, no threshold. dt from the wave-speed bound at CFL `cfl` "
      "(first order in time). Its header comment states the scheme.\n")
    w("| scene | arguments |\n|---|---|")
    for s in P["scenes"]:
        w(f"| {SCENES[s]['title']} | `{' '.join(SCENES[s]['args'])}` |")
    w("")
    w("Error measures, each against the reference of its scene: `theta20` = max over the 0.01 s grid, t <= 20 s, "
      "of abs(theta - theta_ref) [deg]; `theta_stop`, `theta_max`, `period`, `duration`: means over the whole cycles "
      "after the first (drum_bench's definition), abs difference [deg, s]; `theta_stop1`: the first avalanche's "
      "(from the flat pile); `flux`, `torque`: relative error of the time means (over the whole cycles in scenes 1 "
      "and 2, over [tmean, T] otherwise; trapezoid rule on the grid). theta_max is the larger of the sampled maximum "
      "and the release angle: the overshoot after a release lasts milliseconds and is seen only through the "
      "samples. A `*` after the CPU time: the run had a different number of releases or cycles than the reference, "
      "so its cycle statistics average other cycles. A `†`: timed once (its first run took more than "
      f"{LONG_RUN:.0f} s CPU).\n")

    # ---- references
    w("## References and their convergence\n")
    w(f"Reference: `{' '.join(P['ref'])}` (the FMU's own solver, BDF band). Next coarser: `{' '.join(P['ref2'])}`. "
      "Same-grid tight solution (the temporal part of the N = 200 errors): `N=200 rtol=1e-10` (u_reg default 1e-4).\n")
    w("| scene | ref CPU [s] | steps | rhs | jac | avalanches | cycles | theta_stop [deg] | period [s] | duration [s] | "
      "mean flux ratio | ref - coarser: theta20 | theta_stop | theta_stop1 | period | duration | flux | torque |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in P["scenes"]:
        r, r2 = refs[s], refs2[s]
        if not r or not r.get("ok"):
            w(f"| {s} | failed: {r and r.get('stderr')} |" + " |" * 16)
            continue
        k = r["kv"]
        e = errors(r2, r, s) or {}
        w(f"| {s} | {fmt(r['cpu'])} | {k['steps']:.0f} | {k['rhs']:.0f} | {k['jac']:.0f} | {k['avalanches']:.0f} | "
          f"{k['cycles']:.0f} | {fmt(k.get('theta_stop'), 9)} | {fmt(k.get('period'), 9)} | {fmt(k.get('duration'), 7)} | "
          f"{fmt(k.get('mean_flux_ratio'), 7)} | {fmt(e.get('theta20'))} | {fmt(e.get('theta_stop'))} | "
          f"{fmt(e.get('theta_stop1'))} | {fmt(e.get('period'))} | {fmt(e.get('duration'))} | {fmt(e.get('flux'))} | "
          f"{fmt(e.get('torque'))} |")
    w("")

    for s in P["ref3_scenes"]:
        r3 = R.get("cvode", SCENES[s]["args"] + P["ref3"])
        if r3 and r3.get("ok") and refs[s] and refs[s].get("ok"):
            e = errors(refs[s], r3, s) or {}
            e2 = errors(refs2[s], r3, s) or {}
            w(f"- {s}: one level finer, `{' '.join(P['ref3'])}` (CPU {fmt(r3['cpu'])} s, {r3['kv']['steps']:.0f} steps): "
              f"reference minus it: theta20 {fmt(e.get('theta20'))} deg, theta_stop {fmt(e.get('theta_stop'))} deg, "
              f"theta_stop1 {fmt(e.get('theta_stop1'))} deg, period {fmt(e.get('period'))} s, duration "
              f"{fmt(e.get('duration'))} s, flux {fmt(e.get('flux'))}, torque {fmt(e.get('torque'))}; the N = 800 "
              f"level minus it: theta_stop {fmt(e2.get('theta_stop'))} deg, period {fmt(e2.get('period'))} s.")
    w("")

    # ---- tables per scene
    w("## Tables\n")
    allrows = {}
    for s in P["scenes"]:
        rows = rows_for(s)
        allrows[s] = rows
        w(f"### {SCENES[s]['title']}\n")
        w("| setting | CPU [s] | steps | rhs | jac | " + " | ".join(m for m, _ in MEASURES) + " |")
        w("|---|---|---|---|---|" + "---|" * len(MEASURES))
        seen = set()
        for kind, label, rec, _x in rows:
            if rec is None or id(rec) in seen:
                continue
            seen.add(id(rec))
            if not rec.get("ok"):
                w(f"| {label} | failed: {rec.get('stderr', '')[:60]} |" + " |" * (3 + len(MEASURES)))
                continue
            e = errors(rec, refs[s], s) or {}
            k = rec["kv"]
            star = ("" if e.get("cycles_match", True) else "*") + ("" if len(rec["cpus"]) >= R.reps else "†")
            w(f"| {label} | {fmt(rec['cpu'])}{star} | {k['steps']:.0f} | {k['rhs']:.0f} | {k['jac']:.0f} | " +
              " | ".join(fmt(e.get(m)) for m, _ in MEASURES) + " |")
        w("")

    # ---- work-precision plots
    styles = {"rtol": ("BDF band, N=200, rtol 1e-3..1e-9", "o-"), "N": ("BDF band, rtol=1e-6, N 24..1600", "s-"),
              "v1": (VARIANTS[1] + ", N=200", "^--"), "v2": (VARIANTS[2] + ", N=200", "v--"),
              "v3": (VARIANTS[3] + ", N=200", "d--"), "v4": (VARIANTS[4] + ", N=200", "<--"), "exN": ("explicit, cfl=0.5, N 24..1600", "x-"),
              "excfl": ("explicit, N=200, cfl 1/2..1/16", "+-"), "ureg": ("BDF, N=200, rtol 1e-9, u_reg 1e-3..1e-5", "*:")}
    for meas, mlabel in [("theta20", "max |theta error|, t <= 20 s [deg]"), ("theta_stop", "theta_stop error [deg]"),
                         ("period", "period error [s]"), ("flux", "relative error of mean flux")]:
        scs = [s for s in P["scenes"] if meas not in ("theta_stop", "period") or SCENES[s]["cyc"]]
        fig, axs = plt.subplots(1, len(scs), figsize=(4.2 * len(scs), 4.0), squeeze=False)
        for ax, s in zip(axs[0], scs):
            for kind, (lab, st) in styles.items():
                pts = [(r["cpu"], (errors(r, refs[s], s) or {}).get(meas)) for kd, _l, r, _x in allrows[s]
                       if kd == kind and r and r.get("ok")]
                pts = [(c, e) for c, e in pts if e is not None and e > 0 and c and c > 0]
                if pts:
                    ax.loglog(*zip(*pts), st, label=lab, ms=4)
            ax.set_title(SCENES[s]["title"], fontsize=8)
            ax.set_xlabel("CPU [s]")
            ax.grid(True, which="both", alpha=0.3)
        axs[0][0].set_ylabel(mlabel)
        h_, l_ = axs[0][0].get_legend_handles_labels()
        axs[0][0].legend(h_, l_, fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(out_png, f"wp_{meas}.png"), dpi=110)
        plt.close(fig)
    w("## Work-precision plots\n")
    w("Error against CPU time, log-log, one panel per scene. Each line is one of the sweeps of the tables.\n")
    for meas in ["theta20", "theta_stop", "period", "flux"]:
        w(f"![{meas}](accuracy/wp_{meas}.png)\n")

    # ---- orders
    w("## Measured order of convergence\n")
    w("Slopes of log(error) against log(parameter), least squares. Space: error against N (order p means error ~ "
      "N^-p), from N = 50 to 800 against the reference, and from the successive differences q(N) - q(2N) at "
      "N = 50..800, which do not see the reference's different u_reg. Time: error against rtol at N = 200, "
      "measured against the same-grid solution at rtol 1e-10 (so the spatial error drops out); the explicit scheme "
      "against its own cfl. Regularisation: the N = 200 rtol 1e-9 runs against u_reg, measured against the same run at the smallest u_reg "
      "(1e-5).\n")
    w("| scene | measure | space p (vs ref) | space p (successive) | time: slope vs rtol | explicit: p in dt | "
      "explicit: space p (vs ref) | u_reg: slope |")
    w("|---|---|---|---|---|---|---|---|")
    order_rows = []
    for s in P["scenes"]:
        rows = allrows[s]
        for meas in ["theta20", "theta_stop", "period", "duration", "flux"]:
            def series(kind, against=None, key=None):
                xs, ys = [], []
                for kd, _l, r, x in rows:
                    if kd != kind or not r or not r.get("ok"):
                        continue
                    e = errors(r, against or refs[s], s) or {}
                    if e.get(meas) is not None:
                        xs.append(x)
                        ys.append(e[meas])
                return xs, ys
            xs, ys = series("N")
            sel = [(x, y) for x, y in zip(xs, ys) if 50 <= x <= 800]
            p_ref = -slope(*zip(*sel)) if len(sel) >= 2 else float("nan")
            # successive differences
            byN = {x: r for kd, _l, r, x in rows if kd == "N" and r and r.get("ok")}
            sx, sy = [], []
            for n in [50, 100, 200, 400, 800]:
                if n in byN and 2 * n in byN:
                    e = errors(byN[n], byN[2 * n], s) or {}
                    if e.get(meas) is not None:
                        sx.append(n)
                        sy.append(e[meas])
            p_succ = -slope(sx, sy)
            xt, yt = series("rtol", tref[s])
            p_t = slope(xt, yt)
            # explicit in dt: successive differences over cfl
            byc = {x: r for kd, _l, r, x in rows if kd == "excfl" and r and r.get("ok")}
            cx, cy = [], []
            for c in sorted(byc):
                if c * 2 in byc:
                    e = errors(byc[c * 2], byc[c], s) or {}
                    if e.get(meas) is not None:
                        cx.append(c * 2)
                        cy.append(e[meas])
            p_dt = slope(cx, cy)
            xe, ye = series("exN")
            sel = [(x, y) for x, y in zip(xe, ye) if 50 <= x <= 800]
            p_ex = -slope(*zip(*sel)) if len(sel) >= 2 else float("nan")
            ureg_ref = R.get("cvode", SCENES[s]["args"] + ["N=200", "rtol=1e-9", f"u_reg={P['uregs'][-1]}"])
            xu, yu = series("ureg", ureg_ref)
            p_u = slope(xu, yu)
            order_rows.append((s, meas, p_ref, p_succ, p_t, p_dt, p_ex, p_u))
            if meas in ("theta_stop", "period", "duration") and not SCENES[s]["cyc"] and s != "s4":
                continue
            w(f"| {s} | {meas} | {fmt(p_ref, 2)} | {fmt(p_succ, 2)} | {fmt(p_t, 2)} | {fmt(p_dt, 2)} | {fmt(p_ex, 2)} | "
              f"{fmt(p_u, 2)} |")
    w("")

    w("Errors at N = 200 against the same grid at rtol 1e-10 (the temporal part; u_reg 1e-4), and of the N = 200 "
      "rtol 1e-9 runs against the same run at u_reg = 1e-5 (the regularisation part):\n")
    tm = ["theta20", "theta_stop", "period", "duration"]
    w("| scene | setting | " + " | ".join(tm) + " |\n|---|---|" + "---|" * len(tm))
    for s in P["scenes"]:
        ureg_ref = R.get("cvode", SCENES[s]["args"] + ["N=200", "rtol=1e-9", f"u_reg={P['uregs'][-1]}"])
        for kd, lab, r, x in allrows[s]:
            if kd not in ("rtol", "ureg") or not r or not r.get("ok"):
                continue
            if kd == "ureg" and x == float(P["uregs"][-1]):
                continue
            e = errors(r, tref[s] if kd == "rtol" else ureg_ref, s) or {}
            w(f"| {s} | {lab} | " + " | ".join(fmt(e.get(m)) for m in tm) + " |")
    w("")

    # convergence plot: error vs N
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    def theta20_series(s, kind, ref):
        pts = []
        for kd, _l, r, x in allrows[s]:
            if kd == kind and r and r.get("ok"):
                e = errors(r, ref, s) or {}
                if e.get("theta20"):
                    pts.append((x, e["theta20"]))
        return pts

    for s in P["scenes"]:
        for ax, kind, ref in ((axs[0], "N", refs[s]), (axs[1], "rtol", tref[s])):
            pts = theta20_series(s, kind, ref)
            if pts:
                ax.loglog([x for x, _ in pts], [y for _, y in pts], "o-", label=s)
    axs[0].set_xlabel("N (rtol 1e-6)")
    axs[0].set_ylabel("max |theta error|, t <= 20 s [deg], vs reference")
    axs[1].set_xlabel("rtol (N = 200)")
    axs[1].set_ylabel("max |theta error| vs N=200 rtol=1e-10 [deg]")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_png, "convergence.png"), dpi=110)
    plt.close(fig)
    w("![convergence](accuracy/convergence.png)\n")

    # ---- cross-check explicit vs drum_bench
    w("## Cross-check: explicit_ref against drum_bench\n")
    w("drum_bench (production, N = 200, defaults) against explicit_ref at N = 200 with cfl = 0.5 .. 1/16 and its "
      "first-order extrapolation to dt -> 0 (2 q(cfl/2) - q(cfl) from the two smallest cfl), and both codes at "
      "N = 1600. Statistics as drum_bench prints them (cycle means). The explicit limit is the same semi-discrete "
      "model with u_reg = 0: what the production solver tends to as rtol and u_reg shrink at fixed N.\n")
    w("| scene | run | theta_stop [deg] | theta_min [deg] | period [s] | duration [s] | mean_flux_ratio | CPU [s] | "
      "max abs mass [m2] | max abs moment [m3] |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    xcheck = {}
    for s in ["s1", "s2"]:
        if s not in P["scenes"]:
            continue
        a = SCENES[s]["args"]
        runs = [("drum_bench N=200", R.get("bench", a + ["N=200"]))]
        runs += [(f"drum_bench N=200 rtol=1e-9 u_reg={u}", R.get("cvode", a + ["N=200", "rtol=1e-9", f"u_reg={u}"]))
                 for u in ["1e-4", "1e-5"]]
        runs += [(f"explicit N=200 cfl={c}", R.get("explicit", a + ["N=200", f"cfl={c}"])) for c in P["cfls"]]
        runs += [("reference (drum_bench N=1600)", refs[s]),
                 ("explicit N=1600 cfl=0.5", R.get("explicit", a + ["N=1600", "cfl=0.5"])),
                 ("explicit N=1600 cfl=0.25", R.get("explicit", a + ["N=1600", "cfl=0.25"]))]
        c_small = [R.get("explicit", a + ["N=200", f"cfl={c}"]) for c in P["cfls"][-2:]]
        ext = None
        if all(r and r.get("ok") for r in c_small):
            ext = {q: 2 * c_small[1]["kv"][q] - c_small[0]["kv"][q]
                   for q in ["theta_stop", "theta_min", "period", "duration", "mean_flux_ratio"] if q in c_small[0]["kv"]}
        xcheck[s] = (runs, ext)
        for lab, r in runs:
            if not r or not r.get("ok"):
                continue
            k = r["kv"]
            w(f"| {s} | {lab} | {fmt(k.get('theta_stop'), 8)} | {fmt(k.get('theta_min'), 8)} | {fmt(k.get('period'), 8)} | "
              f"{fmt(k.get('duration'), 6)} | {fmt(k.get('mean_flux_ratio'), 6)} | {fmt(r['cpu'])} | "
              f"{fmt(abs(k.get('mass', 0)), 2)} | {fmt(abs(k.get('moment', 0)), 2)} |")
        if ext:
            w(f"| {s} | explicit N=200, extrapolated dt -> 0 | {fmt(ext.get('theta_stop'), 8)} | "
              f"{fmt(ext.get('theta_min'), 8)} | {fmt(ext.get('period'), 8)} | {fmt(ext.get('duration'), 6)} | "
              f"{fmt(ext.get('mean_flux_ratio'), 6)} | | | |")
        b = R.get("bench", a + ["N=200"])
        if b and b.get("ok") and ext:
            d = {q: b["kv"][q] - ext[q] for q in ext if q in b["kv"]}
            w(f"| {s} | drum_bench - explicit limit | {fmt(d.get('theta_stop'), 3)} | {fmt(d.get('theta_min'), 3)} | "
              f"{fmt(d.get('period'), 3)} | {fmt(d.get('duration'), 3)} | | | | |")
    w("")
    w("(mass and moment are the values at the end of the run, printed by the programs; drum_bench prints theta_stop "
      "with 5 decimals.)\n")

    # ---- explicit_ref's own checks
    w("### explicit_ref: invariants and mean flux\n")
    w("integral(h dx) and integral(x h dx) at the end of each run (both 0 to round-off, docs/model.md fact 2), and the time "
      "mean of the flux at x = 0 against Omega R^2/2 (facts 3 and 4): over the whole cycles in scenes 1 and 2 "
      "(drum_bench's mean_flux_ratio, rectangle rule), over [tmean, T] otherwise, against the mean Omega of that "
      "window (scene 4: the window holds two whole switching periods; scene 5 still relaxes).\n")
    w("| scene | run | mass [m2] | moment [m3] | mean flux / (Omega R^2/2) |\n|---|---|---|---|---|")
    for s in P["scenes"]:
        a = SCENES[s]["args"]
        for lab, r in [("explicit N=200 cfl=0.5", R.get("explicit", a + ["N=200", "cfl=0.5"])),
                       ("explicit N=1600 cfl=0.5", R.get("explicit", a + ["N=1600", "cfl=0.5"])),
                       ("reference", refs[s])]:
            if not r or not r.get("ok"):
                continue
            k = r["kv"]
            if SCENES[s]["cyc"]:
                ratio = k.get("mean_flux_ratio")
            else:
                wbar = 0.5 * (k["Omega"] + k["Omega2"]) if k.get("switch", 0) > 0 else k["Omega"]
                ratio = k["mean_flux"] / (0.5 * wbar * 0.144 ** 2)
            w(f"| {s} | {lab} | {k['mass']:.2e} | {k['moment']:.2e} | {fmt(ratio, 7)} |")
    w("")

    # ---- cost model
    w("## Cost model\n")
    w("CPU seconds per simulated second against N (the N sweep at rtol 1e-6, and explicit at cfl 0.5), per scene; "
      "and CPU against the number of avalanches (scene 2's rate, N = 200, T = " + ", ".join(map(str, COST_T)) +
      " s). At rest nothing is integrated: `Omega=0 T=1e6`.\n")
    w("| N | " + " | ".join(f"{s} BDF [CPU s / s]" for s in P["scenes"]) + " | " +
      " | ".join(f"{s} explicit" for s in P["scenes"]) + " |")
    w("|---|" + "---|" * (2 * len(P["scenes"])))
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    for n in P["ns"]:
        cells = []
        for prog in ["cvode", "explicit"]:
            for s in P["scenes"]:
                a = SCENES[s]["args"]
                r = R.get(prog, a + [f"N={n}", "rtol=1e-6"] if prog == "cvode" else a + [f"N={n}", "cfl=0.5"])
                cells.append(fmt(r["cpu"] / r["kv"]["T"]) if r and r.get("ok") else "-")
        w(f"| {n} | " + " | ".join(cells) + " |")
    for prog, st in [("cvode", "o-"), ("explicit", "x--")]:
        for s in P["scenes"]:
            a = SCENES[s]["args"]
            xs, ys = [], []
            for n in P["ns"]:
                r = R.get(prog, a + [f"N={n}", "rtol=1e-6"] if prog == "cvode" else a + [f"N={n}", "cfl=0.5"])
                if r and r.get("ok"):
                    xs.append(n)
                    ys.append(r["cpu"] / r["kv"]["T"])
            if xs:
                axs[0].loglog(xs, ys, st, label=f"{s} {'BDF' if prog == 'cvode' else 'explicit'}", ms=4)
    nn = np.array([24, 1600.0])
    axs[0].loglog(nn, 2e-4 * nn / 24, "k:", label="slope 1")
    axs[0].set_xlabel("N")
    axs[0].set_ylabel("CPU s per simulated s")
    axs[0].legend(fontsize=6, ncol=2)
    axs[0].grid(True, which="both", alpha=0.3)
    w("")
    w("Slopes of log(CPU per simulated second) against log(N), N = 100..1600:\n")
    w("| scene | BDF band | explicit |\n|---|---|---|")
    for s in P["scenes"]:
        a = SCENES[s]["args"]
        sl = []
        for prog in ["cvode", "explicit"]:
            xs, ys = [], []
            for n in P["ns"]:
                if n < 100:
                    continue
                r = R.get(prog, a + [f"N={n}", "rtol=1e-6"] if prog == "cvode" else a + [f"N={n}", "cfl=0.5"])
                if r and r.get("ok"):
                    xs.append(n)
                    ys.append(r["cpu"])
            sl.append(slope(xs, ys))
        w(f"| {s} | {fmt(sl[0], 2)} | {fmt(sl[1], 2)} |")
    w("")
    av, cp = [], []
    w("| T [s] | avalanches | CPU [s] | steps | CPU per avalanche [s] |\n|---|---|---|---|---|")
    for T in COST_T:
        r = R.get("cvode", ["Omega=0.05", f"T={T}", "N=200"])
        if r and r.get("ok"):
            k = r["kv"]
            av.append(k["avalanches"])
            cp.append(r["cpu"])
            w(f"| {T} | {k['avalanches']:.0f} | {fmt(r['cpu'])} | {k['steps']:.0f} | "
              f"{fmt(r['cpu'] / max(k['avalanches'], 1))} |")
    if len(av) >= 2:
        b, a0 = np.polyfit(av, cp, 1)
        w(f"\nLeast-squares fit: CPU = {fmt(a0)} s + {fmt(b)} s per avalanche.\n")
        axs[1].plot(av, cp, "o-")
        axs[1].set_xlabel("avalanches (Omega = 0.05, N = 200)")
        axs[1].set_ylabel("CPU [s]")
        axs[1].grid(True, alpha=0.3)
    for prog in ["cvode", "explicit"]:
        r = R.get(prog, ["Omega=0", "T=1e6", "h=1"])
        if r and r.get("ok"):
            w(f"- `{'drum_bench' if prog == 'cvode' else 'explicit_ref'} Omega=0 T=1e6 h=1` (10^6 communication steps "
              f"at rest): CPU {fmt(r['cpu'])} s, steps {r['kv']['steps']:.0f}, rhs {r['kv']['rhs']:.0f}.")
    w("")
    fig.tight_layout()
    fig.savefig(os.path.join(out_png, "cost.png"), dpi=110)
    plt.close(fig)
    w("![cost](accuracy/cost.png)\n")

    # ---- Omega_c
    w("## Omega_c per grid and per regularisation\n")
    w("Criterion: the lowest rate at which the flow no longer stops in the second half "
      f"of a run of 120 s after the first release (T = 0.0873/Omega + 120 s, sampling h = 0.05 s); geometric "
      f"bisection in [{P['oc_bracket'][0]}, {P['oc_bracket'][1]}] rad/s, {P['oc_iter']} probes. BDF band at "
      "rtol 1e-6 and u_reg 1e-4, explicit at cfl 0.5, unless the setting says otherwise. `last stop` is the time of the last stop of the "
      "probe nearest Omega_c from below.\n")
    w("| method | setting | Omega_c in [rad/s] | probes (Omega: last stop [s], C = continuous) | CPU of all probes [s] |")
    w("|---|---|---|---|---|")
    ocres, diag = [], []
    for prog, extra in oc_tasks(P):
        (lo, hi), probes = P["oc_bracket"], []
        for _ in range(P["oc_iter"]):
            mid = math.sqrt(lo * hi)
            T = 0.0873 / mid + 120.0
            r = R.get(prog, oc_args(mid, extra))
            if not r:
                break
            last = r["kv"]["last_stop"] if r.get("ok") else float("nan")
            cont = last <= T - 60.0
            probes.append((mid, last, cont, r["cpu"] or 0))
            if cont:
                hi = mid
            else:
                lo = mid
        if not probes:
            continue
        ocres.append((prog, extra, lo, hi))
        desc = ", ".join(f"{m:.4g}: {'C' if c else fmt(l, 4)}" for m, l, c, _ in probes)
        lab = "BDF band" if prog == "cvode" else "explicit, exact Coulomb"
        w(f"| {lab} | {' '.join(extra)} | [{lo:.4g}, {hi:.4g}] | {desc} | {fmt(sum(p[3] for p in probes))} |")
        below = [p for p in probes if not p[2]]
        above = [p for p in probes if p[2]]
        kb = R.get(prog, oc_args(max(below)[0], extra))["kv"] if below else {}
        ka = R.get(prog, oc_args(min(above)[0], extra))["kv"] if above else {}
        diag.append((lab, " ".join(extra), max(below)[0] if below else None, kb, min(above)[0] if above else None, ka))
    w("")
    w("Which faces decide it (`diag=1`, tools/bench/explicit/bench_report.h). Below Omega_c (the highest avalanching "
      "probe): over its stops, the faces still active (|U| >= the rest speed, 2 u_reg for BDF and any U != 0 for the "
      "explicit scheme, or failing the static test) in the last flowing sample before the stop (h = 0.05 s): how "
      "many, the farthest from its wall and the nearest (in R), their mean x/R (x = -R: the wall the rotation lifts, "
      "the top of the slope). Above Omega_c (the lowest continuous probe), over the last 60 s: the mean share of "
      "active faces and the share of samples in which only faces within 0.1 R of a wall are active.\n")
    w("| method | setting | Omega below | stops | last active faces | farthest [R] | nearest [R] | mean x/R | "
      "Omega above | active share | wall-only share |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for lab, ex_, wb, kb, wa, ka in diag:
        w(f"| {lab} | {ex_} | {fmt(wb, 4)} | {fmt(kb.get('diag_stops'))} | {fmt(kb.get('diag_last_active'))} | "
          f"{fmt(kb.get('diag_last_reach'))} | {fmt(kb.get('diag_last_near'))} | {fmt(kb.get('diag_last_x'))} | "
          f"{fmt(wa, 4)} | {fmt(ka.get('diag_active'))} | {fmt(ka.get('diag_wall_only'))} |")
    w("")
    fig, ax = plt.subplots(figsize=(5, 4))
    for prog, st, lab in [("cvode", "o-", "BDF, u_reg 1e-4"), ("explicit", "x--", "explicit, exact Coulomb, cfl 0.5")]:
        xs = [int(e[0][2:]) for p, e, lo, hi in ocres if p == prog and len(e) == 1]
        ys = [math.sqrt(lo * hi) for p, e, lo, hi in ocres if p == prog and len(e) == 1]
        er = [[math.sqrt(lo * hi) - lo for p, e, lo, hi in ocres if p == prog and len(e) == 1],
              [hi - math.sqrt(lo * hi) for p, e, lo, hi in ocres if p == prog and len(e) == 1]]
        if xs:
            ax.errorbar(xs, ys, yerr=er, fmt=st, label=lab, capsize=3)
    ax.set_xscale("log")
    ax.set_xlabel("N")
    ax.set_ylabel("Omega_c [rad/s]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_png, "omega_c.png"), dpi=110)
    plt.close(fig)
    # the last active faces, sampled finely (h = 2 ms), just below Omega_c
    w("The same at a sampling step of 2 ms (the active faces within 2 ms of each stop), 30 s after the first "
      "release, at the highest avalanching probe:\n")
    w("| method | setting | Omega | stops | last active faces | of N-1 | farthest [R] | nearest [R] | mean x/R |")
    w("|---|---|---|---|---|---|---|---|---|")
    for prog, extra, wb in ocdiag_points(R, P):
        r = R.get(prog, ocdiag_args(wb, extra))
        if not r or not r.get("ok"):
            continue
        k = r["kv"]
        lab = "BDF band" if prog == "cvode" else "explicit, exact Coulomb"
        n = int([x for x in extra if x.startswith("N=")][0][2:])
        w(f"| {lab} | {' '.join(extra)} | {fmt(wb, 4)} | {fmt(k.get('diag_stops'))} | {fmt(k.get('diag_last_active'))} | "
          f"{n - 1} | {fmt(k.get('diag_last_reach'))} | {fmt(k.get('diag_last_near'))} | {fmt(k.get('diag_last_x'))} |")
    w("")
    w("![omega_c](accuracy/omega_c.png)\n")
    with open(os.path.join(R.work, "orders.json"), "w") as f:
        json.dump(order_rows, f)
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stages", nargs="*", default=["refs", "sweep", "check", "cost", "omegac", "report"])
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--force", action="store_true")
    ap.add_argument("--commit", default=None, help="the commit the build was made from, for the page's header "
                    "(default: this checkout's HEAD)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--notes", default=os.path.join(TOP, "tools/bench/accuracy/notes.md"),
                    help="hand-written analysis appended to the generated page")
    args = ap.parse_args()
    R = Runner(os.path.abspath(args.build), args.jobs, args.force, args.reps)
    R.commit = args.commit or subprocess.run(["git", "-C", TOP, "rev-parse", "--short", "HEAD"], capture_output=True,
                                             text=True).stdout.strip()
    P = plan(args.quick)
    t0 = time.time()
    for st in args.stages:
        print(f"== {st}", flush=True)
        if st == "refs":
            stage_refs(R, P)
        elif st == "sweep":
            stage_sweep(R, P)
        elif st == "check":
            stage_check(R, P)
        elif st == "cost":
            stage_cost(R, P)
        elif st == "omegac":
            stage_omegac(R, P)
            stage_ocdiag(R, P)
        elif st == "ocdiag":
            stage_ocdiag(R, P)
        elif st == "report":
            # docs/accuracy.md is wp_study.py's page now; this study of the cvode method renders
            # into its cache folder.
            out_md = os.path.join(R.work, "accuracy.md")
            out_png = os.path.join(os.path.dirname(out_md), "accuracy")
            cmd = ".venv/bin/python tools/bench/accuracy/sweep.py" + (" --quick" if args.quick else "")
            L = report(R, P, out_md, out_png, cmd)
            if os.path.exists(args.notes) and not args.quick:
                L.append(open(args.notes).read())
            with open(out_md, "w") as f:
                f.write("\n".join(L) + "\n")
            print("wrote", out_md)
        else:
            sys.exit(f"unknown stage {st}")
    print(f"total wall {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
