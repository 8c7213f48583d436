# SPDX-License-Identifier: BSD-2-Clause
"""DrumMotor's components under INTO-CPS Maestro 2, from its own JSON written from the SSP by
tools/examples/DrumMotor/ssp_to_maestro.py, against drumsim system --algorithm jacobi on the
same file (DrumMotor.ssp without its system input: Maestro has none), 30 s at 0.01 s, set point
0.02 rad/s. Maestro's fixed-step master is Jacobi, its initializer propagates the connections
in initialization mode in dependency order, and it sums its step sizes: its last point is
29.99000000000189 s, and it leaves out the step to 30 s (t + h would pass the end time), so the
comparison stops there. Its CSV has, at t_k, the outputs there and each input as it was during
the step before; drumsim's row at t_{k-1} has those inputs. The tolerance is peer_kit's.
Usage: test_maestro_ssp.py DRUMSIM make_ssp.py ssp_to_maestro.py RotatingDrum.fmu DCMotorPI.fmu MAESTRO_JAR WORKDIR"""
import importlib.util
import os
import shutil
import subprocess
import sys

import peer_kit

H, STOP = 0.01, 30.0


def main(drumsim, make_ssp, to_maestro, drum_fmu, motor_fmu, jar, work):
    if not os.path.exists(jar) or not shutil.which("java"):
        print(f"no Maestro ({jar}) or no java: skipped (tools/setup.sh --peers installs them)")
        return 77
    os.makedirs(work, exist_ok=True)
    ssp = os.path.join(work, "DrumMotor_components.ssp")
    subprocess.run([sys.executable, make_ssp, "--drum", drum_fmu, "--motor", motor_fmu, "-o", ssp,
                    "--no-system-input", "--stop-time", str(STOP)], check=True)
    ours = peer_kit.run_drumsim(drumsim, ssp, os.path.join(work, "drumsim.csv"), "--step", str(H))
    spec = importlib.util.spec_from_file_location("ssp_to_maestro", to_maestro)
    conv = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conv)
    mdir = os.path.join(work, "maestro")
    shutil.rmtree(mdir, ignore_errors=True)
    conv.convert(ssp, mdir, H)
    out = os.path.join(mdir, "out")
    p = subprocess.run(["java", "-jar", os.path.abspath(jar), "import", "sg1", "mm.json", "coe.json", "-output", out,
                        "-i"], cwd=mdir, capture_output=True, text=True, timeout=900)
    if p.returncode != 0 or not os.path.exists(os.path.join(out, "outputs.csv")):
        sys.stdout.write(p.stdout[-3000:] + p.stderr[-3000:])
        print(f"Maestro failed (exit {p.returncode})")
        return 1
    raw = peer_kit.read_csv(os.path.join(out, "outputs.csv"))
    theirs = {}
    for h, col in raw.items():
        theirs[h if h == "time" else h.split("}.", 1)[1]] = col
    failures = []
    t_end = theirs["time"][-1]
    print(f"Maestro: {len(theirs['time'])} rows, last t = {t_end!r}")
    if not (STOP - H < t_end < STOP):
        failures.append(f"Maestro's last point is {t_end!r}: expected its summed time just short of {STOP}")
    out_names = ["motor.Omega", "motor.current", "motor.voltage", "drum.torque", "drum.theta", "drum.flux"]
    failures += peer_kit.compare("Maestro (outputs)", ours, theirs, out_names, shift=0)
    failures += peer_kit.compare("Maestro (inputs)", ours, theirs, ["motor.T_load", "drum.Omega"], shift=-1)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:8]))
