# SPDX-License-Identifier: BSD-2-Clause
"""One point of a sweep: run RotatingDrum.fmu from rest at one set of values, return its row.

This module is shipped to Dask workers by value (sweep_backends.py), so it imports only the standard
library, numpy, fmpy (for the fmpy engine) and sweep_stats.py, and finds the FMU in the bytes it is
given, not on a path of the machine that started the sweep.

Both engines take the same communication grid, the one of `drumsim run --step H --refine H_FINE`
(tools/drumsim/README.md): coarse points t0 + n H while the pile rests, fine points
t0 + (n k + j) H_FINE while it flows, and the coarse step in which a flow starts taken again
finely from the state saved before it. The FMU is deterministic, so the two engines record the
same series to the bit.
"""
import hashlib
import io
import math
import os
import subprocess
import tempfile
import time

import numpy as np

import sweep_stats

OUTPUTS = ["theta", "theta_dot", "flowing", "avalanches", "theta_stop", "torque"]


class PointError(Exception):
    """The FMU failed at this point; the message goes into the row."""


def schedule(cfg, point):
    """(t_cut, t_end) of a point: the transient it skips and the time it stops.

    From rest the pile first turns to theta_start, at t_rel = (theta_start - |theta_0|) / |Omega|.
    After it the run skips the transient, cut_turn of drum rotation (and at least min_cut
    seconds), and then averages over window_turn of rotation (at least min_window seconds):
    a turn, because the cycles of avalanching last a fixed turn of the drum (theta_start -
    theta_stop plus the turn during the avalanche) whatever the rate; the floors in seconds,
    because continuous flow settles in a time that does not shrink with 1/Omega. The end is
    rounded up to the coarse grid, so that both engines end on the same point.
    """
    h = cfg["step"]
    if cfg.get("stop_time") is not None:
        t_cut, t_end = cfg["transient"], cfg["stop_time"]
    else:
        omega = abs(point.get("Omega", cfg["defaults"]["Omega"]))
        ts = point.get("theta_start", cfg["defaults"]["theta_start"])
        t0 = abs(point.get("theta_0", cfg["defaults"]["theta_0"]))
        t_rel = max(0.0, (ts - t0) / omega)
        t_cut = t_rel + max(cfg["min_cut"], cfg["cut_turn"] / omega)
        t_end = t_cut + max(cfg["min_window"], cfg["window_turn"] / omega)
    n = math.ceil(t_end / h - 1e-9)
    return t_cut, n * h


def fmu_file(cfg):
    """The FMU as a file on this machine: the bytes written once per machine, named by their hash."""
    folder = os.path.join(tempfile.gettempdir(), "drumsweep-" + cfg["fmu_sha256"][:16])
    path = os.path.join(folder, "model.fmu")
    if not os.path.exists(path):
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder)
        with os.fdopen(fd, "wb") as f:
            f.write(cfg["fmu_bytes"])
        os.replace(tmp, path)  # atomic: concurrent workers never see half a file
    return folder, path


def _format_set(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def run_drumsim(cfg, point, t_end):
    _, path = fmu_file(cfg)
    cmd = [cfg["drumsim"], "run", path, "--stop-time", repr(t_end), "--step", repr(cfg["step"]),
           "--refine", repr(cfg["fine"]), "--output", ",".join(OUTPUTS), "--no-progress"]
    for name, value in point.items():
        cmd += ["--set", "%s=%s" % (name, _format_set(value))]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=cfg["timeout"])
    except subprocess.TimeoutExpired:
        raise PointError("drumsim ran past the point's time limit of %g s" % cfg["timeout"])
    except OSError as e:
        raise PointError("cannot run drumsim %s: %s" % (cfg["drumsim"], e.strerror))
    if res.returncode != 0:
        # drumsim's last line names the failed call, the time and the FMU's last message.
        lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
        why = lines[-1].removeprefix("drumsim: ") if lines else "no message"
        raise PointError("drumsim exit %d: %s" % (res.returncode, why))
    data = np.loadtxt(io.StringIO(res.stdout), delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(["time"] + OUTPUTS)}


_fmpy_cache = {}


def _fmpy_model(cfg):
    """The unpacked FMU and its description, once per worker process."""
    key = cfg["fmu_sha256"]
    if key not in _fmpy_cache:
        from fmpy import extract, read_model_description
        _, path = fmu_file(cfg)
        unzipdir = extract(path)
        md = read_model_description(unzipdir)
        _fmpy_cache[key] = (unzipdir, md, {v.name: v for v in md.modelVariables})
    return _fmpy_cache[key]


