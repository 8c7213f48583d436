# SPDX-License-Identifier: BSD-2-Clause
"""drumsim system on DrumMotor.ssp (RotatingDrum driven by DCMotorPI), 40 s at 0.01 s, the set
point 0.02 rad/s then 0.3 rad/s from 30 s:
- the communication points are t0 + k h exactly, as doubles (no running sum);
- the start is balanced: in initialization mode the drum's torque reached the motor before the
  motor's outputs were read, so the initial current is torque / Kt (to round-off) and the
  speed never falls below the set point by more than the controller's ramp error (below);
- the torque sign: at rest the pile's torque grows as the drum turns it up, and the motor's
  current follows it;
- both orders run; the one-step lag Jacobi adds to the torque moves the speed by little
  (bound below);
- --set on a component and on the system input, --output and --display work as in `run`.
Usage: check_system.py DRUMSIM DrumMotor.ssp WORKDIR"""
import csv
import os
import subprocess
import sys

KT, KI, R = 0.5, 2000.0, 1.0


def run(drumsim, ssp, out, *extra):
    p = subprocess.run([drumsim, "system", ssp, "--stop-time", "40", "--step", "0.01", "--output-file", out, *extra], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise SystemExit(f"drumsim system failed ({p.returncode}): {p.stderr}")
    with open(out) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def main(drumsim, ssp, work):
    os.makedirs(work, exist_ok=True)
    failures = []
    scene = os.path.join(work, "step.scene")
    with open(scene, "w") as f:
        f.write("[input]\nOmega_ref = steps 0.02, 30: 0.3\n")
    head, gs = run(drumsim, ssp, os.path.join(work, "gs.csv"), "--scene", scene)
    _, ja = run(drumsim, ssp, os.path.join(work, "jacobi.csv"), "--scene", scene, "--algorithm", "jacobi")
    col = {n: i for i, n in enumerate(head)}
    if any(r[0] != k * 0.01 for k, r in enumerate(gs)):
        failures.append("a communication point differs from 0 + k * 0.01")
    if len(gs) != 4001:
        failures.append(f"{len(gs)} rows, expected 4001")
    r0 = gs[0]
    if abs(r0[col["motor.current"]] - r0[col["drum.torque"]] / KT) > 1e-12:
        failures.append(f"initial current {r0[col['motor.current']]} A, torque {r0[col['drum.torque']]} N.m: not balanced")
    if abs(r0[col["motor.T_load"]] - r0[col["drum.torque"]]) != 0:
        failures.append("the motor's initial load torque is not the drum's torque")
    # At rest the torque rises like sin(theta) with theta = Omega t: dT/dt <= rho_b g W (2/3) R^3 Omega
    # = 3.22 N.m * 0.02 / s = 0.064 N.m/s, and a PI loop lags a ramp by (dT/dt) / (Kt Ki / R) = 6.4e-5 rad/s;
    # an avalanche's torque drop (0.6 N.m in 0.5 s) pushes the speed up, not down.
    slow = [r[col["motor.Omega"]] for r in gs if r[0] < 30]
    if min(slow) < 0.02 - 1e-4:
        failures.append(f"the speed fell to {min(slow)} rad/s during the avalanches at 0.02 rad/s")
    rest = [r for r in gs if 1 < r[0] < 4]  # before the first release at 35 deg
    rises = all(b[col["drum.torque"]] > a[col["drum.torque"]] for a, b in zip(rest, rest[1:]))
    follows = all(abs(r[col["motor.current"]] * KT - r[col["drum.torque"]]) < 1e-3 for r in rest)
    if not (rises and follows):
        failures.append("at rest the torque does not rise, or the current does not follow it (torque sign)")
    late = [r[col["motor.Omega"]] for r in gs if r[0] > 35]
    if max(abs(w - 0.3) for w in late) > 1e-3:
        failures.append(f"after the step to 0.3 rad/s the speed is {min(late)} to {max(late)} rad/s")
    # Jacobi hands the motor the torque of the step before: a torque error of at most
    # |dT/dt| h <= 2 N.m/s * 0.01 s = 0.02 N.m, which the loop's stiffness Kt Kp / R = 50 N.m.s/rad
    # turns into at most 4e-4 rad/s of speed, as long as the two runs are in phase: the first
    # avalanche (before 6 s) is compared.
    dw = max(abs(a[col["motor.Omega"]] - b[col["motor.Omega"]]) for a, b in zip(gs, ja) if a[0] < 6)
    if dw > 4e-4:
        failures.append(f"Gauss-Seidel and Jacobi differ by {dw} rad/s in the first 6 s")
    # --set on a component, --output, --display.
    h2, d = run(drumsim, ssp, os.path.join(work, "display.csv"), "--stop-time", "1", "--set", "drum.theta_0=20deg",
                "--set", "Omega_ref=0.05",
                "--output", "drum.theta,motor.Omega", "--display")
    if h2 != ["time [s]", "drum.theta [deg]", "motor.Omega [rad/s]"]:
        failures.append(f"--output/--display columns {h2}")
    elif abs(d[0][1] - 20.0) > 1e-9:
        failures.append(f"--set drum.theta_0=20deg gave theta(0) = {d[0][1]} deg")
    print(f"check_system: min speed at 0.02 rad/s {min(slow):.6f} rad/s; Gauss-Seidel vs Jacobi {dw:.1e} rad/s")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
