#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""DefaultExperiment's tolerance is the rtol the FMU uses by default: the attribute is there (a
master reading the model description, the FMI Library for one, otherwise warns that it returns a
default value of its own) and it equals rtol's start value, so that a master passing it to
fmi2SetupExperiment runs what a master passing nothing runs.

Usage: check_default_tolerance.py RotatingDrum.fmu (or an unpacked folder, or modelDescription.xml)"""
import os
import sys
import xml.etree.ElementTree as ET
import zipfile


def read_md(path):
    if os.path.isdir(path):
        path = os.path.join(path, "modelDescription.xml")
    if path.endswith(".xml"):
        with open(path, "rb") as f:
            return f.read()
    with zipfile.ZipFile(path) as z:
        return z.read("modelDescription.xml")


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    if not os.path.exists(argv[1]):
        print(f"skipped: {argv[1]} does not exist (build the FMU first)")
        return 77
    root = ET.fromstring(read_md(argv[1]))
    de = root.find("DefaultExperiment")
    if de is None or de.get("tolerance") is None:
        print("FAIL: DefaultExperiment has no tolerance attribute")
        return 1
    rtol = [v for v in root.iter("ScalarVariable") if v.get("name") == "rtol"]
    if len(rtol) != 1 or rtol[0].find("Real") is None or rtol[0].find("Real").get("start") is None:
        print("FAIL: no Real variable rtol with a start value")
        return 1
    tol, start = float(de.get("tolerance")), float(rtol[0].find("Real").get("start"))
    print(f"DefaultExperiment tolerance = {tol!r}, rtol start = {start!r}")
    if tol != start:
        print("FAIL: they differ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
