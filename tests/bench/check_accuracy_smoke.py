# SPDX-License-Identifier: BSD-2-Clause
"""The numbers of the accuracy benchmark's smoke run (tools/bench/accuracy/sweep.py --quick), read
from its cache BUILD/accuracy/runs.json, against what the model promises (docs/model.md section 5)
and what the sweep must show. Bounds are ten times the worst measured unless said otherwise.

- every run finished (ok, status 0);
- fact 2: |mass| and |moment| at the end of every run below 2e-16 (round-off; worst measured
  2.2e-17 m2 and 1.7e-17 m3);
- fact 4: the cycle-mean flux of every run with two or more whole cycles within 1e-2 of
  Omega R^2 / 2 (worst measured 9.4e-4, explicit_ref at N = 50: a few cycles from the flat
  start carry the left half's surface term, test_phys_mean_flux says why);
- fact 1: 10^6 communication steps at rest take no integrator step and no right-hand side;
- the regimes: every run at Omega = 0.3 rad/s released once and still flows at its end, every
  run at 0.05 rad/s avalanched (5 releases in 25 s) and stopped; theta_min < theta_stop <
  theta_start and theta_max within 0.1 deg of theta_start (the pile overshoots theta_start by
  0.016 deg while the layer starts: theta_dot = Omega - F/M2 stays positive until F has grown);
- convergence in the avalanching scene (Omega = 0.05 rad/s, cvode, rtol 1e-6): the change of
  theta_stop from N = 50 to 100 against that from 100 to 200 has a ratio in [1.3, 3]
  (measured 1.87: first order, 2, with a second-order share); rtol 1e-4 is farther from the
  rtol 1e-10 run than rtol 1e-6 is (3.3e-3 and 1.0e-5 deg);
- the cost series (T = 5 to 80 s at 0.05 rad/s): the number of releases is the one the
  release time (0.0873 rad / Omega) and the period give, floor((T - t_rel) / period) + 1.

Usage: check_accuracy_smoke.py BUILD
"""
import json
import math
import os
import sys


def main(build):
    with open(os.path.join(build, "accuracy", "runs.json")) as f:
        runs = json.load(f)
    bad = []

    def check(ok, what):
        print(("ok: " if ok else "FAIL: ") + what)
        if not ok:
            bad.append(what)

    def kv(key):
        if key not in runs:
            bad.append(f"no run '{key}' in the smoke's cache")
            print(f"FAIL: no run '{key}'")
            return None
        return runs[key]["kv"]

    check(len(runs) >= 40, f"{len(runs)} runs in the cache (the quick plan makes 62)")
    worst_mass = worst_moment = worst_flux = 0.0
    for key, r in runs.items():
        k = r["kv"]
        if not (r.get("ok") and k.get("status") == 0.0):
            check(False, f"{key}: did not finish (ok {r.get('ok')}, status {k.get('status')})")
            continue
        worst_mass = max(worst_mass, abs(k.get("mass", math.nan)))
        worst_moment = max(worst_moment, abs(k.get("moment", math.nan)))
        if k.get("cycles", 0) >= 2 and "mean_flux_ratio" in k:
            worst_flux = max(worst_flux, abs(k["mean_flux_ratio"] - 1.0))
        omega = k.get("Omega")
        if omega == 0.3:
            if not (k.get("avalanches") == 1.0 and k.get("flowing_at_end") == 1.0):
                check(False, f"{key}: continuous flow expected, {k.get('avalanches')} releases, flowing "
                             f"{k.get('flowing_at_end')} at the end")
        if omega == 0.05 and k.get("T") == 25.0:
            ok = (k.get("avalanches") == 5.0 and k.get("flowing_at_end") == 0.0
                  and k["theta_min"] < k["theta_stop"] < 35.0 and abs(k["theta_max"] - 35.0) <= 0.1)
            if not ok:
                check(False, f"{key}: avalanching expected: {k.get('avalanches')} releases, theta min/stop/max "
                             f"{k.get('theta_min')} / {k.get('theta_stop')} / {k.get('theta_max')} deg")
    check(worst_mass <= 2e-16, f"the largest |mass| at the end of a run is {worst_mass:.2g} m2 (bound 2e-16)")
    check(worst_moment <= 2e-16, f"the largest |moment| at the end of a run is {worst_moment:.2g} m3 (bound 2e-16)")
    check(worst_flux <= 1e-2, f"the largest |cycle-mean flux / (Omega R^2/2) - 1| is {worst_flux:.2g} (bound 1e-2)")

    for prog in ("cvode", "explicit"):
        k = kv(f"{prog} Omega=0 T=1e6 h=1")
        if k:
            check(k["steps"] == 0 and k["rhs"] == 0, f"{prog}: 10^6 steps at rest: {k['steps']:.0f} integrator "
                                                    f"steps, {k['rhs']:.0f} right-hand sides (0 expected)")

    a, b, c = (kv(f"cvode Omega=0.05 T=25 N={n} rtol=1e-6") for n in (50, 100, 200))
    if a and b and c:
        d1, d2 = a["theta_stop"] - b["theta_stop"], b["theta_stop"] - c["theta_stop"]
        ratio = d1 / d2 if d2 else math.inf
        check(1.3 <= ratio <= 3.0, f"theta_stop N = 50 -> 100 -> 200: changes {d1:.3g}, {d2:.3g} deg, ratio "
                                   f"{ratio:.3g} (in [1.3, 3])")
    lo, mid, hi = (kv(f"cvode Omega=0.05 T=25 N=200 rtol={r}") for r in ("1e-4", "1e-6", "1e-10"))
    if lo and mid and hi:
        e4, e6 = abs(lo["theta_stop"] - hi["theta_stop"]), abs(mid["theta_stop"] - hi["theta_stop"])
        check(e4 > e6, f"theta_stop off the rtol 1e-10 run: {e4:.3g} deg at rtol 1e-4, {e6:.3g} at 1e-6")

    long_run = kv("cvode Omega=0.05 T=80 N=200")
    if long_run:
        t_rel = math.radians(5.0) / 0.05  # from theta_0 = 30 deg to theta_start = 35 deg
        period = long_run["period"]
        for T in (5, 10, 20, 40, 80):
            k = kv(f"cvode Omega=0.05 T={T} N=200")
            if k:
                want = math.floor((T - t_rel) / period) + 1
                check(k["avalanches"] == want, f"T = {T} s: {k['avalanches']:.0f} releases, "
                                               f"floor((T - {t_rel:.3f} s) / {period:.4f} s) + 1 = {want}")
    print("check_accuracy_smoke:", "all checks passed" if not bad else f"{len(bad)} check(s) failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
