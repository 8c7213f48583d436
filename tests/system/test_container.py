# SPDX-License-Identifier: BSD-2-Clause
"""The pair as one FMU: fmpy's container FMU (fmpy.container_fmu) of DCMotorPI and
RotatingDrum, with the connections of DrumMotor.ssp inside (motor Omega -> drum Omega, drum
torque -> motor T_load) and the set point as its input, run with `drumsim run` for 30 s at
0.01 s (its internal step), against drumsim system --algorithm jacobi at 0.02 rad/s.

What the container does (fmpy 0.3.32): it starts its components with their connections set in
initialization mode (the start is balanced) and steps them in Jacobi order. Two defects of that
version are worked around here: a connection's type is written "Real", which the container's
binary refuses (it wants "Float64"), and it reads the container's value reference k as its
variable k - 1, so a variable "time" (independent) comes first.

Until the first release (4.38 s) it agrees with drumsim to round-off, and the test holds it to
that (1e-12 of scale, as for the other peers over so few steps). From the release on, the two
runs differ by 1e-6 rad, which the container's schedule inside a step causes (not looked into
further); the projection stepper is then what separates them, and two of its step sequences
differ by its temporal error, under 1e-5 deg (1.7e-7 rad) per avalanche at N = 200
(docs/accuracy.md), carried from cycle to cycle through the release angle: over the three
avalanches of 30 s, a bound of 2e-5 rad on theta (a hundred times the per-avalanche error) and
the torque's 3.2 N.m/rad times that, 6e-5 N.m.
Usage: test_container.py DRUMSIM DrumMotor.ssp RotatingDrum.fmu DCMotorPI.fmu WORKDIR"""
import os
import pathlib
import subprocess
import sys
import uuid

try:
    import attrs
    from fmpy import read_model_description
    from fmpy.container_fmu import Configuration
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component, Connection
    from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown
except ImportError:
    print("fmpy has no container_fmu: skipped")
    sys.exit(77)

import peer_kit

H, STOP, RELEASE = 0.01, 30.0, 4.38


def build(drum_fmu, motor_fmu, target, work):
    motor_f, drum_f = pathlib.Path(motor_fmu), pathlib.Path(drum_fmu)
    mmd, dmd = read_model_description(motor_f), read_model_description(drum_f)
    mv = {v.name: v for v in mmd.modelVariables}
    dv = {v.name: v for v in dmd.modelVariables}
    motor = Component(name="motor", filename=motor_f, modelDescription=mmd)
    drum = Component(name="drum", filename=drum_f, modelDescription=dmd)

    def var(name, causality, start=None):
        v = ModelVariable(name=name, type="Real", causality=causality, variability="continuous")
        v.start = start
        return v

    exposed = [("Omega_ref", "input", motor, mv["Omega_ref"], "0.02"), ("Omega", "output", motor, mv["Omega"], None),
               ("current", "output", motor, mv["current"], None), ("torque", "output", drum, dv["torque"], None),
               ("theta", "output", drum, dv["theta"], None)]
    cvars = [var(n, c, s) for n, c, _, _, s in exposed]
    maps = {cv: [(comp, v)] for cv, (_, _, comp, v, _) in zip(cvars, exposed)}
    first = ModelVariable(name="time", type="Real", causality="independent", variability="continuous")
    md = ModelDescription(fmiVersion="2.0", modelName="DrumMotor", instantiationToken="{" + str(uuid.uuid4()) + "}",
                          coSimulation=CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=H,
                                                    canHandleVariableCommunicationStepSize=True),
                          defaultExperiment=DefaultExperiment(startTime="0", stopTime=str(STOP), stepSize=str(H)),
                          modelVariables=[first] + cvars)
    md.outputs = [Unknown(index=i + 2, variable=v) for i, v in enumerate(cvars) if v.causality == "output"]
    md.initialUnknowns = list(md.outputs)
    f64 = lambda v: attrs.evolve(v, type="Float64")
    conns = [Connection(startElement=motor, startConnectors=[f64(mv["Omega"])], endElement=drum,
                        endConnectors=[f64(dv["Omega"])]),
             Connection(startElement=drum, startConnectors=[f64(dv["torque"])], endElement=motor,
                        endConnectors=[f64(mv["T_load"])])]
    cfg = Configuration(parallelDoStep=False, modelDescription=md, components=[motor, drum], connections=conns,
                        variableMappings=maps)
    unzip = pathlib.Path(work) / "container_tree"
    unzip.mkdir(parents=True, exist_ok=True)
    create_container_fmu(cfg, unzip, pathlib.Path(target))


def main(drumsim, ssp, drum_fmu, motor_fmu, work):
    os.makedirs(work, exist_ok=True)
    fmu = os.path.join(work, "DrumMotorContainer.fmu")
    if os.path.exists(fmu):
        os.remove(fmu)
    build(drum_fmu, motor_fmu, fmu, work)
    out = os.path.join(work, "container.csv")
    p = subprocess.run([drumsim, "run", fmu, "--stop-time", str(STOP), "--step", str(H), "--output-file", out],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        print(p.stderr)
        return 1
    theirs = peer_kit.read_csv(out)
    theirs = {"time": theirs["time"], "motor.Omega": theirs["Omega"], "motor.current": theirs["current"],
              "drum.torque": theirs["torque"], "drum.theta": theirs["theta"]}
    ours = peer_kit.run_drumsim(drumsim, ssp, os.path.join(work, "drumsim.csv"), "--stop-time", str(STOP), "--step",
                                str(H), "--set", "Omega_ref=0.02")
    n_before = int(round(RELEASE / H))
    early = {k: v[:n_before] for k, v in theirs.items()}
    failures = peer_kit.compare("container before the first release", ours, early, list(early)[1:], shift=0)
    for name, tol in (("drum.theta", 2e-5), ("drum.torque", 6e-5)):
        d = max(abs(a - b) for a, b in zip(ours[name], theirs[name]))
        print(f"container over {STOP:g} s: {name} within {d:.2e} (bound {tol:g})")
        if d > tol:
            failures.append(f"container: {name} differs by {d:.3e}, beyond {tol:g}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:6]))
