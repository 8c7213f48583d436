"""RotatingDrum.fmu under INTO-CPS Maestro 2 (a Java co-simulation engine with its own native
FMI loader), two instances in one process: drum a turns at the start value Omega = 0.02 rad/s
and its theta_dot drives drum b's Omega. b's drive rate then swings from 0.02 rad/s to about
-0.9 rad/s and back within each of a's avalanches (0.5 s), so b turns backwards and forwards
at rest; b starts 2 deg ahead of a and avalanches once on its own. Maestro's fixed-step
Jacobi master hands b the value of a at the start of every step and takes a snapshot of
both instances (fmi2GetFMUstate) before every step.

Two scenes: plain, and rollback, in which b may take only 15 CVODE steps per communication
step. Then b's fmi2DoStep returns fmi2Discard during its avalanche, Maestro asks both for
fmi2LastSuccessfulTime, restores both snapshots (b's while it flows) and retries the
shorter step, hundreds of times.

Each run is replayed through fmpy's FMU2Slave by the same master algorithm: the same binary,
the same communication points (Maestro's summed times, recomputed by the same double
additions), the same inputs; the plain replay takes no snapshots. Nothing in that differs
numerically, so the replay must agree with Maestro bit for bit: any difference means that
a master's call sequence (snapshots, restores, the extra get calls, a second instance in
the process) changed what the model computes.
Usage: test_maestro.py RotatingDrum.fmu maestro-jar-with-dependencies.jar"""
import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy import fmi2
from fmpy.fmi2 import FMU2Slave

STEP, STOP = 0.01, 30.0
LOGGED = {"a": ["theta", "theta_dot", "avalanches"],
          "b": ["Omega", "theta", "torque", "flowing", "avalanches", "theta_stop", "steps"]}


def run_maestro(fmu, jar, work, parameters):
    key = "{drum}"
    mm = {"fmus": {key: pathlib.Path(fmu).resolve().as_uri()},
          "connections": {f"{key}.a.theta_dot": [f"{key}.b.Omega"]},
          "parameters": {f"{key}.{name}": v for name, v in parameters.items()},
          "logVariables": {f"{key}.{inst}": names for inst, names in LOGGED.items()}}
    coe = {"startTime": 0.0, "endTime": STOP, "algorithm": {"type": "fixed-step", "size": STEP}}
    (work / "mm.json").write_text(json.dumps(mm))
    (work / "coe.json").write_text(json.dumps(coe))
    out = work / "out"
    proc = subprocess.run(["java", "-jar", str(pathlib.Path(jar).resolve()), "import", "sg1", "mm.json", "coe.json",
                           "-output", str(out), "-i"], cwd=work, capture_output=True, text=True, timeout=900)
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


def jacobi_master(fmu, parameters, snapshots):
    """The master Maestro 2.3.0 generates for this scene (its spec.mabl), step by step: a
    snapshot of both instances, b.Omega from a's last outputs, both steps, the outputs; after
    a discard both instances go back to their snapshots and the step is shortened to the
    earliest fmi2LastSuccessfulTime. Like Maestro, the retried step takes its input from the
    outputs read after the discarded attempt. Without snapshots a discard fails the run."""
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    unzipped = extract(fmu)
    setter = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}
    getter = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
    # The FMU reports every discard through the logger (CV_TOO_MUCH_WORK, where it stopped);
    # counted here rather than printed.
    messages = {}

    def count(env, name, status, category, message):
        messages[status] = messages.get(status, 0) + 1

    callbacks = fmi2.fmi2CallbackFunctions()
    callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(count)
    callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmi2.calloc)
    callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmi2.free)
    inst = {}
    for name in ("a", "b"):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
        s.instantiate(callbacks=callbacks)
        s.setupExperiment(startTime=0.0, stopTime=STOP)
        s.enterInitializationMode()
        for key, val in parameters.items():
            who, n = key.split(".")
            if who == name:
                getattr(s, setter[var[n].type])([var[n].valueReference], [val])
        s.exitInitializationMode()
        inst[name] = s

    def sample():
        return {f"{name}.{n}": float(getattr(inst[name], getter[var[n].type])([var[n].valueReference])[0])
                for name, names in LOGGED.items() for n in names}

    times, series, discards = [0.0], [sample()], 0
    t, h = 0.0, STEP
    drive = inst["a"].getReal([var["theta_dot"].valueReference])[0]
    while t + h < STOP:
        saved = {name: s.getFMUstate() for name, s in inst.items()} if snapshots else {}
        inst["b"].setReal([var["Omega"].valueReference], [drive])
        reached = {}
        for name, s in inst.items():
            try:
                s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                reached[name] = t + h
            except FMICallException as e:
                if e.status != 2 or not snapshots:
                    raise
                reached[name] = s.getRealStatus(2)  # fmi2LastSuccessfulTime
        row = sample()
        drive = inst["a"].getReal([var["theta_dot"].valueReference])[0]
        if min(reached.values()) < t + h:
            discards += 1
            for name, s in inst.items():
                s.setFMUstate(saved[name])
            h = min(reached.values()) - t
        else:
            t = t + h  # the master's own summation, so that the points agree to the bit
            times.append(t)
            series.append(row)
            h = STEP
        for name, state in saved.items():
            inst[name].freeFMUstate(state)
    for s in inst.values():
        s.terminate()
        s.freeInstance()
    assert messages.get(fmi2.fmi2Discard, 0) == discards, "a discard without its message, or the reverse"
    assert messages.get(fmi2.fmi2Error, 0) == 0, "the FMU reported an error"
    return times, series, discards


