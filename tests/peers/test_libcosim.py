# SPDX-License-Identifier: BSD-2-Clause
"""RotatingDrum.fmu under libcosim (the Open Simulation Platform's co-simulation library,
through libcosimpy), against fmpy on the same scene: Omega 0.02 rad/s for 30 s at a 0.01 s
communication step, two avalanches. libcosim keeps time in integer nanoseconds, so its
communication points differ from fmpy's t0 + n h by a few ulps; the FMU accepts a point
within a few ulps of its own time, or 1e-12 relative of it where that is below 1e-6 of the step,
so theta may differ by the time shift times
d(theta)/dt (at most about 1 rad/s during an avalanche) plus round-off: 1e-9 rad bounds it
with a margin of a thousand. Usage: test_libcosim.py RotatingDrum.fmu"""
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

STEP, STOP, OMEGA = 0.01, 30.0, 0.02


def main(fmu):
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}

    ref = simulate_fmu(fmu, start_time=0.0, stop_time=STOP, step_size=STEP, output_interval=STEP,
                       start_values={"Omega": OMEGA}, output=["theta", "avalanches"])

    exe = CosimExecution.from_step_size(step_size=int(round(STEP * 1e9)))
    idx = exe.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="drum"))
    obs = CosimObserver.create_last_value()
    exe.add_observer(observer=obs)
    assert exe.real_initial_value(slave_index=idx, variable_reference=vr["Omega"], value=OMEGA)
    n = int(round(STOP / STEP))
    theta = []
    for _ in range(n):
        assert exe.step(), "libcosim step failed"
        theta.append(obs.last_real_values(slave_index=idx, variable_references=[vr["theta"]])[0])
    theta = np.array(theta)
    expect = ref["theta"][1:n + 1]
    diff = np.abs(theta - expect)
    worst = int(np.argmax(diff))
    print(f"libcosim vs fmpy over {n} steps: max |dtheta| = {diff[worst]:.3e} rad at t = {(worst + 1) * STEP:.2f} s; "
          f"{int(ref['avalanches'][-1])} avalanches")
    assert ref["avalanches"][-1] >= 2, "the scene should cover two avalanches"
    assert diff[worst] <= 1e-9, "libcosim and fmpy disagree"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1])
