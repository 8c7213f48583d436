#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The report's Fig. 7: the steady TSS solution's free surface h(x) and yield surface Y(x), in
the frame tilted at theta (the vertical exaggerated) and in the lab frame inside the drum.

    python fig7.py BUILD_DIR OUT_DIR      (BUILD_DIR holds tools/drumsim/drumsim)

writes OUT_DIR/fig7_tss_profile.png. The report does not say which drum, flux or angle its Fig. 7
shows; this one is the report's narrowest Vancouver drum (R = 144 mm, W = 17 mm) at Q = 300 mm2/s
(the flux where the report places the end of avalanching, its Fig. 10), with the report's angle
(the mean slope end to end, eq. 41) and the least-squares one for comparison; every other
parameter is the model's default (docs/model.md section 1). The profile comes from
`drumsim steady --profile` (src/drum_tss.c)."""
import csv
import io
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

W_MM, Q_MM2S, N = 17, 300, 400


def profile(drumsim, angle):
    r = subprocess.run([drumsim, "steady", "--profile", str(N), "--width", f"{W_MM}mm", "--flux", f"{Q_MM2S}mm2/s",
                        "--angle", angle], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"fig7: drumsim steady failed: {r.stderr.strip()}")
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    return {k: [float(row[k]) for row in rows] for k in rows[0]}


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: python fig7.py BUILD_DIR OUT_DIR")
    drumsim = os.path.join(sys.argv[1], "tools", "drumsim", "drumsim")
    os.makedirs(sys.argv[2], exist_ok=True)
    ms = profile(drumsim, "mean-slope")
    ls = profile(drumsim, "least-squares")
    R = ms["x"][-1]
    th = ms["theta"][0]
    mm = lambda v: [1e3 * a for a in v]  # noqa: E731

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1.25, 1]})
    ax1.fill_between(mm(ms["x"]), mm(ms["Y"]), mm(ms["h"]), color="tab:blue", alpha=0.35, label="flowing layer")
    ax1.plot(mm(ms["x"]), mm(ms["h"]), color="tab:blue", lw=1.8, label="free surface h(x)")
    ax1.plot(mm(ms["x"]), mm(ms["Y"]), color="navy", lw=1.2, ls="--", label="yield surface Y(x)")
    ax1.plot(mm(ls["x"]), mm(ls["h"]), color="tab:orange", lw=1.0,
             label=f"h(x), least-squares line (theta = {math.degrees(ls['theta'][0]):.3f} deg)")
    ax1.axhline(0.0, color="grey", lw=0.6)
    ax1.set_xlabel("x along the tilted frame [mm]")
    ax1.set_ylabel("z normal to it [mm] (exaggerated)")
    ax1.set_title(f"A: tilted frame, mean slope theta = {math.degrees(th):.3f} deg (eq. 41)")
    ax1.legend(loc="lower left", fontsize=8)

    # Lab frame: +x runs downhill (gravity drives the flow towards +x, eq. 43), so the frame is
    # the lab's turned by -theta.
    c, s = math.cos(th), math.sin(th)
    lab = lambda x, z: (x * c + z * s, -x * s + z * c)  # noqa: E731
    arc = [(-math.pi * k / 400) for k in range(401)]  # from (R, 0) under the axis to (-R, 0)
    bed_x = list(ms["x"]) + [R * math.cos(a) for a in arc]
    bed_z = list(ms["h"]) + [R * math.sin(a) for a in arc]
    X, Z = zip(*[lab(x, z) for x, z in zip(bed_x, bed_z)])
    ax2.fill(mm(X), mm(Z), color="0.8", label="static bed")
    lay = list(zip(ms["x"], ms["h"])) + list(zip(reversed(ms["x"]), reversed(ms["Y"])))
    LX, LZ = zip(*[lab(x, z) for x, z in lay])
    ax2.fill(mm(LX), mm(LZ), color="tab:blue", alpha=0.6, label="flowing layer")
    t = [2 * math.pi * k / 400 for k in range(401)]
    ax2.plot([1e3 * R * math.cos(a) for a in t], [1e3 * R * math.sin(a) for a in t], color="k", lw=1.2)
    ax2.set_aspect("equal")
    ax2.set_xlabel("horizontal [mm]")
    ax2.set_ylabel("vertical [mm]")
    ax2.set_title("B: lab frame, in the drum (true scale)")
    ax2.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"Steady TSS layer (report section 4.2, Fig. 7): R = {1e3 * R:.0f} mm, W = {W_MM} mm, "
                 f"Q = {Q_MM2S} mm^2/s\ndepth at the centre D(0) = {1e3 * ms['D'][N // 2]:.2f} mm, "
                 f"surface speed there {1e3 * ms['u_surface'][N // 2]:.1f} mm/s")
    fig.tight_layout()
    out = os.path.join(sys.argv[2], "fig7_tss_profile.png")
    fig.savefig(out, dpi=110)
    print(f"fig7: wrote {out}")


if __name__ == "__main__":
    main()
