# SPDX-License-Identifier: BSD-2-Clause
"""DrumMotor's components under libcosim (libcosimpy reads the SSP itself) against drumsim
system --algorithm jacobi on the same file, 30 s at 0.01 s, set point 0.02 rad/s (the motor's
start value), the pile at its default 30 deg. libcosim reads only connections between
components, so the file is DrumMotor.ssp without its system input (make_ssp.py
--no-system-input). Its fixed-step algorithm is Jacobi; it starts the components with the
connections propagated in initialization mode, as drumsim does. Its observer gives, after the
step that ends at t_{k+1}, the outputs there and each input as it was during the step; drumsim's
row at t_k has those inputs. The tolerance is peer_kit's.
Usage: test_libcosim_ssp.py DRUMSIM make_ssp.py RotatingDrum.fmu DCMotorPI.fmu WORKDIR"""
import os
import subprocess
import sys

try:
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
except ImportError:
    print("libcosimpy is not installed: skipped")
    sys.exit(77)

import peer_kit

H, STOP = 0.01, 30.0


def main(drumsim, make_ssp, drum_fmu, motor_fmu, work):
    os.makedirs(work, exist_ok=True)
    ssp = os.path.join(work, "DrumMotor_components.ssp")
    subprocess.run([sys.executable, make_ssp, "--drum", drum_fmu, "--motor", motor_fmu, "-o", ssp,
                    "--no-system-input", "--stop-time", str(STOP)], check=True)
    ours = peer_kit.run_drumsim(drumsim, ssp, os.path.join(work, "drumsim.csv"), "--step", str(H))
    exe = CosimExecution.from_ssp_file(ssp, step_size=int(round(H * 1e9)))
    obs = CosimObserver.create_last_value()
    exe.add_observer(observer=obs)
    idx = {name: exe.slave_index_from_instance_name(name) for name in ("motor", "drum")}
    vrs = {}
    for name, fmu in (("motor", motor_fmu), ("drum", drum_fmu)):
        md = read_model_description(fmu)
        vrs[name] = {v.name: v.valueReference for v in md.modelVariables}
    outputs = {"motor": ["Omega", "current", "voltage"], "drum": ["torque", "theta", "flux"]}
    inputs = {"motor": ["T_load"], "drum": ["Omega"]}
    theirs = {f"{c}.{v}": [] for c in outputs for v in outputs[c] + inputs[c]}
    for _ in range(int(round(STOP / H))):
        if not exe.step():
            raise SystemExit("libcosim: a step failed")
        for c in outputs:
            names = outputs[c] + inputs[c]
            values = obs.last_real_values(slave_index=idx[c], variable_references=[vrs[c][n] for n in names])
            for n, x in zip(names, values):
                theirs[f"{c}.{n}"].append(x)
    out_names = [f"{c}.{v}" for c in outputs for v in outputs[c]]
    in_names = [f"{c}.{v}" for c in inputs for v in inputs[c]]
    failures = peer_kit.compare("libcosim (outputs)", ours, theirs, out_names, shift=1)
    failures += peer_kit.compare("libcosim (inputs)", ours, theirs, in_names, shift=0)
    if abs(theirs["motor.current"][0] * 0.5 - theirs["drum.torque"][0]) > 0.01:
        failures.append("libcosim's start is not balanced: expected the motor to hold the pile's torque at once")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:6]))
