#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Runs tools/reproduction/run.sh on a built tree and checks what it wrote.

    check_reproduction.py BUILD_DIR OUT_DIR

Every tools/reproduction/fig*.py must have written a PNG named after it (figN*.png) in this
run, and the numbers docs/reproduction.md quotes from fig2.txt, fig8.txt and departures.txt
must still hold, so that neither the figures nor the page rot. Exit 77 (skipped) when the
Python used has no matplotlib."""
import glob
import os
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def main(argv):
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("skipped: no matplotlib in " + sys.executable)
        return 77
    build, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.png")) + glob.glob(os.path.join(out, "*.txt")):
        os.remove(old)
    start = time.time()
    env = dict(os.environ, DRUMFMU_REPRO_NO_BUILD="1", DRUMFMU_PYTHON=sys.executable)
    r = subprocess.run(["bash", os.path.join(TOP, "tools", "reproduction", "run.sh"), build, out], env=env,
                       capture_output=True, text=True)
    check(r.returncode == 0, f"run.sh exits 0 (got {r.returncode}; {r.stderr.strip()[-400:]})")
    for script in sorted(glob.glob(os.path.join(TOP, "tools", "reproduction", "fig*.py"))):
        name = os.path.basename(script)[:-3]
        pngs = [p for p in glob.glob(os.path.join(out, name + "*.png")) if os.path.getmtime(p) >= start - 1]
        check(bool(pngs), f"{name}.py wrote {name}*.png in this run")

    def table(name):
        path = os.path.join(out, name)
        return open(path).read().splitlines() if os.path.exists(path) else []

    # Fig. 2: every rate avalanches from rest, none ends in continuous flow (docs/reproduction.md)
    rows = [ln.split() for ln in table("fig2.txt")[1:]]
    check(len(rows) == 5, "fig2.txt has five rates")
    for r2 in rows:
        check(int(r2[2]) >= 20 and r2[3] == "0" and 21.0 < float(r2[5]) < 22.5,
              f"Omega = {r2[0]}: at least 20 stops, at rest at the end, theta_min in (21, 22.5) deg: {r2}")
    # Fig. 8: the report gives its avalanches 0.5 to 1 s; this one lasts 0.53 s
    head = table("fig8.txt")[:1]
    if head:
        words = head[0].replace("(", " ").replace(")", " ").replace("]", " ").replace(",", " ").split()
        nums = [float(w) for w in words if w.replace(".", "", 1).isdigit()]
        duration = nums[-1] - nums[-4]  # stop's upper bound minus release's lower bound
        check(0.45 < duration < 0.65, f"the avalanche of fig8 lasts {duration:.3f} s, in (0.45, 0.65)")
    else:
        check(False, "fig8.txt written")
    dep = table("departures.txt")
    narrow = [ln.split() for ln in dep[2:5]]
    check(len(narrow) == 3 and all(n[2] == "0" and n[3] == "1" for n in narrow),
          f"W = 17, 31, 56 mm: no stop in 60 s, still flowing: {narrow}")
    brackets = [ln for ln in dep if ln[:2] in ("1 ", "2 ")]
    check(len(brackets) == 6 and all("not bracketed" not in ln for ln in brackets),
          "the six Omega_c brackets of docs/accuracy.md still hold")
    drop = [ln for ln in dep if ln.startswith("theta_stop of the last")]
    check(bool(drop) and 12.0 < float(drop[0].split()[-2]) < 13.0, f"the avalanche drop is 12 to 13 deg: {drop}")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
