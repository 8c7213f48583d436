# SPDX-License-Identifier: BSD-2-Clause
"""fmpy and a C host give the same answer: the scene Omega = 0.02 -> 0.3 -> 0.02 rad/s
(jumps at 20 s and 40 s, 60 s in all), which crosses from avalanching to continuous flow and
back, run by fmpy.simulate_fmu (output_interval = 0.01 s, the communication step of fmpy's
co-simulation loop) and by fmpy_scene (a C harness on fmu_testkit that replays fmpy's time
grid and input interpolation). They run the same FMU binary on the same grid with the same
inputs, so theta, theta_dot, flux, flowing and avalanches must agree bit for bit. What this shows is that the FMU's answer depends on nothing but
its inputs and calls (not on the host, the load path, or the reading of outputs between
steps); the physics is checked on fmpy's result below and in the other physics tests.

Why inputs could differ, and how it is ruled out: fmpy interpolates a continuous input
linearly between table rows, computing w0 v0 + (1 - w0) v1 in floating point, which for a
constant segment need not give the constant exactly; a repeated time row is a jump, and at
the jump's time the value after it is applied (after_event). The model restarts its solver
whenever Omega changes value, even by one ulp, and a restart changes the step sequence, so
an input differing in the last bit would move theta by the solver tolerance (~1e-7 rad), not
by round-off. The C harness replays fmpy's arithmetic (see fmpy_scene.c), and the test first
checks that the Omega each host applied (recorded after each step) is identical, bit for bit,
at every communication point; the jumps sit on grid points (t = 2000 * 0.01 = 20.0 exactly).
Given identical inputs, times and call sequence, any theta difference would mean the FMU
depends on something else (host, load path, reading outputs between steps).

Also checked, on fmpy's result: the regimes were crossed (two releases in the first 20 s,
continuous flow after the switch to 0.3 rad/s, and the flux at 40 s within rtol = 1e-6 of
Omega R^2 / 2 (the steady identity, which test_phys_steady derives). 40 s is 18 s, 27 relaxation
times, after CVODE took over the continuous flow, so the transient itself is down to e^-27; what
is left is CVODE's own error, which its local error test keeps within rtol of its solution.
Measured: 1e-12 to 2e-10 between 40 and 60 s, moving with every change of the flowing stepper
that moves the hand-over, so the bound is rtol, not a measured value.

Usage: test_phys_fmpy.py RotatingDrum.fmu path/to/fmpy_scene path/to/RotatingDrum.so
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from fmpy import simulate_fmu

ROWS = [(0.0, 0.02), (20.0, 0.02), (20.0, 0.3), (40.0, 0.3), (40.0, 0.02), (60.0, 0.02)]
STOP, DT = 60.0, 0.01


def main(fmu, harness, so):
    failures = []
    w0 = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "c_host.csv")
        args = [harness, so, csv, "0", repr(STOP), repr(DT)] + [f"{t!r}:{v!r}" for t, v in ROWS]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stdout, r.stderr)
            print("FAIL: fmpy_scene failed")
            return 1
        c = np.genfromtxt(csv, delimiter=",", names=True)
    w1 = time.monotonic()
    signals = np.array(ROWS, dtype=[("time", np.float64), ("Omega", np.float64)])
    res = simulate_fmu(fmu, start_time=0.0, stop_time=STOP, step_size=DT, output_interval=DT, input=signals,
                       output=["Omega", "theta", "theta_dot", "flux", "flowing", "avalanches"])
    w2 = time.monotonic()

    if len(res) != len(c):
        failures.append(f"fmpy recorded {len(res)} rows, the C host {len(c)}")
    n = min(len(res), len(c))
    if not np.array_equal(res["time"][:n], c["time"][:n]):
        failures.append("the time grids differ, max %.3g" % np.max(np.abs(res["time"][:n] - c["time"][:n])))
    d_omega = res["Omega"][:n] != c["Omega"][:n]
    if d_omega.any():
        i = int(np.argmax(d_omega))
        failures.append(f"Omega differs at {int(d_omega.sum())} points, first at t = {c['time'][i]:.2f}: "
                        f"fmpy {res['Omega'][i]!r}, C {c['Omega'][i]!r}")
    d = np.abs(res["theta"][:n] - c["theta"][:n])
    i = int(np.argmax(d))
    identical = bool(np.all(res["theta"][:n] == c["theta"][:n]))
    print(f"{n} points: max |theta_fmpy - theta_C| = {d[i]:.3g} rad at t = {c['time'][i]:.2f} s "
          f"({'bit-identical' if identical else 'not bit-identical'}); bit for bit required")
    if not identical:
        failures.append(f"theta differs by {d[i]:.3g} rad at t = {c['time'][i]:.2f} s")
    # the other outputs: the same binary, inputs and call sequence give the same bits
    for name in ("theta_dot", "flux", "flowing", "avalanches"):
        if not np.array_equal(res[name][:n], c[name][:n]):
            dd = np.max(np.abs(res[name][:n] - c[name][:n]))
            failures.append(f"{name} not bit-identical between the hosts (max difference {dd:.3g})")
        else:
            print(f"  {name}: bit-identical at every point")

    # the regimes were crossed
    t, aval, flowing, flux = res["time"], res["avalanches"], res["flowing"], res["flux"]
    R = 0.144
    a20 = int(aval[np.searchsorted(t, 20.0)])
    cont = (t > 25.0) & (t <= 40.0)
    i40 = int(np.searchsorted(t, 40.0))
    q_rel = flux[i40] / (0.3 * R * R / 2) - 1
    print(f"avalanches by 20 s: {a20}; flowing throughout 25-40 s: {bool(flowing[cont].all())}; "
          f"flux at 40 s: {flux[i40]:.6g} m2/s (Omega R^2/2 relative {q_rel:+.2e}); at 60 s: avalanches "
          f"{int(aval[-1])}, flowing {bool(flowing[-1])}, theta {np.degrees(res['theta'][-1]):.4f} deg")
    if a20 != 2:
        failures.append(f"{a20} releases in the first 20 s, expected 2 (at 4.36 and 15.9 s)")
    if not flowing[cont].all():
        failures.append("the flow stopped at Omega = 0.3 rad/s")
    if abs(q_rel) > 1e-6:
        failures.append(f"flux at 40 s is {q_rel:+.2e} relative off Omega R^2 / 2")
    print(f"wall time: C host {w1 - w0:.2f} s, fmpy {w2 - w1:.2f} s")
    for f in failures:
        print("FAIL:", f)
    print("test_phys_fmpy:", "all checks passed" if not failures else f"{len(failures)} check(s) failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
