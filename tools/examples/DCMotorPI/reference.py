# SPDX-License-Identifier: BSD-2-Clause
"""An independent solution of DCMotorPI's equations (readme.md) for its reference CSV: classic
fourth-order Runge-Kutta with fixed steps, each limiter switch located by bisection on the
step that crosses it (so no step straddles the kink of the vector field and the method keeps
its order), written without the FMU's code or its matrix exponentials.

Usage: reference.py SCENE_OUT CSV_OUT [DT]   writes the scene and the reference CSV
       reference.py --estimate                prints the error estimate |ref(dt) - ref(2 dt)|
"""
import sys

P = dict(R=1.0, L=1e-3, Kt=0.5, J=0.01, J_load=0.056, B=0.0, Kp=100.0, Ki=2000.0, V_max=24.0, T_aw=0.05)
STOP, STEP = 2.5, 0.01
# Reference speed and load torque, held over each communication step, as a master sets them.
REF = [(0.0, 0.02), (0.5, 0.3), (1.5, -0.3)]
LOAD = [(0.0, 1.6), (1.0, 1.0)]


def held(table, t):
    v = table[0][1]
    for t0, x in table:
        if t >= t0 - 1e-12:
            v = x
    return v


def v_unsat(x, r):
    return P["Kp"] * (r - x[1]) + P["Ki"] * x[2]


def mode(v):
    return 1 if v > P["V_max"] else -1 if v < -P["V_max"] else 0


def field(x, r, tl, m):
    i, w, z = x
    v = v_unsat(x, r)
    V = v if m == 0 else m * P["V_max"]
    jt = P["J"] + P["J_load"]
    dz = (r - w) + (0.0 if m == 0 else (V - v) / (P["Ki"] * P["T_aw"]))
    return ((V - P["R"] * i - P["Kt"] * w) / P["L"], (P["Kt"] * i - tl - P["B"] * w) / jt, dz)


def rk4(x, r, tl, m, h):
    k1 = field(x, r, tl, m)
    k2 = field([a + h / 2 * b for a, b in zip(x, k1)], r, tl, m)
    k3 = field([a + h / 2 * b for a, b in zip(x, k2)], r, tl, m)
    k4 = field([a + h * b for a, b in zip(x, k3)], r, tl, m)
    return [a + h / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4)]


def crosses(m, y, r):
    return mode(v_unsat(y, r)) != m


def advance(x, r, tl, m, h):
    """One step of length h in mode m; a switch inside it is located and the rest taken in
    the new mode."""
    while h > 0:
        y = rk4(x, r, tl, m, h)
        if not crosses(m, y, r):
            return y, m
        a, b = 0.0, h
        while b - a > 1e-13:
            c = 0.5 * (a + b)
            if crosses(m, rk4(x, r, tl, m, c), r):
                b = c
            else:
                a = c
        x = rk4(x, r, tl, m, b)
        m = mode(v_unsat(x, r))
        h -= b
    return x, m


def solve(dt):
    r, tl = held(REF, 0.0), held(LOAD, 0.0)
    # The balanced start: speed at the set point, the current that holds the load, the
    # integral that gives its voltage with zero error.
    i0 = (tl + P["B"] * r) / P["Kt"]
    x = [i0, r, (P["R"] * i0 + P["Kt"] * r) / P["Ki"]]
    rows = []
    n = round(STOP / STEP)
    sub = round(STEP / dt)
    for k in range(n + 1):
        t = k * STEP
        # A master reads the outputs at t before it sets the inputs of the next step, so the
        # voltage (fed through from Omega_ref) is the one of the inputs held until t.
        v = v_unsat(x, r)
        rows.append((t, x[1], x[0], max(-P["V_max"], min(P["V_max"], v))))
        if k == n:
            break
        r, tl = held(REF, t), held(LOAD, t)
        m = mode(v_unsat(x, r))
        for _ in range(sub):
            x, m = advance(x, r, tl, m, STEP / sub)
    return rows


def main(argv):
    if argv[1:2] == ["--estimate"]:
        a, b = solve(1e-5), solve(2e-5)
        for c, name in ((1, "Omega"), (2, "current"), (3, "voltage")):
            print(name, max(abs(p[c] - q[c]) for p, q in zip(a, b)))
        return 0
    scene, csv = argv[1], argv[2]
    dt = float(argv[3]) if len(argv) > 3 else 1e-5
    with open(scene, "w") as f:
        f.write("# DCMotorPI_ref.csv's experiment, written by reference.py\n[run]\n")
        f.write(f"stop_time = {STOP}\nstep = {STEP}\noutputs = Omega, current, voltage\n[input]\n")
        f.write("Omega_ref = steps " + ", ".join([f"{REF[0][1]}"] + [f"{t}: {v}" for t, v in REF[1:]]) + "\n")
        f.write("T_load = steps " + ", ".join([f"{LOAD[0][1]}"] + [f"{t}: {v}" for t, v in LOAD[1:]]) + "\n")
    with open(csv, "w") as f:
        f.write('"time","Omega","current","voltage"\n')
        for row in solve(dt):
            f.write(",".join(repr(v) for v in row) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
