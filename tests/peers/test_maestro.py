"""RotatingDrum.fmu under INTO-CPS Maestro 2 (a Java co-simulation engine with its own native
FMI loader), two instances in one process: drum a turns at the start value Omega = 0.02 rad/s
and its theta_dot drives drum b's Omega. b's drive rate then swings from 0.02 rad/s to about
-0.9 rad/s and back within each of a's avalanches (0.5 s), so b turns backwards and forwards
at rest, and avalanches when its angle reaches theta_start. Maestro's
fixed-step Jacobi master hands b the value of a at the start of every step and takes a
snapshot of both instances (fmi2GetFMUstate) before every step.

The run is then replayed through fmpy's FMU2Slave: the same binary, the same communication
points (Maestro's summed times, recomputed here by the same double additions), the same
inputs, but no snapshots. Nothing in that differs numerically, so the replay must agree bit
for bit: any difference means a master's call sequence (the snapshots, the extra get calls,
a second instance in the process) changed what the model computes.
Usage: test_maestro.py RotatingDrum.fmu maestro-jar-with-dependencies.jar"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STEP, STOP = 0.01, 30.0
LOGGED = {"a": ["theta", "theta_dot", "avalanches"],
          "b": ["Omega", "theta", "torque", "flowing", "avalanches"]}


def run_maestro(fmu, jar, work):
    key = "{drum}"
    mm = {"fmus": {key: pathlib.Path(fmu).resolve().as_uri()},
          "connections": {f"{key}.a.theta_dot": [f"{key}.b.Omega"]},
          "parameters": {},
          "logVariables": {f"{key}.{inst}": names for inst, names in LOGGED.items()}}
    coe = {"startTime": 0.0, "endTime": STOP, "algorithm": {"type": "fixed-step", "size": STEP}}
    (work / "mm.json").write_text(json.dumps(mm))
    (work / "coe.json").write_text(json.dumps(coe))
    out = work / "out"
    proc = subprocess.run(["java", "-jar", str(pathlib.Path(jar).resolve()), "import", "sg1", "mm.json", "coe.json", "-output", str(out), "-i"],
                          cwd=work, capture_output=True, text=True, timeout=900)
    if proc.returncode != 0 or not (out / "outputs.csv").exists():
        sys.stdout.write(proc.stdout[-4000:] + proc.stderr[-4000:])
        raise SystemExit(f"Maestro failed (exit {proc.returncode})")
    with open(out / "outputs.csv", newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    cols = {h.replace(key + ".", ""): i for i, h in enumerate(head)}
    return [float(r[0]) for r in rows[1:]], {name: [r[i] for r in rows[1:]] for name, i in cols.items() if name != "time"}


def value(text):
    """Maestro writes Reals with Java's Double.toString (exact on reading back) and Booleans as words."""
    words = {"true": 1.0, "false": 0.0}
    return words[text.strip().lower()] if text.strip().lower() in words else float(text)


def replay(fmu, steps):
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    unzipped = extract(fmu)
    inst = {}
    for name in ("a", "b"):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0, stopTime=STOP)
        s.enterInitializationMode()
        s.exitInitializationMode()
        inst[name] = s

    def sample():
        got = {}
        for name, names in LOGGED.items():
            for n in names:
                v = var[n]
                get = {"Real": inst[name].getReal, "Integer": inst[name].getInteger,
                       "Boolean": inst[name].getBoolean}[v.type]
                got[f"{name}.{n}"] = float(get([v.valueReference])[0])
        return got

    times, series = [0.0], [sample()]
    t = 0.0
    for _ in range(steps):
        inst["b"].setReal([var["Omega"].valueReference], [inst["a"].getReal([var["theta_dot"].valueReference])[0]])
        for name in ("a", "b"):
            inst[name].doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        t = t + STEP  # the master's own summation, so that the points agree to the bit
        times.append(t)
        series.append(sample())
    for s in inst.values():
        s.terminate()
        s.freeInstance()
    return times, series


def main(fmu, jar):
    if not pathlib.Path(jar).is_file():
        raise SystemExit(f"{jar} is missing: tools/setup.sh fetches it")
    with tempfile.TemporaryDirectory(prefix="drum_maestro_") as tmp:
        mtimes, mcols = run_maestro(fmu, jar, pathlib.Path(tmp))
    steps = len(mtimes) - 1
    assert steps >= int(STOP / STEP) - 1, f"Maestro recorded only {steps} steps"
    rtimes, rseries = replay(fmu, steps)
    assert mtimes == rtimes, "the replay's communication points are not Maestro's"
    worst = {}
    for name, col in mcols.items():
        ours = [row[name] for row in rseries]
        theirs = [value(x) for x in col]
        diffs = [abs(a - b) for a, b in zip(theirs, ours)]
        k = max(range(len(diffs)), key=diffs.__getitem__)
        worst[name] = (diffs[k], mtimes[k])
    b_omega = [value(x) for x in mcols["b.Omega"]]
    b_flowing = [value(x) for x in mcols["b.flowing"]]
    a_av, b_av = value(mcols["a.avalanches"][-1]), value(mcols["b.avalanches"][-1])
    print(f"Maestro: {steps} steps; a: {a_av:.0f} avalanches; b: Omega from {min(b_omega):.3f} to {max(b_omega):.3f} rad/s, "
          f"flowing in {sum(b_flowing):.0f} of {steps + 1} samples, {b_av:.0f} avalanches")
    for name, (d, t) in worst.items():
        print(f"  {name}: max |Maestro - replay| = {d:.3e} at t = {t:.2f} s")
    assert a_av >= 2 and b_av >= 1, "the scene should cover avalanches of both drums"
    assert min(b_omega) < -0.5 and max(b_omega) > 0.0, "b's drive should change sign"
    bad = [n for n, (d, _) in worst.items() if d != 0.0]
    assert not bad, f"Maestro and the replay differ in {', '.join(bad)}"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
