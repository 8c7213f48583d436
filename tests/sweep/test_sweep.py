# SPDX-License-Identifier: BSD-2-Clause
"""Checks of tools/sweep/sweep.py and tools/reproduction/fig10.py on RotatingDrum.fmu.

    test_sweep.py CASE FMU DRUMSIM

CASE: identical  a small sweep (two rates each side of the transition, short runs) gives the
                 same CSV, byte for byte, on 1 and 2 local workers, on a Dask LocalCluster of 2
                 workers and through fmpy instead of drumsim; its rows hold what the model says
      failed     a point whose FMU fails is a row with the reason; the other points run
      bad_input  unknown parameter, value out of range, unreachable scheduler, ...: one line
                 naming the value, exit 2, the output file untouched
      fig10      fig10.py --rates 6 writes its figure and rows
Exit 77 (skipped) when a peer it needs (dask.distributed, fmpy, matplotlib) is missing.
"""
import csv
import math
import os
import socket
import subprocess
import sys
import tempfile

TOP = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SWEEP = os.path.join(TOP, "tools", "sweep", "sweep.py")
FIG10 = os.path.join(TOP, "tools", "reproduction", "fig10.py")
SKIP = 77

# Short runs: 0.2 rad of turn (or 5 s) of transient, then 0.6 rad (or 15 s) of window: two to
# three cycles at 0.05 rad/s, and at 0.3 rad/s the continuous flow settles within the 5 s
# (tools/sweep/README.md: the last stop at 0.18 rad/s comes 5.4 s after the start).
SHORT = ["--cut-turn", "0.2", "--min-cut", "5", "--window-turn", "0.6", "--min-window", "15"]
RATES = "Omega=0.05,0.1,0.25,0.3"


def need(*modules):
    for m in modules:
        try:
            __import__(m)
        except ImportError:
            print("skipped: the peer %s is not installed (tools/setup.sh)" % m)
            sys.exit(SKIP)


def sweep(fmu, drumsim, *args):
    cmd = [sys.executable, SWEEP, fmu, "--drumsim", drumsim, "--no-progress"] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def check_rows(rows):
    """What the model says of these rates (docs/model.md, sections 2 and 5)."""
    theta_start = math.radians(35.0)
    regimes = [r["regime"] for r in rows]
    if regimes != ["avalanching", "avalanching", "continuous", "continuous"]:
        fail("regimes %s, expected avalanching at 0.05 and 0.1 rad/s and continuous at 0.25 and 0.3 "
             "(Omega_c is about 0.175 rad/s, docs/accuracy.md)" % regimes)
    for r in rows:
        om = float(r["Omega"])
        th_max, th_mean, th_min = (float(r[k]) for k in ("theta_max", "theta_mean", "theta_min"))
        if r["regime"] == "avalanching":
            stop, period = float(r["theta_stop"]), float(r["period"])
            # The pile releases at theta_start and rises on while the flow builds; theta_min is
            # reached while the tail still flows, below the angle where it stops.
            if not (th_min < stop < th_mean < theta_start <= th_max):
                fail("Omega %g: expected theta_min < theta_stop < <theta> < theta_start <= theta_max, got "
                     "%r %r %r %r %r" % (om, th_min, stop, th_mean, theta_start, th_max))
            # At rest the pile turns at exactly Omega from theta_stop to theta_start; the flow
            # lasts about 0.53 s (docs/accuracy.md), so the period lies within 1 s above the rest.
            rest = (theta_start - stop) / om
            if not (rest < period < rest + 1.0):
                fail("Omega %g: period %r s, expected (theta_start - theta_stop) / Omega = %r s plus under 1 s"
                     % (om, period, rest))
            if int(r["cycles"]) < 2:
                fail("Omega %g: %s whole cycles in the window, expected at least 2" % (om, r["cycles"]))
        else:
            # Steady flow: one angle, but for the decay of the relaxation left after the short
            # transient of 5 s (3e-5 rad at 0.25 rad/s). The bound, 1e-3 rad, is 1/200 of an
            # avalanche's swing (theta_start - theta_min = 0.22 rad), so no avalanching run passes.
            if not (th_max - th_min < 1e-3 and th_min <= th_mean <= th_max):
                fail("Omega %g: continuous flow with theta %r to %r, expected one angle" % (om, th_min, th_max))


def case_identical(fmu, drumsim):
    need("distributed", "fmpy")
    tmp = tempfile.mkdtemp(prefix="sweep_test_")
    runs = {"local1": ["--workers", "1"], "local2": ["--workers", "2"],
            "dask2": ["--workers", "2", "--dask", "local"],
            "fmpy2": ["--workers", "2", "--engine", "fmpy"]}
    text = {}
    for name, extra in runs.items():
        out = os.path.join(tmp, name + ".csv")
        res = sweep(fmu, drumsim, "--vary", RATES, "--output", out, *(SHORT + extra))
        if res.returncode != 0:
            fail("%s: exit %d: %s" % (name, res.returncode, res.stderr.strip()))
        with open(out) as f:
            text[name] = f.read()
    for name in runs:
        if text[name] != text["local1"]:
            fail("%s differs from local1:\n%s\n%s" % (name, text[name], text["local1"]))
    rows = read_rows(os.path.join(tmp, "local1.csv"))
    check_rows(rows)
    print("ok: %d rows identical on 1 and 2 local workers, a Dask LocalCluster and fmpy" % len(rows))


