#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Writes the two JSON files INTO-CPS Maestro 2 runs (`java -jar maestro.jar import sg1 mm.json
coe.json`) from an SSP 1.0 archive of FMU components: each component becomes an FMU key
"{NAME}" with one instance NAME; each connection between components becomes a Maestro
connection; the components' inline ParameterBindings become parameters; every connector is
logged. Maestro has no system inputs, so a system connector is refused (make_ssp.py
--no-system-input writes a system without one). The FMUs are extracted next to the JSON files.

coe.json: a fixed-step Jacobi master from startTime to stopTime (the SSD's DefaultExperiment
unless given) with step --step. Maestro sums its step sizes: its last point falls short of the
stop time by the rounding of that sum, and it leaves out the step that would cross it.

Usage: ssp_to_maestro.py SYSTEM.ssp OUTDIR [--step 0.01] [--stop-time T]
"""
import argparse
import json
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}


def convert(ssp, out, step, stop=None):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        system = root.find("ssd:System", NS)
        if system.find("ssd:Connectors/ssd:Connector", NS) is not None:
            raise SystemExit(f"{ssp}: the system has connectors of its own, which Maestro cannot drive: "
                             "expected connections between components only")
        fmus, params, logs = {}, {}, {}
        for comp in system.findall("ssd:Elements/ssd:Component", NS):
            name, source = comp.get("name"), comp.get("source")
            target = out / "fmus" / pathlib.PurePosixPath(source).name
            target.parent.mkdir(exist_ok=True)
            target.write_bytes(z.read(source))
            fmus["{" + name + "}"] = target.resolve().as_uri()
            for p in comp.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/"
                                  "ssv:Parameters/ssv:Parameter", NS):
                value = p[0].get("value")
                params[f"{{{name}}}.{name}.{p.get('name')}"] = float(value) if p[0].tag.endswith("Real") else value
            logs[f"{{{name}}}.{name}"] = [c.get("name") for c in comp.findall("ssd:Connectors/ssd:Connector", NS)
                                          if c.get("kind") in ("input", "output")]
    conns = {}
    for c in system.findall("ssd:Connections/ssd:Connection", NS):
        a, b = c.get("startElement"), c.get("endElement")
        conns.setdefault(f"{{{a}}}.{a}.{c.get('startConnector')}", []).append(f"{{{b}}}.{b}.{c.get('endConnector')}")
    de = root.find("ssd:DefaultExperiment", NS)
    start = float(de.get("startTime", 0)) if de is not None else 0.0
    end = stop if stop is not None else float(de.get("stopTime")) if de is not None else start + 1.0
    mm = {"fmus": fmus, "connections": conns, "parameters": params, "logVariables": logs}
    coe = {"startTime": start, "endTime": end, "algorithm": {"type": "fixed-step", "size": step}}
    (out / "mm.json").write_text(json.dumps(mm, indent=2))
    (out / "coe.json").write_text(json.dumps(coe, indent=2))
    return mm, coe


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ssp")
    ap.add_argument("outdir")
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--stop-time", type=float)
    a = ap.parse_args(argv)
    convert(a.ssp, a.outdir, a.step, a.stop_time)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
