#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Where the model departs from the report, measured: the numbers docs/reproduction.md quotes.

    departures.py BUILD_DIR OUT_DIR

Writes OUT_DIR/departures.txt and OUT_DIR/narrow.png:
- the report's narrow drums (W = 17, 31, 56 mm) at Omega = 0.02 rad/s from rest: how many
  avalanches stop in 60 s (the report's Figs. 3 and 9 show them avalanching at low Q);
- the transition from avalanches to continuous flow: probes on both sides of the brackets of
  docs/accuracy.md ("Omega_c per grid"), at order 2 (the default) and order 1, on three grids,
  with the criterion used there (from rest for 0.0873/Omega + 120 s, sampled every 0.05 s; a
  run avalanches when its last stop comes after 0.0873/Omega + 60 s: 0.0873 rad takes the pile
  from theta_0 to theta_start);
- the avalanche's drop theta_start - theta_stop on the default scene."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from common import DEG, TOP, drumsim_run, stops, write_table  # noqa: E402

R = 0.144
TURN = 0.0873  # rad from theta_0 = 30 deg to theta_start = 35 deg
# (order, N, Omega below, Omega above): the brackets of docs/accuracy.md (projection stepper alone), but
# for order 2 at N = 400, where the FMU (solver auto, CVODE while every face slides) still avalanches at
# 0.1725 rad/s and its bracket is the next one up
PROBES = [(2, 100, 0.1682, 0.1725), (2, 200, 0.1682, 0.1725), (2, 400, 0.1725, 0.1769),
          (1, 100, 0.1308, 0.1342), (1, 200, 0.1183, 0.1213), (1, 400, 0.1017, 0.1043)]


def avalanching(build, data, order, n, omega):
    T = TURN / omega + 120.0
    c = drumsim_run(build, os.path.join(data, f"probe_o{order}_n{n}_{omega}.csv"), "--set", f"Omega={omega}",
                    "--set", f"order={order}", "--set", f"N={n}", "--stop-time", f"{T:.4f}", "--step", "0.05",
                    "--output", "flowing")
    s = stops(c["time"], c["flowing"])
    return bool(s) and s[-1] > TURN / omega + 60.0, (s[-1] if s else None)


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    build, out = argv[1], argv[2]
    data = os.path.join(out, "data")
    os.makedirs(data, exist_ok=True)
    lines = ["# narrow drums, Omega = 0.02 rad/s, from rest, 60 s",
             "W [mm]  avalanches  stops  flowing at 60 s  theta at 60 s [deg]"]
    fig, ax = plt.subplots(figsize=(9, 4))
    for w in (17, 31, 56, 110):
        c = drumsim_run(build, os.path.join(data, f"narrow_{w}.csv"), "--set", f"W={w}mm", "--set", "Omega=0.02",
                        "--stop-time", "60", "--step", "0.01", "--output", "theta", "--output", "flowing",
                        "--output", "avalanches")
        lines.append(f"{w:>6}  {int(c['avalanches'][-1]):>10}  {len(stops(c['time'], c['flowing'])):>5}  "
                     f"{int(c['flowing'][-1]):>15}  {DEG * c['theta'][-1]:>19.3f}")
        ax.plot(c["time"], [DEG * v for v in c["theta"]], lw=1, label=f"W = {w} mm")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("theta [deg]")
    ax.set_title("The report's narrow drums never stop here: Omega = 0.02 rad/s, R = 144 mm, from rest", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "narrow.png"), dpi=100)

    lines += ["", "# transition from avalanches to continuous flow, W = 110 mm (Q = Omega R^2 / 2)",
              "order  N  Omega below [rad/s]: avalanching? last stop [s]  Omega above: avalanching? last stop [s]  "
              "Q_c between [mm^2/s]"]
    for order, n, lo, hi in PROBES:
        a_lo, s_lo = avalanching(build, data, order, n, lo)
        a_hi, s_hi = avalanching(build, data, order, n, hi)
        q = f"{1e6 * lo * R * R / 2:.0f} and {1e6 * hi * R * R / 2:.0f}" if a_lo and not a_hi else "not bracketed"
        fmt = lambda s: "never" if s is None else f"{s:.2f}"
        lines.append(f"{order}  {n}  {lo}: {a_lo} {fmt(s_lo)}  {hi}: {a_hi} {fmt(s_hi)}  {q}")

    c = drumsim_run(build, os.path.join(data, "default.csv"), "--scene", os.path.join(TOP, "tools", "scenes", "default.scene"),
                    "--output", "theta_stop", "--output", "flowing")
    last = DEG * c["theta_stop"][-1]
    lines += ["", "# avalanche drop on the default scene (theta_start = 35 deg)",
              f"theta_stop of the last avalanche {last:.3f} deg: drop {35.0 - last:.3f} deg"]
    write_table(out, "departures.txt", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
