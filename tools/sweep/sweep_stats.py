# SPDX-License-Identifier: BSD-2-Clause
"""Cycle statistics of one run of RotatingDrum: what a point of the sweep returns.

A cycle runs from one release of the pile to the next. At rest the pile turns with the drum,
theta = theta_rest + Omega (t - t_rest) exactly (docs/model.md, section 5, fact 1), so the
release time between the last sample at rest and the first sample flowing is known exactly:
where |theta| reaches theta_start. Those times bound the cycles and are inserted into the
series, so that the means over whole cycles integrate the rest phase exactly (the series is
linear there) and the flowing phase with the trapezoidal rule on the recorded grid.
"""
import math

import numpy as np

NAN = float("nan")


def release_times(t, theta, flowing, aval, omega, theta_start):
    """The time of each release recorded in the series (the FMU's avalanche counter goes up)."""
    out = []
    jumps = np.nonzero(np.diff(aval) > 0)[0]
    for i in jumps:
        # Before the release the pile rests, so theta is exactly linear in time up to theta_start;
        # the margin absorbs the rounding of theta. A pile that stopped and released again
        # within one step has no rest sample: the release is placed at the step's end.
        dt = t[i + 1] - t[i]
        gap = (theta_start - abs(theta[i])) / abs(omega)
        if flowing[i] == 0 and -1e-9 * dt <= gap <= dt * (1 + 1e-9):
            out.append(t[i] + min(max(gap, 0.0), dt))
        else:
            out.append(t[i + 1])
    return out


def _with_points(t, y, extra_t, extra_y):
    """The series with the points (extra_t, extra_y) merged in, in time order."""
    tt = np.concatenate([t, np.asarray(extra_t, dtype=float)])
    yy = np.concatenate([y, np.asarray(extra_y, dtype=float)])
    order = np.argsort(tt, kind="stable")
    return tt[order], yy[order]


def _window(t, y, a, b):
    """Samples of the piecewise-linear series y(t) over [a, b], both ends included."""
    inside = (t > a) & (t < b)
    tt = np.concatenate([[a], t[inside], [b]])
    yy = np.concatenate([[np.interp(a, t, y)], y[inside], [np.interp(b, t, y)]])
    return tt, yy


def _mean(tt, yy):
    span = tt[-1] - tt[0]
    if span <= 0:
        return float(yy[0])
    return float(np.sum((yy[1:] + yy[:-1]) * np.diff(tt)) / (2.0 * span))


def cycle_stats(series, omega, theta_start, t_cut):
    """The row of statistics of one run, after the transient t_cut.

    regime: "avalanching" when at least one whole cycle (two releases) lies after t_cut and the
    pile did not flow on for longer than two mean periods after the last release; "continuous"
    when the pile never rests after t_cut; "mixed" otherwise (it rested after t_cut, then flowed
    on for good, or released only once). Avalanching statistics are over the whole cycles, the
    others over [t_cut, end].
    """
    t, theta, flowing = series["time"], series["theta"], series["flowing"]
    aval, torque, stop = series["avalanches"], series["torque"], series["theta_stop"]
    rel = release_times(t, theta, flowing, aval, omega, theta_start)
    win = [r for r in rel if r >= t_cut]
    t_end = float(t[-1])
    rested_after_cut = bool(np.any((t >= t_cut) & (flowing == 0)))
    regime, a, b = "mixed", t_cut, t_end
    if len(win) >= 2:
        period = (win[-1] - win[0]) / (len(win) - 1)
        after = (t > win[-1]) & (flowing == 0)
        if np.any(after) or t_end - win[-1] <= 2.0 * period:
            regime, a, b = "avalanching", win[0], win[-1]
    elif not rested_after_cut:
        regime = "continuous"
    sign = math.copysign(1.0, omega)
    tt, th = _with_points(t, theta, rel, [sign * theta_start] * len(rel))
    wt, wth = _window(tt, th, a, b)
    row = {
        "regime": regime,
        "avalanches": int(aval[-1]),
        "cycles": len(win) - 1 if regime == "avalanching" else 0,
        "theta_max": float(np.max(wth)),
        "theta_mean": _mean(wt, wth),
        "theta_min": float(np.min(wth)),
        "torque_mean": _mean(*_window(t, torque, a, b)),
        "period": NAN,
        "theta_stop": NAN,
    }
    if regime == "avalanching":
        row["period"] = float(b - a) / row["cycles"]
        # Each cycle's stop angle, read at the last sample before the release that ends it.
        stops = [stop[np.searchsorted(t, r, side="right") - 1] for r in win[1:]]
        row["theta_stop"] = float(np.mean(stops))
    return row