def _fmpy_callbacks(messages):
    """fmpy's callbacks with a logger that keeps the FMU's messages of fmi2Discard and worse
    (for the row's reason) instead of printing them."""
    from fmpy import fmi2

    def logger(env, instance, status, category, message):
        if status >= fmi2.fmi2Discard:
            messages.append(message.decode("utf-8", "replace") if message else "")

    cb = fmi2.fmi2CallbackFunctions()
    cb.logger = fmi2.fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2.defaultCallbacks.allocateMemory
    cb.freeMemory = fmi2.defaultCallbacks.freeMemory
    try:  # the proxy formats the FMU's printf-style message before it reaches Python
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(fmi2.byref(cb))
    except Exception:
        pass
    return cb


def run_fmpy(cfg, point, t_end):
    from fmpy.fmi2 import FMU2Slave
    unzipdir, md, var = _fmpy_model(cfg)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="point")
    messages = []
    callbacks = _fmpy_callbacks(messages)
    h, hf = cfg["step"], cfg["fine"]
    k = int(round(h / hf))
    n_end = int(round(t_end / h))
    out_vr = {n: var[n].valueReference for n in OUTPUTS}
    real_vr = [out_vr[n] for n in ("theta", "theta_dot", "theta_stop", "torque")]
    rows = []

    def record(tr):
        r = fmu.getReal(real_vr)
        fl = fmu.getBoolean([out_vr["flowing"]])[0]
        av = fmu.getInteger([out_vr["avalanches"]])[0]
        rows.append((tr, r[0], r[1], 1.0 if fl else 0.0, float(av), r[2], r[3]))
        return fl

    def step(a, b):
        status = fmu.doStep(currentCommunicationPoint=a, communicationStepSize=b - a)
        if status is not None and status > 1:
            raise PointError("fmi2DoStep(t=%r) returned status %d" % (a, status))

    try:
        fmu.instantiate(callbacks=callbacks, loggingOn=False)
        for name, value in point.items():
            v = var[name]
            if v.type == "Real":
                fmu.setReal([v.valueReference], [value])
            elif v.type == "Integer":
                fmu.setInteger([v.valueReference], [value])
            else:
                fmu.setBoolean([v.valueReference], [value])
        fmu.setupExperiment(startTime=0.0, stopTime=t_end)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        flowing = record(0.0)
        for n in range(n_end):
            t, t1 = n * h, (n + 1) * h
            if not flowing:
                state = fmu.getFMUstate()
                step(t, t1)
                fine = bool(fmu.getBoolean([out_vr["flowing"]])[0])
                if fine:
                    fmu.setFMUstate(state)
                fmu.freeFMUstate(state)
                if not fine:
                    flowing = record(t1)
                    continue
            for j in range(k):
                a = t if j == 0 else (n * k + j) * hf
                b = t1 if j == k - 1 else (n * k + j + 1) * hf
                step(a, b)
                flowing = record(b)
        fmu.terminate()
    except Exception as e:  # fmpy raises a plain Exception naming the failed fmi2 call
        why = str(e).rstrip(".")
        raise PointError("fmpy: %s%s" % (why, "; the FMU's last message: " + messages[-1] if messages else ""))
    finally:
        try:
            fmu.freeInstance()
        except Exception:
            pass
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(["time"] + OUTPUTS)}


ENGINES = {"drumsim": run_drumsim, "fmpy": run_fmpy}


def run_point(cfg, index, point):
    """The CSV row of one point; a failure of the FMU is a row with status failed and the reason."""
    row = {"index": index}
    row.update(point)
    t_cut, t_end = schedule(cfg, point)
    row.update({"status": "ok", "reason": "", "t_cut": t_cut, "t_end": t_end})
    started = time.perf_counter()
    try:
        series = ENGINES[cfg["engine"]](cfg, point, t_end)
        omega = point.get("Omega", cfg["defaults"]["Omega"])
        ts = point.get("theta_start", cfg["defaults"]["theta_start"])
        row.update(sweep_stats.cycle_stats(series, omega, ts, t_cut))
    except PointError as e:
        row.update({"status": "failed", "reason": str(e)})
    # Not written to the CSV (rows must not depend on the machine): the sweep's own timing.
    row["_wall"] = time.perf_counter() - started
    return row


def fmu_config(fmu_path):
    with open(fmu_path, "rb") as f:
        data = f.read()
    return {"fmu_bytes": data, "fmu_sha256": hashlib.sha256(data).hexdigest()}
