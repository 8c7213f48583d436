# SPDX-License-Identifier: BSD-2-Clause
"""What the peer tests of DrumMotor.ssp share: a run of drumsim system, the CSV as columns, and
the comparison with a peer's series.

The tolerance. On the same master algorithm (Jacobi) and step, a peer calls the same binaries
with the same inputs in the same order; what differs is the communication times: fmpy and
Maestro sum their steps (t_n off t0 + n h by at most n eps t_n, 3000 * 1.1e-16 * 30 s = 1e-11 s
over 30 s), libcosim counts integer nanoseconds (t_n within an ulp), and each passes h = 0.01
where drumsim passes t_{n+1} - t_n (an ulp of t apart, 3.6e-15 s). No output moves faster than
its scale (its largest magnitude in the run) over the motor's electrical time constant, 1 ms,
so a time offset of 1e-11 s moves it by at most 1e-8 of its scale. Measured: 1e-12 of scale."""
import csv
import subprocess

REL_TOL = 1e-8


def run_drumsim(drumsim, ssp, out, *args):
    p = subprocess.run([drumsim, "system", ssp, "--algorithm", "jacobi", "--output-file", out, *args],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise SystemExit(f"drumsim system failed ({p.returncode}): {p.stderr}")
    return read_csv(out)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    words = {"true": 1.0, "false": 0.0}
    cols = {h: [] for h in rows[0]}
    for r in rows[1:]:
        for h, x in zip(rows[0], r):
            cols[h].append(words.get(x.strip().lower(), None) if x.strip().lower() in words else float(x))
    return cols


def compare(title, ours, theirs, names, shift=0):
    """theirs[name][k] against ours[name][k + shift] for every k both have; returns the failures.
    shift 1 where the peer's row k holds the values at t_{k+1}; -1 where it holds an input as
    it was during the step that ended at t_k (drumsim's row at t_k gives it as the connection
    gives it at t_k, the source's new value)."""
    failures, worst = [], []
    for name in names:
        a, b = ours[name], theirs[name]
        ks = range(max(0, -shift), min(len(b), len(a) - shift))
        scale = max(max(abs(x) for x in a), 1e-300)
        diffs = {k: abs(a[k + shift] - b[k]) for k in ks}
        k = max(ks, key=diffs.__getitem__)
        worst.append(f"{name} {diffs[k]:.1e} ({diffs[k] / scale:.1e} of scale)")
        if diffs[k] > REL_TOL * scale:
            failures.append(f"{title}: {name} differs by {diffs[k]:.3e} at t = {ours['time'][k + shift]:.2f} s "
                            f"(drumsim {a[k + shift]!r}, peer {b[k]!r}); tolerance {REL_TOL:.0e} of {scale:.3g}")
    print(f"{title}: worst " + "; ".join(worst))
    return failures
