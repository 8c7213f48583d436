#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Plots a `drumsim system` run of DrumMotor.ssp: plot_drum_motor.py OUT.csv PNG

Four panels over time: the drum's speed against the set point while it avalanches (the
y-axis close around the set point, so that the ripple each avalanche puts on the speed shows);
the speed over the whole run, with the step of the set point; the motor's current and the
pile's torque (on its own axis, scaled by Kt so that a current that holds the torque lies on
it); and the two seconds after the step: speed, current and voltage while the limiter holds
the voltage at V_max. The columns are found by name: Omega_ref, motor.Omega, motor.current,
motor.voltage, drum.torque, drum.flowing."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KT = 0.5  # DCMotorPI's default torque constant [N.m/A]


def main(path, png):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    col = {n: i for i, n in enumerate(rows[0])}
    need = ["time", "Omega_ref", "motor.Omega", "motor.current", "drum.torque"]
    missing = [n for n in need if n not in col]
    if missing:
        raise SystemExit(f"plot_drum_motor: {path} has no column {', '.join(missing)}: expected a drumsim system run "
                         "of DrumMotor.ssp")
    data = {n: [float(r[col[n]]) for r in rows[1:]] for n in col}
    t, w, ref = data["time"], data["motor.Omega"], data["Omega_ref"]
    # The slow part: until the set point first changes.
    end = next((k for k, x in enumerate(ref) if x != ref[0]), len(t))
    fig, ax = plt.subplots(4, 1, figsize=(10, 13), sharex=False)
    ax[0].plot(t[:end], w[:end], lw=0.8, label="motor.Omega (drum speed)")
    ax[0].plot(t[:end], ref[:end], "k--", lw=0.8, label="Omega_ref")
    if "drum.flowing" in data:
        flowing = data["drum.flowing"]
        starts = [t[k] for k in range(1, end) if flowing[k] and not flowing[k - 1]]
        for s in starts:
            ax[0].axvline(s, color="0.8", lw=0.6, zorder=0)
        ax[0].set_title(f"Speed at the set point {ref[0]:g} rad/s: {len(starts)} avalanches (grey lines at each release)")
    ax[0].set_ylabel("rad/s")
    ax[0].legend(loc="upper right")
    ax[1].plot(t, w, lw=0.8, label="motor.Omega")
    ax[1].plot(t, ref, "k--", lw=0.8, label="Omega_ref")
    ax[1].set_ylabel("rad/s")
    ax[1].set_title("Speed over the run, with the step of the set point")
    ax[1].legend(loc="upper left")
    ax[2].plot(t, data["motor.current"], lw=1.6, color="C1", label="motor.current [A]")
    ax[2].set_ylabel("current [A]")
    tw = ax[2].twinx()
    tw.plot(t, data["drum.torque"], lw=0.7, color="C2", label="drum.torque [N.m]")
    lo, hi = ax[2].get_ylim()
    tw.set_ylim(lo * KT, hi * KT)
    tw.set_ylabel("torque [N.m] (axis scaled by Kt)")
    ax[2].set_title("Current and the pile's torque (positive opposes positive Omega)")
    lines = ax[2].get_lines() + tw.get_lines()
    ax[2].legend(lines, [l.get_label() for l in lines], loc="upper left")
    if end < len(t):
        sel = [k for k in range(len(t)) if t[end] - 0.5 <= t[k] <= t[end] + 2.0]
        ts = [t[k] for k in sel]
        ax[3].plot(ts, [data["motor.current"][k] for k in sel], color="C1", label="motor.current [A]")
        if "motor.voltage" in data:
            ax[3].plot(ts, [data["motor.voltage"][k] for k in sel], color="C3", label="motor.voltage [V]")
        sw = ax[3].twinx()
        sw.plot(ts, [w[k] for k in sel], color="C0", label="motor.Omega [rad/s]")
        sw.set_ylabel("rad/s")
        ax[3].set_title(f"The step to {ref[end]:g} rad/s at {t[end]:g} s")
        lines = ax[3].get_lines() + sw.get_lines()
        ax[3].legend(lines, [l.get_label() for l in lines], loc="center right")
    ax[3].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"plot_drum_motor: {png}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
