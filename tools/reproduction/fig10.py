#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The report's Fig. 10 from RotatingDrum.fmu: theta_max, <theta> and theta_min against
Q = Omega R^2 / 2 over a sweep of rates from rest (left), and the phase portrait theta_dot
against theta for an avalanching rate and for one above the transition (right).

    tools/reproduction/fig10.py BUILD_DIR OUT_DIR [--rates N] [--workers N]

BUILD_DIR holds RotatingDrum.fmu and tools/drumsim/drumsim. Writes OUT_DIR/fig10.png, the
sweep's rows OUT_DIR/fig10_sweep.csv and the numbers docs/reproduction.md quotes,
OUT_DIR/fig10.txt. The sweep is tools/sweep/sweep.py's, with its defaults (default
parameters, the transient and window of tools/sweep/README.md). --rates 6 makes a quick
version for tests.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "sweep"))

import sweep  # noqa: E402
import sweep_point  # noqa: E402
import sweep_spec  # noqa: E402
from common import DEG, write_table  # noqa: E402

OMEGA_FIRST, OMEGA_LAST = 0.005, 0.35  # rad/s: Q from 52 to 3630 mm^2/s at R = 144 mm
PHASE_AVALANCHING, PHASE_ABOVE = 0.1, 0.18  # rad/s, either side of Omega_c (about 0.170 rad/s)
PHASE_SECONDS = 40.0


def run_sweep(build, out, rates, workers):
    fmu = os.path.join(build, "RotatingDrum.fmu")
    csv_path = os.path.join(out, "fig10_sweep.csv")
    argv = [fmu, "--vary", "Omega=lin:%r:%r:%d" % (OMEGA_FIRST, OMEGA_LAST, rates),
            "--output", csv_path, "--workers", str(workers),
            "--drumsim", os.path.join(build, "tools", "drumsim", "drumsim")]
    args, cfg, names, points = sweep.prepare(argv)
    rows, wall = sweep.run(args, cfg, points)
    sweep.write_csv(csv_path, names, rows)
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        raise SystemExit("fig10: %d points failed, the first: %s" % (len(failed), failed[0]["reason"]))
    return cfg, rows, wall


def phase_series(cfg, omega):
    return sweep_point.run_drumsim(cfg, {"Omega": omega}, PHASE_SECONDS)


def transition(rows):
    """The last avalanching and the first continuous rate of the sweep, rising."""
    last_av = max((r["Omega"] for r in rows if r["regime"] == "avalanching"), default=None)
    first_c = min((r["Omega"] for r in rows if r["regime"] == "continuous"
                   and (last_av is None or r["Omega"] > last_av)), default=None)
    return last_av, first_c


def plot(out, rows, R, phases):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    q = [r["Omega"] * R * R / 2 * 1e6 for r in rows]
    for key, style, label in (("theta_max", "^", "theta_max"), ("theta_mean", "o", "<theta>"),
                              ("theta_min", "v", "theta_min")):
        ax.plot(q, [r[key] * DEG for r in rows], style, ms=3, label=label)
    last_av, first_c = transition(rows)
    if last_av is not None and first_c is not None:
        qc = (last_av + first_c) / 2 * R * R / 2 * 1e6
        ax.axvline(qc, color="0.5", lw=0.8, ls="--")
        ax.text(qc, ax.get_ylim()[1], " last avalanching / continuous\n Q = %.0f / %.0f mm$^2$/s"
                % (last_av * R * R / 2 * 1e6, first_c * R * R / 2 * 1e6), va="top", fontsize=8)
    ax.set_xlabel("Q = $\\Omega R^2/2$ [mm$^2$/s]")
    ax.set_ylabel("pile angle [deg]")
    ax.set_title("from rest, default parameters, %d rates" % len(rows))
    ax.legend(loc="lower right", fontsize=8)
    for (omega, s), style in zip(phases, ("-", ":")):
        regime = "avalanching" if omega < (first_c or math.inf) else "above the transition"
        bx.plot(s["theta"] * DEG, s["theta_dot"] * DEG, style, lw=1,
                label="$\\Omega$ = %g rad/s (Q = %.0f mm$^2$/s), %s" % (omega, omega * R * R / 2 * 1e6, regime))
    bx.set_xlabel("theta [deg]")
    bx.set_ylabel("d theta / dt [deg/s]")
    bx.set_title("phase portrait, first %g s from rest" % PHASE_SECONDS)
    bx.legend(fontsize=8, loc="center")
    fig.suptitle("RotatingDrum.fmu: the report's Fig. 10 (theta_start = 35 deg)")
    fig.tight_layout()
    path = os.path.join(out, "fig10.png")
    fig.savefig(path, dpi=110)
    return path


def summary(out, rows, R, phases, wall, workers):
    last_av, first_c = transition(rows)
    qf = R * R / 2 * 1e6
    lines = ["rates %d, Omega %g to %g rad/s, Q %.1f to %.1f mm^2/s"
             % (len(rows), OMEGA_FIRST, OMEGA_LAST, OMEGA_FIRST * qf, OMEGA_LAST * qf),
             "sweep wall %.1f s on %d local workers" % (wall, workers)]
    if last_av is not None and first_c is not None:
        lines.append("transition between Omega %.5f and %.5f rad/s, Q %.1f and %.1f mm^2/s"
                     % (last_av, first_c, last_av * qf, first_c * qf))
    for regime in ("avalanching", "continuous", "mixed"):
        sel = [r for r in rows if r["regime"] == regime]
        if not sel:
            continue
        lines.append("%s: %d rates; theta_max %.3f to %.3f deg, <theta> %.3f to %.3f, theta_min %.3f to %.3f"
                     % (regime, len(sel), *(f(r[k] for r in sel) * DEG
                                           for k in ("theta_max", "theta_mean", "theta_min") for f in (min, max))))
    for omega, s in phases:
        th, thd = s["theta"] * DEG, s["theta_dot"] * DEG
        lines.append("phase Omega %g rad/s: theta %.3f to %.3f deg, theta_dot %.3f to %.3f deg/s, %d releases in %g s"
                     % (omega, th.min(), th.max(), thd.min(), thd.max(), int(s["avalanches"][-1]), PHASE_SECONDS))
    write_table(out, "fig10.txt", lines, echo=False)
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("build")
    p.add_argument("out")
    p.add_argument("--rates", type=int, default=200, help="rates in the sweep (default 200)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    a = p.parse_args()
    if a.rates < 2:
        p.error("--rates %d: at least 2" % a.rates)
    os.makedirs(a.out, exist_ok=True)
    try:
        cfg, rows, wall = run_sweep(a.build, a.out, a.rates, a.workers)
        R = sweep_spec.read_variables(os.path.join(a.build, "RotatingDrum.fmu"))["R"].start
        phases = [(om, phase_series(cfg, om)) for om in (PHASE_AVALANCHING, PHASE_ABOVE)]
    except (sweep_spec.SpecError, sweep_point.PointError) as e:
        print("fig10: %s" % e, file=sys.stderr)
        return 2
    png = plot(a.out, rows, R, phases)
    for line in summary(a.out, rows, R, phases, wall, a.workers):
        print("fig10: " + line)
    print("fig10: wrote %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
