#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Checks drumsim's master against the Tiny fixture FMU, whose outputs this script predicts
exactly (standard library only; Python floats are IEEE doubles and math.exp is libm's exp).

usage: check_tiny.py CASE --drumsim EXE --fmu Tiny.fmu --work DIR [--locale-dir DIR]
cases: grid, output_interval, partial_step, scene, verify, locale

Tiny: x(t + h) = u + (x - u) * exp(-h / T), u held at its value at the step's start t_n = n*h,
h = t_{n+1} - t_n (Tiny can vary its step)."""
import argparse
import math
import os
import subprocess
import sys

SKIP = 77
DEG = 57.295779513082323  # the fixture's display factor of deg


def interp(points, t):
    """drumsim's input rule: linear, hold at the ends, at a repeated time the value after it."""
    ts = [p[0] for p in points]
    if len(points) == 1 or t < ts[0]:
        return points[0][1]
    lo = max(i for i in range(len(ts)) if ts[i] <= t)
    if lo == len(ts) - 1:
        return points[lo][1]
    t0, t1 = ts[lo], ts[lo + 1]
    w0 = (t1 - t) / (t1 - t0)
    return w0 * points[lo][1] + (1 - w0) * points[lo + 1][1]


def predict(points, T, x0, h, n_steps, angle, t_stop=None):
    rows, x = [], x0
    rows.append((0.0, x, angle, 0))
    for n in range(n_steps):
        t = n * h
        partial = t_stop is not None and n + 1 == n_steps
        t1 = t_stop if partial else (n + 1) * h
        step = t1 - t  # the master passes t_{n+1} - t_n to an FMU that can vary its step
        u = interp(points, t)
        x = u + (x - u) * math.exp(-step / T)
        rows.append((t1, x, angle, n + 1))
    return rows


def run(args, cmd, env=None, expect=0):
    full = [args.drumsim] + cmd
    p = subprocess.run(full, capture_output=True, text=True, env=env)
    if p.returncode != expect:
        sys.exit(f"FAIL: {' '.join(full)} exited {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def read_csv(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0]
    rows = [tuple(float(v) for v in line.split(",")) for line in lines[1:] if line]
    return header, rows


def compare(got, want, tol, what):
    if len(got) != len(want):
        sys.exit(f"FAIL {what}: {len(got)} rows, expected {len(want)}")
    worst = 0.0
    for g, w in zip(got, want):
        for a, b in zip(g, w):
            worst = max(worst, abs(a - b))
            if abs(a - b) > tol:
                sys.exit(f"FAIL {what}: row {g} differs from the prediction {w} by {abs(a - b):.3g} (> {tol})")
    print(f"{what}: {len(got)} rows agree with the prediction, worst |diff| {worst:.3g}")


INPUT = [(0.0, 0.0), (0.35, 0.7), (1.0, 1.4), (1.0, -1.0), (2.0, 0.5)]


def write_input(path, decimal_comma_free=True):
    with open(path, "w") as f:
        f.write('"time","u"\n')
        for t, v in INPUT:
            f.write(f"{t!r},{v!r}\n")


def case_grid(args, env=None, angle_text="30deg", angle=0.5235987755982988):
    inp = os.path.join(args.work, "in.csv")
    out = os.path.join(args.work, "grid.csv")
    write_input(inp)
    run(args, ["run", args.fmu, "--step", "0.1", "--stop-time", "2", "--set", "T=0.5", "--set", "x0=5mm",
               "--set", f"angle={angle_text}", "--input-file", inp, "--output-file", out], env=env)
    header, rows = read_csv(out)
    if header != '"time","x","angle_out","steps"':
        sys.exit(f"FAIL: header {header!r}, expected quoted names of every output")
    compare(rows, predict(INPUT, 0.5, 0.005, 0.1, 20, angle), 0.0, "grid (input jump at 1 s, ramp points off the grid)")
    times = [r[0] for r in rows]
    if times[3] != 3 * 0.1 or times[7] != 7 * 0.1:
        sys.exit("FAIL: communication points are not t0 + n*h")


def case_output_interval(args):
    inp = os.path.join(args.work, "in.csv")
    out = os.path.join(args.work, "oi.csv")
    write_input(inp)
    run(args, ["run", args.fmu, "--step", "0.1", "--stop-time", "2", "--output-interval", "0.5", "--set", "T=0.5",
               "--input-file", inp, "--output-file", out, "--output", "x,steps"])
    header, rows = read_csv(out)
    if header != '"time","x","steps"':
        sys.exit(f"FAIL: header {header!r}, expected the --output columns")
    full = predict(INPUT, 0.5, 0.0, 0.1, 20, 0)
    want = [(r[0], r[1], r[3]) for r in full if r[3] % 5 == 0]
    compare(rows, want, 0.0, "output interval 0.5 s over steps of 0.1 s")


def case_partial_step(args):
    out = os.path.join(args.work, "partial.csv")
    run(args, ["run", args.fmu, "--step", "0.1", "--stop-time", "1.05", "--set", "u=1", "--output-file", out])
    _, rows = read_csv(out)
    want = predict([(0.0, 1.0)], 1.0, 0.0, 0.1, 11, 0.5235987755982988, t_stop=1.05)
    compare(rows, want, 0.0, "a last, shorter step to a stop time off the grid")


def case_scene(args):
    scene = os.path.join(args.work, "signals.scene")
    with open(scene, "w") as f:
        f.write("# steps and a display-unit parameter\n[run]\nstop_time = 1.2\nstep = 0.1\n"
                "[parameters]\nangle = 35deg\nT = 0.25\n[input]\nu = steps 0.5, 0.3: 2, 0.6: -1\n")
    out = os.path.join(args.work, "scene.csv")
    run(args, ["run", args.fmu, "--scene", scene, "--output-file", out])
    _, rows = read_csv(out)
    points = [(0.3, 0.5), (0.3, 2.0), (0.6, 2.0), (0.6, -1.0)]
    compare(rows, predict(points, 0.25, 0.0, 0.1, 12, 35.0 / DEG), 0.0, "scene: steps signal, angle = 35deg")
    # --set overrides the scene; the stop time comes from the option
    run(args, ["run", args.fmu, "--scene", scene, "--set", "T=1", "--stop-time", "0.5", "--output-file", out])
    _, rows = read_csv(out)
    compare(rows, predict(points, 1.0, 0.0, 0.1, 5, 35.0 / DEG), 0.0, "scene amended by --set and --stop-time")


def case_verify(args):
    inp = os.path.join(args.work, "in.csv")
    write_input(inp)
    ref = os.path.join(args.work, "tiny_ref.csv")
    with open(os.path.join(args.work, "tiny_ref.scene"), "w") as f:
        f.write("[run]\nstop_time = 2\nstep = 0.1\ninput_file = in.csv\n[parameters]\nT = 0.5\nx0 = 5 mm\n")
    rows = predict(INPUT, 0.5, 0.005, 0.1, 20, 0.5235987755982988)
    with open(ref, "w") as f:
        f.write("time,x,steps\n")
        for r in rows:
            f.write(f"{r[0]!r},{r[1]!r},{r[3]}\n")
    p = run(args, ["verify", args.fmu, "--reference", ref, "--tol", "1e-14"])
    for want in ("fmi2Reset and a second run: bit-identical", "two instances stepped in turn",
                 "restored and continued twice: bit-identical", "serialized state", "PASSED"):
        if want not in p.stdout:
            sys.exit(f"FAIL: verify did not report '{want}'\n{p.stdout}")
    print(p.stdout)
    # a reference off by 1e-6 at one sample must fail, naming the column and the time
    bad = os.path.join(args.work, "tiny_bad.csv")
    with open(bad, "w") as f:
        f.write("time,x\n")
        for r in rows:
            f.write(f"{r[0]!r},{(r[1] + 1e-6) if r[3] == 7 else r[1]!r}\n")
    with open(os.path.join(args.work, "tiny_bad.scene"), "w") as f:
        f.write(open(os.path.join(args.work, "tiny_ref.scene")).read())
    p = run(args, ["verify", args.fmu, "--reference", bad, "--tol", "1e-12"], expect=1)
    if "FAIL  x: worst |diff| 1e-06 at t = 0.70000000000000007 s" not in p.stdout:
        sys.exit(f"FAIL: verify did not report the bad sample\n{p.stdout}")
    print("a reference off by 1e-6 at t = 0.7 s is reported and fails")


def case_locale(args):
    if not args.locale_dir or not os.path.isdir(os.path.join(args.locale_dir, "de_DE.UTF-8")):
        print("de_DE.UTF-8 could not be generated here (localedef); locale case skipped")
        return SKIP
    env = dict(os.environ, LOCPATH=args.locale_dir, LC_ALL="de_DE.UTF-8", LANG="de_DE.UTF-8")
    check = subprocess.run(["locale", "-k", "decimal_point"], env=env, capture_output=True, text=True)
    if 'decimal_point=","' not in check.stdout:
        print(f"de_DE.UTF-8 does not load here ({check.stdout.strip()} {check.stderr.strip()}); locale case skipped")
        return SKIP
    print("LC_ALL=de_DE.UTF-8 is in effect: decimal_point is ','")
    case_grid(args, env=env, angle_text="35.5deg", angle=35.5 / DEG)
    print("numbers in --set, the input CSV and the output CSV keep the decimal point under de_DE.UTF-8")
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--drumsim", required=True)
    ap.add_argument("--fmu", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--locale-dir")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    cases = {"grid": case_grid, "output_interval": case_output_interval, "partial_step": case_partial_step,
             "scene": case_scene, "verify": case_verify, "locale": case_locale}
    if args.case not in cases:
        sys.exit(f"unknown case {args.case}, expected one of {', '.join(cases)}")
    return cases[args.case](args) or 0


if __name__ == "__main__":
    sys.exit(main())
