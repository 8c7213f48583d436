#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The Omega below which the inertial model, started from rest, keeps avalanching, per drum width:
the table OMEGA_AV of src/drum_qs.c, which the quasi_steady level's validity warning uses.

For each W: the projection stepper (solver = 2, N = 200, order 2), from rest, run for
T = 0.0873 / Omega + 120 s (0.0873 rad is the turn from theta_0 to theta_start); a run avalanches
when the pile still came to rest in the second half of the 120 s after the first release
(last_stop > 0.0873 / Omega + 60 s), the criterion of docs/accuracy.md. Ten geometric
bisections of [0.01, 0.5] rad/s bracket the threshold to 0.4 %.

Usage: python3 tools/bench/omega_av.py build/tools/bench/drum_bench
"""
import math
import subprocess
import sys

TURN = 0.0873
WIDTHS = [0.07, 0.09, 0.11, 0.15, 0.205]


def avalanching(bench, W, omega):
    T = TURN / omega + 120.0
    out = subprocess.run([bench, f"T={T:.6g}", "h=0.05", f"Omega={omega:.6g}", f"W={W}", "N=200", "solver=2"],
                         capture_output=True, text=True, check=True).stdout
    kv = dict(t.split("=", 1) for t in out.split() if "=" in t)
    try:
        last = float(kv["last_stop"])
    except (KeyError, ValueError):
        return False
    return last > TURN / omega + 60.0


def main():
    bench = sys.argv[1]
    for W in WIDTHS:
        lo, hi = 0.01, 0.5
        if not avalanching(bench, W, lo):
            print(f"W = {W} m: no avalanche stops down to {lo} rad/s")
            continue
        if avalanching(bench, W, hi):
            print(f"W = {W} m: still avalanching at {hi} rad/s")
            continue
        for _ in range(10):
            mid = math.sqrt(lo * hi)
            if avalanching(bench, W, mid):
                lo = mid
            else:
                hi = mid
        print(f"W = {W} m: avalanching below {lo:.4f}, continuous from {hi:.4f} rad/s (geometric mid {math.sqrt(lo * hi):.4f})")


if __name__ == "__main__":
    main()
