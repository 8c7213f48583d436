# SPDX-License-Identifier: BSD-2-Clause
"""The FMU as a third-party host sees it: fmpy's validator finds no problem, and fmpy
simulates the default experiment (shortened) with Omega(t) from an input table.

Usage: test_fmu_fmpy.py path/to/RotatingDrum.fmu
"""
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu


def main(fmu):
    failures = []

    problems = validate_fmu(fmu)
    if problems:
        failures.append("validate_fmu: " + "; ".join(problems))

    md = read_model_description(fmu)
    de = md.defaultExperiment
    if (float(de.startTime), float(de.stopTime), float(de.stepSize)) != (0.0, 600.0, 0.01):
        failures.append(f"DefaultExperiment is {de.startTime}, {de.stopTime}, {de.stepSize}")
    if md.coSimulation is None or md.modelExchange is not None:
        failures.append("expected a Co-Simulation-only FMU")

    # Omega ramps up, holds, reverses: the pile must turn both ways without trouble.
    signals = np.array(
        [(0.0, 0.02), (20.0, 0.02), (20.0, 0.05), (40.0, 0.05), (40.0, -0.03), (60.0, -0.03)],
        dtype=[("time", np.float64), ("Omega", np.float64)],
    )
    result = simulate_fmu(
        fmu,
        start_time=0.0,
        stop_time=60.0,
        step_size=float(de.stepSize),
        output_interval=0.1,
        input=signals,
        output=["theta", "theta_dot", "flux", "torque", "flowing", "avalanches", "depth", "theta_stop"],
        validate=True,
    )
    t, theta = result["time"], result["theta"]
    if abs(t[-1] - 60.0) > 1e-9:
        failures.append(f"simulation ended at t = {t[-1]}")
    if not np.all(np.isfinite(theta)):
        failures.append("theta is not finite everywhere")
    for name in ("theta_dot", "flux", "torque", "depth"):
        if not np.all(np.isfinite(result[name])):
            failures.append(f"{name} is not finite everywhere")
    if abs(theta[0] - 0.5235987755982988) > 1e-12:
        failures.append(f"theta(0) = {theta[0]}, expected theta_0")
    # What the pile does, not only that the numbers are finite. The avalanche period is
    # 11.6 s at 0.02 rad/s and 4.9 s at 0.05 (docs/benchmarks.md), the first release at
    # 4.36 s: 2 releases in the first 20 s, 4 more in the next 20. Reversed at -0.03 rad/s
    # from about 28 deg, the pile needs 35 s to reach -35 deg: none in the last 20 s.
    # Every stop is below theta1 (24.5 deg): a pile is at rest only when each face is within
    # the Coulomb limit mu1, and tan(theta) is a mean of those slopes. At rest theta moves
    # with the drum exactly (fact 1): theta_dot equals the input there, to round-off.
    aval, flowing, stops = result["avalanches"], result["flowing"], np.degrees(result["theta_stop"])
    counts = [int(aval[np.searchsorted(t, b + 1e-9) - 1]) for b in (20.0, 40.0, 60.0)]
    if counts != [2, 6, 6]:
        failures.append(f"releases by t = 20, 40, 60 s: {counts}, expected [2, 6, 6]")
    after = stops[(aval >= 1) & (flowing == 0)]  # theta_0 until the first stop
    if not (np.all(after > 20.0) and np.all(after < 24.5)):
        failures.append(f"theta_stop outside (20, 24.5) deg: {after.min()} to {after.max()}")
    if np.degrees(theta).max() > 35.05:
        failures.append(f"theta reached {np.degrees(theta).max()} deg, past theta_start + the release overshoot")
    omega_in = np.where(t < 20.0, 0.02, np.where(t < 40.0, 0.05, -0.03))
    rest = (flowing == 0) & (np.abs(t - 20.0) > 1e-9) & (np.abs(t - 40.0) > 1e-9)
    worst = np.max(np.abs(result["theta_dot"][rest] - omega_in[rest]))
    if worst > 1e-12:
        failures.append(f"at rest theta_dot differs from Omega by {worst}")
    print(f"ramp and reversal: releases by 20, 40, 60 s {counts}; theta_stop {after.min():.4f} to {after.max():.4f} deg; "
          f"at rest max |theta_dot - Omega| = {worst:.1e} rad/s")

    # A start value set from the host reaches the model.
    r2 = simulate_fmu(fmu, stop_time=1.0, step_size=0.01, start_values={"theta_0": 0.1, "Omega": 0.0},
                      output=["theta"])
    if abs(r2["theta"][-1] - 0.1) > 1e-12:
        failures.append(f"theta_0 = 0.1 and Omega = 0 gave theta(1) = {r2['theta'][-1]}")

    # The quasi_steady level (model = 2) through fmpy's master, with validation: from rest at
    # 0.3 rad/s it turns with the drum to theta_start (35 deg) at t = (35 - 30) deg / 0.3 rad/s
    # = 0.291 s, then settles on its steady angle (relaxation time 0.66 s: after 20 s nothing
    # of the release is left) with the steady flux Omega R^2 / 2 (1e-12 relative: its flux is
    # (Omega - theta_dot) R^2 / 2 and theta_dot is zero to rounding there).
    r3 = simulate_fmu(fmu, stop_time=20.0, step_size=0.01, start_values={"model": 2, "Omega": 0.3},
                      output=["theta", "flux", "flowing"], validate=True)
    q_ss = 0.3 * 0.144**2 / 2
    t3, flow3 = r3["time"], r3["flowing"]
    first = t3[np.argmax(flow3 > 0)]
    if not (0.291 < first < 0.30 + 1e-9 and flow3[-1] == 1):
        failures.append(f"quasi_steady: released at t = {first} s (expected the step after 0.291 s), flowing {flow3[-1]}")
    if abs(r3["flux"][-1] / q_ss - 1) > 1e-12:
        failures.append(f"quasi_steady: flux {r3['flux'][-1]} against Omega R^2 / 2 = {q_ss}")
    print(f"quasi_steady: released at {first:.2f} s; at 20 s theta = {np.degrees(r3['theta'][-1]):.6f} deg, "
          f"flux / (Omega R^2 / 2) - 1 = {r3['flux'][-1] / q_ss - 1:.1e}")

    for f in failures:
        print("FAIL:", f)
    print(f"test_fmu_fmpy: {'all checks passed' if not failures else str(len(failures)) + ' check(s) failed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
