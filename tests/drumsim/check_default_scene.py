#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The main job's picture shows the model truly: runs tools/scenes/default.scene through drumsim
(refined while the pile flows) and checks that

  - the recorded flux peaks of the avalanches after the first agree within 1 % (the first starts
    from the flat initial pile and is allowed to differ), which a 0.1 s grid alone misses by ~13 %;
  - the refined steps lie on their grid: every recorded time is t0 + k * h_fine to the bit, or a
    coarse point t0 + n * h;
  - the time-mean flux over whole cycles is Omega R^2 / 2 within 1 %;
  - tools/plot_drum.py draws it (when --python is given).

Usage: check_default_scene.py --drumsim DRUMSIM --fmu FMU --scene SCENE --work DIR [--python PY --plot PLOT]"""
import argparse
import csv
import os
import subprocess
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    return {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(names)}


def peaks(cols):
    """Largest recorded flux of each avalanche (a run of samples with flowing set)."""
    out, cur = [], None
    for fl, q in zip(cols["flowing"], cols["flux"]):
        if fl:
            cur = q if cur is None else max(cur, q)
        elif cur is not None:
            out.append(cur)
            cur = None
    return out


def main():
    ap = argparse.ArgumentParser()
    for a in ("--drumsim", "--fmu", "--scene", "--work"):
        ap.add_argument(a, required=True)
    ap.add_argument("--python")
    ap.add_argument("--plot")
    o = ap.parse_args()
    os.makedirs(o.work, exist_ok=True)
    fine, coarse = os.path.join(o.work, "default.csv"), os.path.join(o.work, "coarse.csv")
    subprocess.run([o.drumsim, "run", o.fmu, "--scene", o.scene, "--output-file", fine], check=True)
    # The same scene without refinement: refine = step turns it off.
    subprocess.run([o.drumsim, "run", o.fmu, "--scene", o.scene, "--refine", "0.1", "--output-file", coarse], check=True)
    fails = []
    c = read(fine)
    p = peaks(c)
    pc = peaks(read(coarse))
    if len(p) < 3:
        fails.append(f"{len(p)} avalanches recorded, expected at least 3")
    else:
        rest = p[1:]
        spread = (max(rest) - min(rest)) / max(rest)
        print(f"flux peaks after the first, refined: {min(rest) * 1e6:.1f} to {max(rest) * 1e6:.1f} mm^2/s, "
              f"spread {100 * spread:.2f} %")
        if len(pc) > 2:
            sc = (max(pc[1:]) - min(pc[1:])) / max(pc[1:])
            print(f"the same on the 0.1 s grid alone: spread {100 * sc:.2f} %")
        if spread > 0.01:
            fails.append(f"flux peaks after the first spread {100 * spread:.2f} %, expected within 1 %")
    # Grid: every time is t0 + k*h_fine or t0 + n*h exactly (the scene's t0 = 0, h = 0.1, h_fine = 0.01).
    t = c["time"]
    off = [x for x in t if x != round(x / 0.01) * 0.01 and x != round(x / 0.1) * 0.1]
    if off:
        fails.append(f"{len(off)} recorded times off both grids, first {off[0]!r}")
    if any(b <= a for a, b in zip(t, t[1:])):
        fails.append("recorded times do not increase")
    # Mean flux over whole cycles against Omega R^2 / 2.
    starts = [t[i] for i in range(1, len(t)) if c["flowing"][i] and not c["flowing"][i - 1]]
    if len(starts) >= 3:
        a, b = starts[1], starts[-1]
        area = sum(0.5 * (c["flux"][i] + c["flux"][i - 1]) * (t[i] - t[i - 1])
                   for i in range(1, len(t)) if t[i - 1] >= a and t[i] <= b)
        q = area / (b - a)
        ref = c["Omega"][0] * c["R"][0] ** 2 / 2
        print(f"mean flux {q * 1e6:.2f} mm^2/s, Omega R^2/2 = {ref * 1e6:.2f} mm^2/s ({100 * (q / ref - 1):+.3f} %)")
        if abs(q / ref - 1) > 0.01:
            fails.append(f"mean flux {q:.6g} m2/s is {100 * (q / ref - 1):+.2f} % from Omega R^2/2 = {ref:.6g}, expected within 1 %")
    if o.python and o.plot:
        png = os.path.join(o.work, "default.png")
        subprocess.run([o.python, o.plot, fine, png], check=True)
        if not os.path.getsize(png):
            fails.append("plot_drum.py wrote an empty picture")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
