#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""drumsim run finds the Python runtime a pythonfmu FMU needs: no --preload, no PYTHONHOME or
PYTHONPATH, only VIRTUAL_ENV (the venv that has pythonfmu). Checks that the run succeeds, that
drumsim says which libpython it loaded, and that validate reports one missing InitialUnknowns
entry per output (pythonfmu writes none), which run only warns about.

Usage: check_pythonfmu_autoload.py --drumsim DRUMSIM --work DIR  (run with the venv's python)"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    from agree_with_fmpy import build_pythonfmu
except ImportError as e:  # numpy, fmpy or pythonfmu missing: nothing to build the FMU with
    print(f"skipped: {e}")
    sys.exit(77)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--drumsim", required=True)
    ap.add_argument("--work", required=True)
    o = ap.parse_args()
    os.makedirs(o.work, exist_ok=True)
    fmu = build_pythonfmu(o.work)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONHOME", "PYTHONPATH")}
    env["VIRTUAL_ENV"] = sys.prefix
    fails = []
    p = subprocess.run([o.drumsim, "run", fmu, "--stop-time", "1", "--step", "0.1", "--set", "kp=3"],
                       capture_output=True, text=True, env=env)
    print(p.stderr.strip())
    if p.returncode != 0:
        fails.append(f"drumsim run without --preload exited {p.returncode}")
    if not re.search(r"needs the Python runtime \(undefined symbol: \S+\): loaded \S*libpython3\.\d+\.so", p.stderr):
        fails.append("drumsim did not say which libpython it loaded")
    rows = [r for r in p.stdout.splitlines() if r and r[0].isdigit()]
    if len(rows) != 11:
        fails.append(f"{len(rows)} rows, expected 11 (0 to 1 s by 0.1 s)")
    v = subprocess.run([o.drumsim, "validate", fmu, "--no-xsd"], capture_output=True, text=True, env=env)
    missing = re.findall(r"'(\w+)' .* is missing from ModelStructure/InitialUnknowns", v.stdout)
    print(f"validate: {len(missing)} outputs missing from InitialUnknowns: {', '.join(missing)}")
    if sorted(missing) != ["command", "integral"] or v.returncode != 1:
        fails.append(f"validate exited {v.returncode} with {missing}, expected exit 1 naming integral and command")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
