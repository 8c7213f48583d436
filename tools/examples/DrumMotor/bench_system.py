#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""The cost of the coupled example, side by side in one run (the machine is shared: only
ratios measured together mean anything). Interleaved, REPS times each:
  - drumsim system build/DrumMotor.ssp on drum_motor.scene (120 s at 0.01 s, Gauss-Seidel),
    with --stats: the drum's and the motor's shares of the stepping time;
  - the drum alone, drumsim run build/RotatingDrum.fmu on the speed history of that run (the
    drum then computes bit-identical results, which is checked);
  - fmpy's simulate_ssp on the same system and set point (Jacobi, fmpy's own master).
Prints the medians and their ratios. Usage: bench_system.py [BUILD] [REPS]   (default build/ 5)"""
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main(build, reps):
    ds = os.path.join(build, "tools", "drumsim", "drumsim")
    ssp = os.path.join(build, "DrumMotor.ssp")
    tmp = tempfile.mkdtemp(prefix="bench_system_")
    sys_csv, drum_csv, omega_csv = (os.path.join(tmp, n) for n in ("system.csv", "drum.csv", "omega.csv"))
    system = [ds, "system", ssp, "--scene", os.path.join(HERE, "drum_motor.scene"), "--output-file", sys_csv, "--stats"]
    subprocess.run(system, check=True, capture_output=True)
    rows = list(csv.DictReader(open(sys_csv)))
    with open(omega_csv, "w") as f:
        # Gauss-Seidel: the drum steps over [t_n, t_n+1] with the motor's speed at t_n+1.
        f.write("time,Omega\n")
        for a, b in zip(rows, rows[1:]):
            f.write(f"{a['time']},{b['drum.Omega']}\n")
    drum = [ds, "run", os.path.join(build, "RotatingDrum.fmu"), "--input-file", omega_csv, "--stop-time", "120",
            "--step", "0.01", "--output-file", drum_csv]
    try:
        from fmpy.ssp.simulation import simulate_ssp
    except ImportError:
        simulate_ssp = None
    ts, td, tf, shares = [], [], [], []
    for _ in range(reps):
        t = time.perf_counter()
        p = subprocess.run(system, check=True, capture_output=True, text=True)
        ts.append(time.perf_counter() - t)
        m = re.search(r"motor fmi2DoStep [0-9.]+ s \(([0-9.]+) %\), drum fmi2DoStep [0-9.]+ s \(([0-9.]+) %\)", p.stderr)
        shares.append((float(m.group(2)), float(m.group(1))))
        t = time.perf_counter()
        subprocess.run(drum, check=True)
        td.append(time.perf_counter() - t)
        if simulate_ssp:
            t = time.perf_counter()
            simulate_ssp(ssp, stop_time=120.0, step_size=0.01,
                         input={"Omega_ref": lambda x: 0.02 if x < 80 - 0.01 - 1e-9 else 0.3})
            tf.append(time.perf_counter() - t)
    a = {r["time"]: r["drum.theta"] for r in csv.DictReader(open(sys_csv))}
    b = {r["time"]: r["theta"] for r in csv.DictReader(open(drum_csv))}
    same = a == b
    ms, md = statistics.median(ts), statistics.median(td)
    print(f"drumsim system, 120 s: median {ms:.3f} s of {[round(x, 3) for x in ts]}")
    print(f"  drum's fmi2DoStep {min(s[0] for s in shares):.1f} to {max(s[0] for s in shares):.1f} % of the stepping, "
          f"motor's {min(s[1] for s in shares):.1f} to {max(s[1] for s in shares):.1f} %")
    print(f"drum alone on the same speeds: median {md:.3f} s; system / drum alone = {ms / md:.2f}; "
          f"theta bit-identical: {same}")
    if tf:
        mf = statistics.median(tf)
        print(f"fmpy simulate_ssp, 120 s: median {mf:.3f} s; fmpy / drumsim system = {mf / ms:.2f}")
    return 0 if same else 1


if __name__ == "__main__":
    here_build = os.path.join(HERE, "..", "..", "..", "build")
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else here_build, int(sys.argv[2]) if len(sys.argv) > 2 else 5))
