# SPDX-License-Identifier: BSD-2-Clause
"""RotatingDrum.fmu under INTO-CPS Maestro 2 (a Java co-simulation engine with its own native
FMI loader), two instances in one process: drum a turns at the start value Omega = 0.02 rad/s
and its theta_dot drives drum b's Omega. b's drive rate then swings from 0.02 rad/s to about
-0.9 rad/s and back within each of a's avalanches (0.5 s). Maestro's fixed-step Jacobi master
hands b the value of a at the start of every step and takes a snapshot of both instances
(fmi2GetFMUstate) before every step.

Three scenes, b starting ahead of a (theta_0) so that its avalanche is its own:
- plain: b 2 deg ahead avalanches at 2.5 s, while a still turns with the drum;
- rollback: the same, but b may take only 15 CVODE steps per communication step, so its
  fmi2DoStep returns fmi2Discard during its avalanche; Maestro asks both instances for
  fmi2LastSuccessfulTime, restores both snapshots (b's while it flows) and retries the
  shorter step, hundreds of times;
- rollback under a changing drive: b 0.23 deg ahead still flows when a's avalanche starts,
  so b is rolled back while its input swings.

Each run is replayed through fmpy's FMU2Slave by an equivalent master: the same binary, the
same communication points (Maestro's summed times, recomputed by the same double additions),
the same inputs, the same order of calls that change the model. It leaves out what cannot
change the model's numbers: the plain replay takes no snapshots, and it neither passes
setupExperiment's tolerance (the FMU uses its parameter rtol) nor sets parameters to their
start values, as Maestro does, and it frees its snapshots (Maestro frees none; the FMU frees
them with the instance). So the replay must agree with Maestro bit for bit. In the plain
scene b is also run alone on Maestro's recorded inputs, which must agree too: a second
instance in the process changes nothing.
Usage: test_maestro.py RotatingDrum.fmu maestro-jar-with-dependencies.jar"""
import csv
import shutil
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


def read(slave, v):
    """One variable of any type, as a float."""
    return float(getattr(slave, "get" + v.type)([v.valueReference])[0])


def open_slave(md, var, unzipped, name, parameters, callbacks=None):
    """Instance `name` set up for [0, STOP], with the parameters "name.variable" of
    `parameters` set in initialization mode, as Maestro does."""
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate(callbacks=callbacks)
    s.setupExperiment(startTime=0.0, stopTime=STOP)
    s.enterInitializationMode()
    for key, val in parameters.items():
        who, n = key.split(".")
        if who == name:
            getattr(s, "set" + var[n].type)([var[n].valueReference], [val])
    s.exitInitializationMode()
    return s


def jacobi_master(fmu, parameters, snapshots, unzipped):
    """The master Maestro 2.3.0 generates for this scene (its spec.mabl), step by step: a
    snapshot of both instances, b.Omega from a's last outputs, both steps, the outputs; after
    a discard both instances go back to their snapshots and the step is shortened to the
    earliest fmi2LastSuccessfulTime. Like Maestro, the retried step takes its input from the
    outputs read after the discarded attempt. Without snapshots a discard fails the run."""
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    # The FMU reports every discard through the logger (CV_TOO_MUCH_WORK, where it stopped);
    # counted here rather than printed.
    messages = {}

    def count(env, name, status, category, message):
        messages[status] = messages.get(status, 0) + 1

    callbacks = fmi2.fmi2CallbackFunctions()
    callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(count)
    callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmi2.calloc)
    callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmi2.free)
    inst = {name: open_slave(md, var, unzipped, name, parameters, callbacks) for name in ("a", "b")}

    def sample():
        return {f"{name}.{n}": read(inst[name], var[n]) for name, names in LOGGED.items() for n in names}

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


def solo_b(fmu, parameters, times, omega, unzipped):
    """b alone in the process, on the drive Maestro recorded: omega[k] is what b ran on from
    times[k - 1] to times[k] (b.Omega read after the step)."""
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    s = open_slave(md, var, unzipped, "b", parameters)

    def sample():
        return {"b." + n: read(s, var[n]) for n in LOGGED["b"]}

    series = [sample()]
    for k in range(1, len(times)):
        s.setReal([var["Omega"].valueReference], [omega[k]])
        s.doStep(currentCommunicationPoint=times[k - 1], communicationStepSize=STEP)
        series.append(sample())
    s.terminate()
    s.freeInstance()
    return series


def first_stop(times, cols):
    """b's theta_stop at the first sample after its first avalanche, with what the check needs."""
    av = [value(x) for x in cols["b.avalanches"]]
    flowing = [value(x) for x in cols["b.flowing"]]
    k = next((k for k in range(len(times)) if av[k] == 1 and flowing[k] == 0), None)
    assert k is not None, "b's first avalanche never ends"
    return value(cols["b.theta_stop"][k]), times[k]


