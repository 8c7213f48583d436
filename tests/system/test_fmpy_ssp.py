# SPDX-License-Identifier: BSD-2-Clause
"""DrumMotor.ssp under fmpy's simulate_ssp against drumsim system --algorithm jacobi, 30 s at
0.01 s: the set point 0 until 0.5 s, then 0.05 rad/s (avalanches every 4.9 s), the pile flat
at theta_0 = 0. fmpy's master is Jacobi but (fmpy 0.3) sets no input before or during
initialization, starts every connector at 0, applies the SSD's connections after the steps
(so its system input reaches the motor one step late), ignores the SSD's ParameterBindings, and
labels each row with the time before the step whose results it holds. The scene is chosen so
that these make no difference: at theta_0 = 0 the pile's torque is 0 and with the set point 0
the motor starts at rest, which is what the zeros say; fmpy's input is handed the set point one
step ahead; the parameters go in as its parameter_set; rows are compared one step shifted.
The tolerance is peer_kit's. Usage: test_fmpy_ssp.py DRUMSIM DrumMotor.ssp WORKDIR"""
import os
import sys
import types

try:
    from fmpy.ssp.simulation import simulate_ssp
except ImportError:
    print("fmpy with SSP support is not installed: skipped")
    sys.exit(77)

import peer_kit

H, STOP, T1, W1 = 0.01, 30.0, 0.5, 0.05


def main(drumsim, ssp, work):
    os.makedirs(work, exist_ok=True)
    scene = os.path.join(work, "fmpy.scene")
    with open(scene, "w") as f:
        f.write(f"[input]\nOmega_ref = steps 0, {T1}: {W1}\n")
    ours = peer_kit.run_drumsim(drumsim, ssp, os.path.join(work, "drumsim.csv"), "--stop-time", str(STOP),
                                "--step", str(H), "--scene", scene, "--set", "drum.theta_0=0")
    ref = lambda t: 0.0 if t < T1 - 1e-9 else W1
    # fmpy initializes the motor with the start values of its inputs: Omega_ref = 0 is what
    # drumsim's start passes it from the system input.
    params = types.SimpleNamespace(parameters=[types.SimpleNamespace(name="drum.theta_0", value=0.0),
                                               types.SimpleNamespace(name="motor.Omega_ref", value=0.0)])
    r = simulate_ssp(ssp, stop_time=STOP, step_size=H, parameter_set=params, input={"Omega_ref": lambda t: ref(t + H)})
    theirs = {name: [float(x) for x in r[name]] for name in r.dtype.names}
    names = [n for n in r.dtype.names if n != "time" and n != "Omega_ref"]
    failures = peer_kit.compare("fmpy simulate_ssp", ours, theirs, names, shift=1)
    releases = sum(1 for a, b in zip(ours["drum.flowing"], ours["drum.flowing"][1:]) if b and not a)
    if releases < 3:
        failures.append(f"only {releases} avalanches in the run: expected the scene to cover three")
    for f in failures:
        print("FAIL:", f)
    print(f"test_fmpy_ssp: {len(theirs['time'])} rows, {releases} avalanches")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
