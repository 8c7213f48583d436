#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Plots a drumsim result: plot_drum.py OUT.csv PNG

Four panels, as in the report's Fig. 10: the pile angle theta(t) in degrees, the flux Q(t) across
the centre line in mm^2/s, the load torque(t) in N m, and the phase portrait d(theta)/dt against
theta (deg/s against deg). Columns are found by name (time, theta, flux, torque, theta_dot, as
drumsim writes them); a missing column leaves its panel empty with a note. A header written by
`drumsim run --display` ("theta [deg]") is read too, its values converted back.

Where the file has them, constant columns of parameters (W, R, N, solver, theta_start) and the
input Omega title the picture; theta_start and theta_stop are marked on the angle and the phase
portrait; the time-mean flux is drawn against Omega R^2 / 2, the flux that the drum's rotation
carries across the centre line, which the mean must equal for the pile to stay where it is. The
mean is taken over whole cycles, from the second release to the last, so that the start from
rest does not weigh in."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi
# Display units drumsim --display may write, back to the unit of the model's values.
TO_MODEL_UNIT = {"deg": 1.0 / DEG, "mm": 1e-3, "deg/s": 1.0 / DEG}


def read_columns(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if not rows:
        raise SystemExit(f"plot_drum: {path} is empty, expected a header line and rows of numbers")
    names, scales = [], []
    for n in rows[0]:
        n = n.strip()
        scale = 1.0
        if n.endswith("]") and " [" in n:
            n, unit = n[:-1].split(" [", 1)
            scale = TO_MODEL_UNIT.get(unit, 1.0)
        names.append(n)
        scales.append(scale)
    cols = {n: [] for n in names}
    for lineno, row in enumerate(rows[1:], start=2):
        if len(row) != len(names):
            raise SystemExit(f"plot_drum: {path} line {lineno}: {len(row)} fields, expected {len(names)} as in the header")
        for n, scale, v in zip(names, scales, row):
            try:
                cols[n].append(scale * float(v))
            except ValueError:
                raise SystemExit(f"plot_drum: {path} line {lineno}, column {n!r}: {v!r} is not a number")
    return names, cols


def releases(t, flowing):
    """Times at which the flow starts (flowing goes from 0 to nonzero)."""
    return [t[i] for i in range(1, len(t)) if flowing[i] and not flowing[i - 1]]


def time_mean(t, y, a, b):
    """Trapezoidal mean of y over [a, b] on the samples inside it (the grid may be uneven)."""
    area = span = 0.0
    for i in range(1, len(t)):
        if t[i - 1] >= a and t[i] <= b:
            dt = t[i] - t[i - 1]
            area += 0.5 * (y[i] + y[i - 1]) * dt
            span += dt
    return area / span if span > 0 else float("nan")


# the values of the FMU's parameter solver (modelDescription.xml)
SOLVERS = {1.0: "auto", 2.0: "projection", 3.0: "cvode"}


def title_of(src, cols):
    def first(name):
        return cols[name][0] if name in cols and cols[name] else None
    parts = []
    for name, scale, fmt in (("W", 1e3, "W = {:g} mm"), ("R", 1e3, "R = {:g} mm"), ("Omega", 1.0, "Omega = {:g} rad/s"),
                             ("N", 1.0, "N = {:g}"), ("solver", 1.0, "solver {:g}")):
        v = first(name)
        if v is not None:
            if name == "Omega" and max(cols[name]) != min(cols[name]):
                parts.append(f"Omega {min(cols[name]):g} to {max(cols[name]):g} rad/s")
            elif name == "solver" and v in SOLVERS:
                parts.append(f"solver {SOLVERS[v]}")
            else:
                parts.append(fmt.format(scale * v))
    return src + ("\n" + ", ".join(parts) if parts else "")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    src, png = argv[1], argv[2]
    names, cols = read_columns(src)
    if "time" not in cols:
        print(f"plot_drum: {src} has no 'time' column (columns: {', '.join(names)})", file=sys.stderr)
        return 2
    t = cols["time"]
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    notes = []

    def panel(a, name, scale, ylabel, title):
        if name in cols:
            a.plot(t, [scale * v for v in cols[name]], lw=1)
        else:
            notes.append(name)
            a.text(0.5, 0.5, f"no column '{name}'", ha="center", va="center", transform=a.transAxes)
        a.set_xlabel("t [s]")
        a.set_ylabel(ylabel)
        a.set_title(title)
        a.grid(True, alpha=0.3)

    panel(ax[0][0], "theta", DEG, "theta [deg]", "pile angle")
    marks = []  # (angle in deg, label, style) for the angle panel and the phase portrait
    if "theta_start" in cols and cols["theta_start"]:
        marks.append((DEG * cols["theta_start"][0], f"theta_start = {DEG * cols['theta_start'][0]:.2f} deg", "--"))
    stopped = "flowing" in cols and any(a and not b for a, b in zip(cols["flowing"], cols["flowing"][1:]))
    if "theta_stop" in cols and cols["theta_stop"] and stopped:  # before any stop it is only theta_0
        marks.append((DEG * cols["theta_stop"][-1], f"theta_stop = {DEG * cols['theta_stop'][-1]:.2f} deg (last)", ":"))
    for angle, label, style in marks:
        ax[0][0].axhline(angle, ls=style, color="gray", lw=1, label=label)
    if marks:
        ax[0][0].legend(loc="lower right", fontsize=8)
    panel(ax[0][1], "flux", 1e6, "Q [mm$^2$/s]", "flux across the centre line")
    if "flux" in cols and len(t) > 1:
        starts = releases(t, cols["flowing"]) if "flowing" in cols else []
        a, b, what = (starts[1], starts[-1], f"mean, releases 2 to {len(starts)}") if len(starts) >= 3 else \
            (t[0], t[-1], "mean over the run")
        q = time_mean(t, cols["flux"], a, b)
        ax[0][1].axhline(1e6 * q, color="C1", lw=1.2, label=f"{what}: {1e6 * q:.1f} mm$^2$/s")
        if "Omega" in cols and "R" in cols:
            ref = time_mean(t, cols["Omega"], a, b) * cols["R"][0] ** 2 / 2
            ax[0][1].axhline(1e6 * ref, color="C2", ls="--", lw=1.2,
                             label=f"Omega R$^2$/2 = {1e6 * ref:.1f} mm$^2$/s ({100 * (q / ref - 1):+.2f} %)")
        ax[0][1].legend(loc="upper right", fontsize=8)
    panel(ax[1][0], "torque", 1.0, "torque [N m]", "load torque")
    a = ax[1][1]
    if "theta" in cols and "theta_dot" in cols:
        a.plot([DEG * v for v in cols["theta"]], [DEG * v for v in cols["theta_dot"]], lw=1)
    else:
        missing = [n for n in ("theta", "theta_dot") if n not in cols]
        notes += [n for n in missing if n not in notes]
        a.text(0.5, 0.5, "no column " + " or ".join(f"'{n}'" for n in missing), ha="center", va="center",
               transform=a.transAxes)
    for angle, label, style in marks:
        a.axvline(angle, ls=style, color="gray", lw=1, label=label)
    if marks:
        a.legend(loc="best", fontsize=8)
    a.set_xlabel("theta [deg]")
    a.set_ylabel("d(theta)/dt [deg/s]")
    a.set_title("phase portrait")
    a.grid(True, alpha=0.3)
    fig.suptitle(title_of(src, cols))
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    for n in notes:
        print(f"plot_drum: note: {src} has no column '{n}'; its panel is left empty", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