def scene(fmu, jar, title, parameters, snapshots, unzipped, solo=False):
    with tempfile.TemporaryDirectory(prefix="drum_maestro_") as tmp:
        mtimes, mcols = run_maestro(fmu, jar, pathlib.Path(tmp), parameters)
    rtimes, rseries, discards = jacobi_master(fmu, parameters, snapshots, unzipped)
    print(f"{title}: Maestro {len(mtimes) - 1} steps, the replay {len(rtimes) - 1} with {discards} rolled back")
    assert mtimes == rtimes, "the replay's communication points are not Maestro's"
    replays = [("replay", rseries)]
    if solo:
        replays.append(("b alone", solo_b(fmu, parameters, mtimes, [value(x) for x in mcols["b.Omega"]], unzipped)))
    bad = []
    for label, series in replays:
        for name, col in mcols.items():
            if name not in series[0]:
                continue
            theirs = [value(x) for x in col]
            diffs = [abs(x - row[name]) for x, row in zip(theirs, series)]
            k = max(range(len(diffs)), key=diffs.__getitem__)
            print(f"  {name}: max |Maestro - {label}| = {diffs[k]:.3e} at t = {mtimes[k]:.2f} s")
            if diffs[k] != 0.0:
                bad.append(f"{label} {name}")
    b_omega = [value(x) for x in mcols["b.Omega"]]
    b_flowing = [value(x) for x in mcols["b.flowing"]]
    a_av, b_av = value(mcols["a.avalanches"][-1]), value(mcols["b.avalanches"][-1])
    print(f"  a: {a_av:.0f} avalanches; b: Omega from {min(b_omega):.3f} to {max(b_omega):.3f} rad/s, "
          f"flowing in {sum(b_flowing):.0f} of {len(mtimes)} samples, {b_av:.0f} avalanches")
    assert len(mtimes) >= int(STOP / STEP), "Maestro stopped early"
    assert a_av >= 2 and b_av >= 1, "the scene should cover avalanches of both drums"
    assert min(b_omega) < -0.5 and max(b_omega) > 0.0, "b's drive should change sign"
    assert not bad, f"Maestro and the replays differ in {', '.join(bad)}"
    return discards, mtimes, mcols


def main(fmu, jar):
    if not pathlib.Path(jar).is_file():
        raise SystemExit(f"{jar} is missing: tools/setup.sh --peers fetches it")
    unzipped = tempfile.mkdtemp(prefix="drum_maestro_fmu_")
    try:
        extract(fmu, unzipdir=unzipped)
        # b 2 deg ahead (theta_0 = 0.56 rad, a's is 0.5236) avalanches at 2.5 s, while a still
        # turns with the drum: its first avalanche does not depend on how a master feeds it a's.
        ahead = {"b.theta_0": 0.56}
        _, times, cols = scene(fmu, jar, "plain (the replay takes no snapshots)", ahead, False, unzipped, solo=True)
        plain_stop, plain_t = first_stop(times, cols)
        # 15 integrator steps per communication step are too few during b's avalanche: fmi2DoStep
        # returns fmi2Discard at the last time it reached, and Maestro rolls both drums back.
        limited = {**ahead, "b.max_steps": 15}
        discards, times, cols = scene(fmu, jar, "rollback (b.max_steps = 15)", limited, True, unzipped)
        assert discards >= 1, "b.max_steps = 15 should make Maestro roll back"
        rolled_stop, rolled_t = first_stop(times, cols)
        assert plain_stop != 0.56 and rolled_stop != 0.56, "b's theta_stop is still its start angle"
        # The projection stepper integrates b's avalanche (solver auto), and its step sequence is
        # a function of the state alone (docs/model.md section 4): a run restored from a
        # snapshot, or resumed from a discard at the point it reached, continues the run that
        # was never interrupted to the bit. So the rolled-back run's theta_stop is the plain
        # one's exactly (measured: 0 apart). A restore that lost part of the flowing state, or
        # rounded it, would move it.
        print(f"b's first theta_stop: {math.degrees(plain_stop):.9f} deg plain (t = {plain_t:.2f} s), "
              f"{math.degrees(rolled_stop):.9f} deg with the rollbacks (t = {rolled_t:.4f} s): "
              f"{abs(rolled_stop - plain_stop):.2e} rad apart, bit for bit required")
        assert rolled_stop == plain_stop, "the rolled-back run ends its avalanche elsewhere"
        # b 0.23 deg ahead releases 0.2 s before a and still flows when a's avalanche swings
        # its drive: the rollbacks restore b while its input changes from step to step.
        swinging = {"b.theta_0": 0.5276, "b.max_steps": 15}
        discards, times, cols = scene(fmu, jar, "rollback under a changing drive", swinging, True, unzipped)
        omega = [value(x) for x in cols["b.Omega"]]
        flowing = [value(x) for x in cols["b.flowing"]]
        assert any(f == 1 and w < -0.1 for f, w in zip(flowing, omega)), "b should flow while its drive swings"
        assert discards >= 1, "b.max_steps = 15 should make Maestro roll back"
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
