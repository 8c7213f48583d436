#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The report's Fig. 2: theta(t) at Omega = 0.019, 0.034, 0.049, 0.064 and 0.079 rad/s.

    fig2.py BUILD_DIR OUT_DIR

Runs tools/scenes/fig2_omega_*.scene (Vancouver drum, 2 mm beads, the model's default width)
through RotatingDrum.fmu with drumsim, writes OUT_DIR/fig2.png and OUT_DIR/fig2.txt, the
statistics of each trace the report extracts: theta_max, theta_min (the mean local maximum
and minimum, from the second release on) and <theta> (the time mean over whole cycles)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from common import DEG, TOP, drumsim_run, stops, write_table  # noqa: E402

OMEGAS = ("0.019", "0.034", "0.049", "0.064", "0.079")


def releases(t, flowing):
    return [t[i] for i in range(1, len(t)) if flowing[i] and not flowing[i - 1]]


def stats(c):
    t, th, fl = c["time"], [DEG * v for v in c["theta"]], c["flowing"]
    rel = releases(t, fl)
    # whole cycles from the second release to the last: the start from theta_0 does not weigh in
    a, b = (rel[1], rel[-1]) if len(rel) >= 3 else (t[len(t) // 2], t[-1])
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    mean = sum(0.5 * (th[i] + th[i - 1]) * (t[i] - t[i - 1]) for i in idx[1:]) / (t[idx[-1]] - t[idx[0]])
    inner = th[idx[0]:idx[-1] + 1]
    maxima = [inner[i] for i in range(1, len(inner) - 1) if inner[i - 1] < inner[i] >= inner[i + 1]]
    minima = [inner[i] for i in range(1, len(inner) - 1) if inner[i - 1] > inner[i] <= inner[i + 1]]
    mx = sum(maxima) / len(maxima) if maxima else max(inner)
    mn = sum(minima) / len(minima) if minima else min(inner)
    return dict(avalanches=int(c["avalanches"][-1]), stops=len(stops(t, fl)), flowing_at_end=int(fl[-1]),
                theta_max=mx, theta_min=mn, mean=mean)


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    build, out = argv[1], argv[2]
    data = os.path.join(out, "data")
    os.makedirs(data, exist_ok=True)
    fig, axes = plt.subplots(len(OMEGAS), 1, figsize=(9, 10), sharex=True)
    lines = ["Omega [rad/s]  avalanches  stops  flowing_at_end  theta_max [deg]  theta_min [deg]  <theta> [deg]"]
    for ax, om in zip(axes, OMEGAS):
        scene = os.path.join(TOP, "tools", "scenes", f"fig2_omega_{om}.scene")
        c = drumsim_run(build, os.path.join(data, f"fig2_{om}.csv"), "--scene", scene, "--refine", "0.01")
        s = stats(c)
        lines.append(f"{om:>13}  {s['avalanches']:>10}  {s['stops']:>5}  {s['flowing_at_end']:>14}  "
                     f"{s['theta_max']:>15.2f}  {s['theta_min']:>15.2f}  {s['mean']:>13.2f}")
        ax.plot(c["time"], [DEG * v for v in c["theta"]], lw=0.8)
        ax.axhline(s["mean"], color="C1", lw=0.8, ls="--", label=f"<theta> = {s['mean']:.2f} deg")
        ax.set_ylabel("theta [deg]")
        ax.set_title(f"Omega = {om} rad/s: {s['avalanches']} avalanches", fontsize=9)
        ax.legend(loc="lower right", fontsize=7)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Fig. 2 reproduced: theta(t), R = 144 mm, W = 110 mm, d = 2 mm, from rest at 30 deg")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2.png"), dpi=100)
    write_table(out, "fig2.txt", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
