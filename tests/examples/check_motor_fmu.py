# SPDX-License-Identifier: BSD-2-Clause
"""DCMotorPI.fmu as a third-party host sees it, through fmpy:
- fmpy's validator finds no problem;
- every parameter and input starts at the start value of modelDescription.xml (the glue's
  table in motor_vars.h is written by hand, so this is what holds the two together);
- a refused fmi2SetReal keeps the old value;
- the balanced start holds the load exactly: the state is an equilibrium of the plant and
  the controller, so the speed may drift only by the round-off of the propagator;
- the communication step does not matter: the same experiment on 0.1 s, 0.01 s and 1 ms
  steps agrees at the common points to round-off, although the electrical time constant is
  1 ms (each step is solved exactly, the limiter switches located inside it).
Usage: check_motor_fmu.py DCMotorPI.fmu"""
import shutil
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu


def run(md, unzipped, h, stop=2.5, inputs=None):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="m")
    s.instantiate()
    s.setupExperiment(startTime=0.0, stopTime=stop)
    s.enterInitializationMode()
    inputs = inputs or (lambda t: (0.02, 1.6))
    r, tl = inputs(0.0)
    s.setReal([vr["Omega_ref"], vr["T_load"]], [r, tl])
    s.exitInitializationMode()
    rows = {}
    n = round(stop / h)
    for k in range(n + 1):
        t = k * h
        rows[round(t * 1000)] = s.getReal([vr["Omega"], vr["current"], vr["voltage"]])
        if k == n:
            break
        r, tl = inputs(t)
        s.setReal([vr["Omega_ref"], vr["T_load"]], [r, tl])
        s.doStep(t, (k + 1) * h - t)
    s.terminate()
    s.freeInstance()
    return rows


def main(fmu):
    failures = []
    problems = validate_fmu(fmu)
    if problems:
        failures.append("validate_fmu: " + "; ".join(problems))
    md = read_model_description(fmu)
    unzipped = extract(fmu)
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="DCMotorPI", instanceName="t")
        s.instantiate()
        for v in md.modelVariables:
            if v.causality in ("parameter", "input"):
                got = s.getReal([v.valueReference])[0]
                if got != float(v.start):
                    failures.append(f"{v.name} (vr {v.valueReference}) starts at {got}, modelDescription.xml says {v.start}")
        vr_R = next(v.valueReference for v in md.modelVariables if v.name == "R")
        try:
            s.setReal([vr_R], [-1.0])
            failures.append("fmi2SetReal(R = -1) was accepted")
        except Exception:
            pass
        if s.getReal([vr_R])[0] != 1.0:
            failures.append(f"a refused R = -1 changed R to {s.getReal([vr_R])[0]}")
        s.freeInstance()

        steady = run(md, unzipped, 0.01, stop=10.0)
        # The propagator's round-off: terms of size Kp/L ~ 1e5 cancel in each entry, about
        # 1e5 * 1e-16 * |x| per step relative, some 1e-13 rad/s over 1000 steps.
        drift = max(abs(v[0] - 0.02) for v in steady.values())
        if drift > 1e-11:
            failures.append(f"the balanced start drifted by {drift} rad/s")
        if abs(steady[0][1] - 3.2) > 1e-12:
            failures.append(f"initial current {steady[0][1]} A, expected T_load / Kt = 3.2 A")

        def inputs(t):
            return (0.02 if t < 0.5 - 1e-9 else 0.3 if t < 1.5 - 1e-9 else -0.3, 1.6 if t < 1.0 - 1e-9 else 1.0)

        coarse, mid, fine = (run(md, unzipped, h, inputs=inputs) for h in (0.1, 0.01, 0.001))
        worst = 0.0
        for key, c in coarse.items():
            for a, b, scale in zip(c, mid[key], (0.3, 4.0, 24.0)):
                worst = max(worst, abs(a - b) / scale)
            for a, b, scale in zip(mid[key], fine[key], (0.3, 4.0, 24.0)):
                worst = max(worst, abs(a - b) / scale)
        # Exact propagation differs between step sizes by round-off and by the switch instants,
        # located to 1e-14 of the sub-interval: well under 1e-9 of each output's scale.
        if worst > 1e-9:
            failures.append(f"0.1 s, 0.01 s and 1 ms steps differ by {worst} of the output scale")
        print(f"check_motor_fmu: balanced start drift {drift:.1e} rad/s over 10 s; steps 0.1/0.01/0.001 s agree to "
              f"{worst:.1e} of scale")
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