def case_failed(fmu, drumsim):
    need("fmpy")
    tmp = tempfile.mkdtemp(prefix="sweep_test_")
    # max_steps = 1 leaves the first avalanche's step short of its end: fmi2Discard. N = 201 is
    # refused by fmi2SetInteger (N must be even).
    cases = [("max_steps=1,500000", "the model stopped at"), ("N=201,200", "N = 201 must be even")]
    for engine in ("drumsim", "fmpy"):
        for vary, reason in cases:
            out = os.path.join(tmp, "%s.csv" % engine)
            res = sweep(fmu, drumsim, "--vary", vary, "--set", "Omega=0.3", "--engine", engine,
                        "--workers", "2", "--output", out, *SHORT)
            if res.returncode != 1:
                fail("%s %s: exit %d, expected 1 (a point failed): %s" % (engine, vary, res.returncode, res.stderr))
            rows = read_rows(out)
            if len(rows) != 2 or rows[0]["status"] != "failed" or reason not in rows[0]["reason"]:
                fail("%s %s: expected row 0 failed with '%s', got %s" % (engine, vary, reason, rows[:1]))
            if rows[1]["status"] != "ok" or rows[1]["regime"] != "continuous":
                fail("%s %s: the point after the failed one did not run: %s" % (engine, vary, rows[1]))
            if "point 0 failed" not in res.stderr:
                fail("%s %s: the failure is not reported on standard error: %s" % (engine, vary, res.stderr))
    print("ok: failed points reported with their reason, the others run, exit 1")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nothing listens there now
    return port


def case_bad_input(fmu, drumsim):
    need("distributed")
    tmp = tempfile.mkdtemp(prefix="sweep_test_")
    out = os.path.join(tmp, "kept.csv")
    addr = "tcp://127.0.0.1:%d" % free_port()
    cases = [
        (["--vary", "Omegaa=0.1"], "Omegaa"),
        (["--vary", "N=2,200"], "N=2 is outside the range [4, 100000]"),
        (["--vary", "Omega=0.1", "--set", "W=11"], "W=11 is outside the range [0.0, 10.0] m"),
        (["--vary", "theta_start=0.6,2"], "theta_start=2 is outside the range"),
        (["--vary", "Omega=0.1,fast"], "Omega=fast: not a number"),
        (["--vary", "Omega=0,0.1"], "Omega=0"),
        (["--vary", "Omega=lin:0.1:0.2"], "lin:FIRST:LAST:COUNT"),
        (["--vary", "Omega=0.1", "--vary", "Omega=0.2"], "Omega is given twice"),
        (["--vary", "Omega=0.1", "--dask", addr, "--scheduler-timeout", "2"], addr),
        (["--vary", "Omega=0.1", "--drumsim", os.path.join(tmp, "nothing")], "drumsim not found"),
    ]
    for args, needle in cases:
        with open(out, "w") as f:
            f.write("precious\n")
        cmd = [sys.executable, SWEEP, fmu, "--no-progress", "--output", out] + args
        if "--drumsim" not in args:
            cmd += ["--drumsim", drumsim]
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        lines = res.stderr.strip().splitlines()
        if res.returncode != 2 or len(lines) != 1 or needle not in lines[0]:
            fail("%s: exit %d, stderr %r; expected exit 2 and one line naming '%s'"
                 % (" ".join(args), res.returncode, res.stderr, needle))
        with open(out) as f:
            if f.read() != "precious\n":
                fail("%s: the output file was overwritten" % " ".join(args))
    print("ok: %d kinds of bad input, each one line and exit 2, the output untouched" % len(cases))


def case_fig10(fmu, drumsim):
    need("matplotlib", "fmpy")
    build = tempfile.mkdtemp(prefix="fig10_build_")
    os.makedirs(os.path.join(build, "tools", "drumsim"))
    os.symlink(os.path.abspath(fmu), os.path.join(build, "RotatingDrum.fmu"))
    os.symlink(os.path.abspath(drumsim), os.path.join(build, "tools", "drumsim", "drumsim"))
    out = os.path.join(build, "out")
    res = subprocess.run([sys.executable, FIG10, build, out, "--rates", "6", "--workers", "2"],
                         capture_output=True, text=True, timeout=600)
    if res.returncode != 0:
        fail("fig10.py: exit %d: %s %s" % (res.returncode, res.stdout, res.stderr))
    png = os.path.join(out, "fig10.png")
    with open(png, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            fail("%s is not a PNG" % png)
    rows = read_rows(os.path.join(out, "fig10_sweep.csv"))
    regimes = [r["regime"] for r in rows]
    if len(rows) != 6 or regimes[0] != "avalanching" or regimes[-1] != "continuous":
        fail("fig10 rows: %s, expected 6 rates from avalanching to continuous" % regimes)
    print("ok: fig10.py --rates 6 wrote its figure and %d rows" % len(rows))


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    case, fmu, drumsim = sys.argv[1:]
    {"identical": case_identical, "failed": case_failed, "bad_input": case_bad_input,
     "fig10": case_fig10}[case](fmu, drumsim)
    return 0


if __name__ == "__main__":
    sys.exit(main())
