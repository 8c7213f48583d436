#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The report's Fig. 9: the angle of the flowing layer <theta> against Q / W^(5/2) for the
Vancouver drum (R = 144 mm) at W = 17, 31, 56, 110 and 205 mm.

    python fig9.py BUILD_DIR OUT_DIR      (BUILD_DIR holds tools/drumsim/drumsim and RotatingDrum.fmu)

writes OUT_DIR/fig9_collapse.png and OUT_DIR/fig9_collapse.csv. The lines are the steady TSS
model (`drumsim steady --collapse`, src/drum_tss.c) with the report's material constants, which
are the model's defaults (theta1 = 24.5 deg, theta2 = 40 deg, mu_w = 0.38 mu1): its angle
depends on W only through Q / W^(5/2), so the five widths lie on one curve per angle definition
(the report's mean slope, eq. 41, and the least-squares line), and also the low-flux closure's
(eq. 66), the closure of the inertial model. The markers are that inertial model, RotatingDrum.fmu
at N = 200, started from rest at each Q = 30, 100, 300, 1000, 3000 mm2/s and each width, where it
has settled into continuous flow (its pile never stops after the first release, and theta moves
by less than 1e-3 deg over the last 20 s): the mean of its least-squares angle over the last 20 s.
Runs that avalanche are left out and listed."""
import csv
import io
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WIDTHS_MM = [17, 31, 56, 110, 205]
COLORS = ["tab:blue", "tab:red", "tab:green", "k", "tab:purple"]
Q_RUNS_MM2S = [30, 100, 300, 1000, 3000]
Q_LINE_MM2S = (10.0, 5000.0)  # each width's segment of the curve
R = 0.144


def steady(drumsim, *args):
    r = subprocess.run([drumsim, "steady", *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"fig9: drumsim steady failed: {r.stderr.strip()}")
    return list(csv.DictReader(io.StringIO(r.stdout)))


def inertial(drumsim, fmu, w_mm, q_mm2s, tmp):
    omega = 2.0 * q_mm2s * 1e-6 / R**2
    rest = math.radians(5.0) / omega  # theta_0 = 30 deg to theta_start = 35 deg at rest
    stop = math.ceil(rest + 150.0)
    out = os.path.join(tmp, f"fig9_{w_mm}_{q_mm2s}.csv")
    r = subprocess.run([drumsim, "run", fmu, "--set", f"W={w_mm}mm", "--set", f"Omega={omega!r}", "--stop-time",
                        str(stop), "--step", "0.5", "--output", "theta,flowing,avalanches", "--no-progress",
                        "--output-file", out], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"fig9: drumsim run failed at W = {w_mm} mm, Q = {q_mm2s} mm2/s: {r.stderr.strip()}")
    with open(out, newline="") as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    os.remove(out)
    tail = [row for row in rows if row["time"] >= stop - 20.0]
    continuous = rows[-1]["avalanches"] == 1 and all(row["flowing"] == 1 for row in rows if row["time"] >= rest + 1.0)
    th = [row["theta"] for row in tail]
    settled = max(th) - min(th) < math.radians(1e-3)
    return omega, sum(th) / len(th), continuous and settled, continuous


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: python fig9.py BUILD_DIR OUT_DIR")
    build, outdir = sys.argv[1], sys.argv[2]
    drumsim = os.path.join(build, "tools", "drumsim", "drumsim")
    fmu = os.path.join(build, "RotatingDrum.fmu")
    os.makedirs(outdir, exist_ok=True)
    lines = {}
    for closure in ("full", "low-flux"):
        # X = Q / W^(5/2) over every width's Q range, in m^-1/2 s^-1
        lo = Q_LINE_MM2S[0] * 1e-6 / (max(WIDTHS_MM) * 1e-3) ** 2.5
        hi = Q_LINE_MM2S[1] * 1e-6 / (min(WIDTHS_MM) * 1e-3) ** 2.5
        lines[closure] = steady(drumsim, "--closure", closure, "--width", "110mm", "--collapse", f"{lo!r}:{hi!r}:121")
    seg = {w: steady(drumsim, "--width", f"{w}mm", "--flux", f"{Q_LINE_MM2S[0]}mm2/s:{Q_LINE_MM2S[1]}mm2/s:31")
           for w in WIDTHS_MM}
    runs, skipped = [], []
    tmp = outdir
    for w in WIDTHS_MM:
        for q in Q_RUNS_MM2S:
            omega, th, ok, cont = inertial(drumsim, fmu, w, q, tmp)
            x = q * 1e-6 / (w * 1e-3) ** 2.5
            lf = steady(drumsim, "--closure", "low-flux", "--angle", "least-squares", "--width", f"{w}mm", "--flux",
                        f"{q}mm2/s")[0]
            full = steady(drumsim, "--width", f"{w}mm", "--flux", f"{q}mm2/s")[0]
            rec = dict(W_mm=w, Q_mm2s=q, Omega=omega, Q_W52=x, theta_inertial_deg=math.degrees(th),
                       theta_tss_lowflux_ls_deg=math.degrees(float(lf["theta_least_squares"])),
                       theta_tss_ls_deg=math.degrees(float(full["theta_least_squares"])),
                       theta_tss_mean_slope_deg=math.degrees(float(full["theta_mean_slope"])),
                       continuous=int(ok))
            (runs if ok else skipped).append(rec)
            print(f"fig9: W = {w} mm, Q = {q} mm2/s: inertial {math.degrees(th):.4f} deg "
                  f"({'continuous' if ok else ('not settled' if cont else 'avalanching')}), low-flux TSS "
                  f"{rec['theta_tss_lowflux_ls_deg']:.4f}, TSS least squares {rec['theta_tss_ls_deg']:.4f}, "
                  f"mean slope {rec['theta_tss_mean_slope_deg']:.4f} deg")
    with open(os.path.join(outdir, "fig9_collapse.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list((runs + skipped)[0].keys()))
        wr.writeheader()
        wr.writerows(runs + skipped)

    k = 1e6 / 1e3**2.5  # m^-1/2 s^-1 -> mm^-1/2 s^-1
    fig, ax = plt.subplots(figsize=(9, 6))
    X = [k * float(r["Q_W52"]) for r in lines["full"]]
    ax.plot(X, [math.degrees(float(r["theta_mean_slope"])) for r in lines["full"]], color="0.35", lw=1.2, ls="--",
            label="TSS, mean slope (eq. 41, the report's line)")
    ax.plot(X, [math.degrees(float(r["theta_least_squares"])) for r in lines["full"]], color="0.35", lw=1.2,
            label="TSS, least-squares line")
    ax.plot([k * float(r["Q_W52"]) for r in lines["low-flux"]],
            [math.degrees(float(r["theta_least_squares"])) for r in lines["low-flux"]], color="0.65", lw=1.0, ls=":",
            label="TSS low-flux closure, least squares (= inertial steady state)")
    for w, c in zip(WIDTHS_MM, COLORS):
        ax.plot([k * float(r["Q_W52"]) for r in seg[w]], [math.degrees(float(r["theta_least_squares"])) for r in seg[w]],
                color=c, lw=3.5, alpha=0.45, label=f"W = {w} mm, Q = 10 to 5000 mm^2/s")
        pts = [r for r in runs if r["W_mm"] == w]
        if pts:
            ax.plot([k * r["Q_W52"] for r in pts], [r["theta_inertial_deg"] for r in pts], "o", color=c, mec="k", ms=6,
                    label=f"inertial model, W = {w} mm, continuous flow")
    ax.set_xscale("log")
    ax.set_xlabel("Q / W^(5/2) [mm^-1/2 s^-1]")
    ax.set_ylabel("<theta> [deg]")
    ax.set_title("Fig. 9: theta1 = 24.5 deg, theta2 = 40 deg, mu_w = 0.38 mu1, R = 144 mm, d = 3 mm, I0 = 0.279",
                 fontsize=10)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    if skipped:
        ax.text(0.99, 0.01, "not in continuous flow: " + ", ".join(f"{r['W_mm']} mm / {r['Q_mm2s']}" for r in skipped),
                transform=ax.transAxes, ha="right", va="bottom", fontsize=7)
    fig.tight_layout()
    out = os.path.join(outdir, "fig9_collapse.png")
    fig.savefig(out, dpi=110)
    print(f"fig9: wrote {out}")


if __name__ == "__main__":
    main()
