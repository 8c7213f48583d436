#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The report's Fig. 8: snapshots of one avalanche of the inertial model, surface and depth.

    fig8.py BUILD_DIR OUT_DIR

BUILD_DIR/tools/reproduction/avalanche_profiles prints the profiles (the FMU reports scalars
only) of the second avalanche at the defaults (Omega = 0.02 rad/s, W = 110 mm, N = 200).
Writes OUT_DIR/fig8.png: top, the free surface in the lab frame with the base of the flowing
layer (the surface lowered by the depth D, perpendicular to the pile line); bottom, D(x); and
OUT_DIR/fig8.txt, the avalanche's duration, its drop in theta and its deepest layer.

The pile frame is rotated by theta into the lab frame so that the flow, towards +x in the pile
frame (docs/model.md section 2: the drive is tan(theta) - dh/dx), runs downhill to the right."""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from common import DEG, read_csv, run, tool, write_table  # noqa: E402

SNAPSHOTS = 8


def to_lab(x, h, theta):
    c, s = math.cos(theta), math.sin(theta)
    return [xi * c + hi * s for xi, hi in zip(x, h)], [-xi * s + hi * c for xi, hi in zip(x, h)]


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    build, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    text = run([tool(build, "tools", "reproduction", "avalanche_profiles"), f"snapshots={SNAPSHOTS}"])
    header = [ln for ln in text.splitlines() if ln.startswith("#")]
    c = read_csv(text, text=True)
    snaps = sorted(set(int(s) for s in c["snapshot"]))
    fig, (top, bot) = plt.subplots(2, 1, figsize=(9, 9), gridspec_kw=dict(height_ratios=[1.3, 1]))
    R = -c["x"][0]
    phi = [2 * math.pi * k / 360 for k in range(361)]
    top.plot([1e3 * R * math.cos(p) for p in phi], [1e3 * R * math.sin(p) for p in phi], color="k", lw=0.8)
    cmap = plt.get_cmap("viridis")
    rows = []
    for k in snaps:
        idx = [i for i, s in enumerate(c["snapshot"]) if int(s) == k]
        t, theta = c["t"][idx[0]], c["theta"][idx[0]]
        x, h, D = [c["x"][i] for i in idx], [c["h"][i] for i in idx], [c["D"][i] for i in idx]
        col = cmap(k / max(1, len(snaps) - 1))
        X, Y = to_lab(x, h, theta)
        Xb, Yb = to_lab(x, [hi - di for hi, di in zip(h, D)], theta)
        lab = f"t = {t:.3f} s, theta = {DEG * theta:.1f} deg"
        top.plot([1e3 * v for v in X], [1e3 * v for v in Y], color=col, lw=1.2, label=lab)
        top.plot([1e3 * v for v in Xb], [1e3 * v for v in Yb], color=col, lw=0.8, ls=":")
        bot.plot([1e3 * v for v in x], [1e3 * v for v in D], color=col, lw=1.2, label=lab)
        rows.append((t, DEG * theta, 1e3 * max(D)))
    top.set_aspect("equal")
    top.set_xlabel("X [mm] (lab frame)")
    top.set_ylabel("Y [mm]")
    top.set_title("free surface (solid) and base of the flowing layer (dotted)", fontsize=9)
    top.legend(fontsize=7, loc="upper right")
    top.grid(True, alpha=0.3)
    bot.set_xlabel("x [mm] (along the pile line)")
    bot.set_ylabel("depth D [mm]")
    bot.set_title("depth of the flowing layer, D(U) of eq. 82", fontsize=9)
    bot.grid(True, alpha=0.3)
    fig.suptitle("Fig. 8 reproduced: one avalanche, R = 144 mm, W = 110 mm, Omega = 0.02 rad/s, N = 200")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8.png"), dpi=100)
    lines = [h.lstrip("# ") for h in header] + ["t [s]  theta [deg]  max D [mm]"]
    lines += [f"{t:.4f}  {th:.3f}  {d:.2f}" for t, th, d in rows]
    write_table(out, "fig8.txt", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
