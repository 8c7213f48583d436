#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""tools/scenes/hysteresis.scene: slowed down from continuous flow at 0.3 rad/s to 0.02 rad/s the
pile never stops (flowing at every recorded point after the first 20 s, no second avalanche),
while from rest at 0.02 rad/s (the same FMU, Omega = 0.02 for 60 s) it avalanches and stops.

Usage: check_hysteresis.py --drumsim DRUMSIM --fmu FMU --scene SCENE --work DIR"""
import argparse
import csv
import os
import subprocess
import sys


def run(cmd, out):
    subprocess.run(cmd + ["--output-file", out], check=True)
    with open(out, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    ap = argparse.ArgumentParser()
    for a in ("--drumsim", "--fmu", "--scene", "--work"):
        ap.add_argument(a, required=True)
    o = ap.parse_args()
    os.makedirs(o.work, exist_ok=True)
    down = run([o.drumsim, "run", o.fmu, "--scene", o.scene], os.path.join(o.work, "down.csv"))
    rest = run([o.drumsim, "run", o.fmu, "--set", "Omega=0.02", "--stop-time", "60", "--step", "0.1",
                "--output", "flowing,avalanches"], os.path.join(o.work, "rest.csv"))
    fails = []
    late = [r for r in down if r["time"] >= 20]
    if abs(down[-1]["Omega"] - 0.02) > 1e-12:
        fails.append(f"the scene ends at Omega = {down[-1]['Omega']}, expected 0.02")
    if not all(r["flowing"] for r in late):
        t = next(r["time"] for r in late if not r["flowing"])
        fails.append(f"coming down, the flow stopped at t = {t} s; expected continuous flow to the end")
    if down[-1]["avalanches"] != 1:
        fails.append(f"coming down: {down[-1]['avalanches']:g} releases, expected the first only")
    stops = sum(1 for a, b in zip(rest, rest[1:]) if a["flowing"] and not b["flowing"])
    print(f"coming down: flowing at all {len(late)} points after 20 s, theta {down[-1]['theta']:.6f} rad at the end; "
          f"from rest at 0.02 rad/s: {rest[-1]['avalanches']:g} avalanches, {stops} stops in 60 s")
    if stops < 3:
        fails.append(f"from rest at 0.02 rad/s: {stops} stops in 60 s, expected avalanches that stop")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