def scene(fmu, jar, title, parameters, snapshots):
    with tempfile.TemporaryDirectory(prefix="drum_maestro_") as tmp:
        mtimes, mcols = run_maestro(fmu, jar, pathlib.Path(tmp), parameters)
    rtimes, rseries, discards = jacobi_master(fmu, parameters, snapshots)
    print(f"{title}: Maestro {len(mtimes) - 1} steps, the replay {len(rtimes) - 1} with {discards} rolled back")
    assert mtimes == rtimes, "the replay's communication points are not Maestro's"
    worst = {}
    for name, col in mcols.items():
        theirs = [value(x) for x in col]
        diffs = [abs(x - row[name]) for x, row in zip(theirs, rseries)]
        k = max(range(len(diffs)), key=diffs.__getitem__)
        worst[name] = (diffs[k], mtimes[k])
    b_omega = [value(x) for x in mcols["b.Omega"]]
    b_flowing = [value(x) for x in mcols["b.flowing"]]
    a_av, b_av = value(mcols["a.avalanches"][-1]), value(mcols["b.avalanches"][-1])
    print(f"  a: {a_av:.0f} avalanches; b: Omega from {min(b_omega):.3f} to {max(b_omega):.3f} rad/s, "
          f"flowing in {sum(b_flowing):.0f} of {len(mtimes)} samples, {b_av:.0f} avalanches")
    for name, (d, t) in worst.items():
        print(f"  {name}: max |Maestro - replay| = {d:.3e} at t = {t:.2f} s")
    assert len(mtimes) >= int(STOP / STEP), "Maestro stopped early"
    assert a_av >= 2 and b_av >= 1, "the scene should cover avalanches of both drums"
    assert min(b_omega) < -0.5 and max(b_omega) > 0.0, "b's drive should change sign"
    bad = [n for n, (d, _) in worst.items() if d != 0.0]
    assert not bad, f"Maestro and the replay differ in {', '.join(bad)}"
    stops = [value(x) for x, t in zip(mcols["b.theta_stop"], mtimes) if t < 4.0]
    return discards, stops[-1]


def main(fmu, jar):
    if not pathlib.Path(jar).is_file():
        raise SystemExit(f"{jar} is missing: tools/setup.sh --peers fetches it")
    # b starts 2 deg above a (theta_0 = 0.56 rad) so that it avalanches while a still turns
    # with the drum: its first avalanche does not depend on how a master feeds it a's.
    ahead = {"b.theta_0": 0.56}
    _, plain_stop = scene(fmu, jar, "plain (the replay takes no snapshots)", ahead, snapshots=False)
    # 15 CVODE steps per communication step are too few during b's avalanche: fmi2DoStep
    # returns fmi2Discard at the last time it reached, and Maestro rolls both drums back.
    discards, rolled_stop = scene(fmu, jar, "rollback (b.max_steps = 15)", {**ahead, "b.max_steps": 15}, snapshots=True)
    assert discards >= 1, "b.max_steps = 15 should make Maestro roll back"
    # A restore restarts CVODE from the snapshot at order 1: each restart may move the
    # solution by the local tolerance, rtol |theta| (rtol at its default), and the moves
    # add up at worst. A restore that lost part of the flowing state would move theta_stop
    # by far more.
    rtol = float(next(v.start for v in read_model_description(fmu).modelVariables if v.name == "rtol"))
    bound = discards * rtol * abs(plain_stop)
    print(f"b's theta_stop: {math.degrees(plain_stop):.9f} deg plain, {math.degrees(rolled_stop):.9f} deg with "
          f"the rollbacks: {abs(rolled_stop - plain_stop):.2e} rad apart, bound {bound:.2e}")
    assert abs(rolled_stop - plain_stop) <= bound, "the rolled-back run ends its avalanche elsewhere"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
