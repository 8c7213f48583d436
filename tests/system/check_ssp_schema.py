# SPDX-License-Identifier: BSD-2-Clause
"""DrumMotor.ssp against the SSP 1.0 schema that fmpy ships (fmpy/ssp/schema, read from the
installed fmpy at test time): the archive holds SystemStructure.ssd and both FMUs under
resources/, the SSD is valid, and fmpy's own reader takes it. A copy with one required
attribute removed must fail, so the validation is shown to look at the file.
Usage: check_ssp_schema.py DrumMotor.ssp"""
import os
import sys
import zipfile

import fmpy
from lxml import etree


def main(path):
    schema_dir = os.path.join(os.path.dirname(fmpy.__file__), "ssp", "schema")
    xsd = os.path.join(schema_dir, "SystemStructureDescription.xsd")
    if not os.path.exists(xsd):
        print(f"fmpy ships no SSP schema at {xsd}")
        return 77
    schema = etree.XMLSchema(file=xsd)
    failures = []
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        for want in ("SystemStructure.ssd", "resources/RotatingDrum.fmu", "resources/DCMotorPI.fmu"):
            if want not in names:
                failures.append(f"{path} lacks {want}")
        text = z.read("SystemStructure.ssd")
    doc = etree.fromstring(text)
    if not schema.validate(doc):
        failures += [f"schema: line {e.line}: {e.message}" for e in schema.error_log]
    broken = etree.fromstring(text)
    conn = broken.find(".//{http://ssp-standard.org/SSP1/SystemStructureDescription}Connector")
    del conn.attrib["kind"]
    if schema.validate(broken):
        failures.append("a Connector without its required kind passed the schema")
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(path, validate=True)
    comps = sorted(e.name for e in ssd.system.elements)
    if comps != ["drum", "motor"]:
        failures.append(f"fmpy reads the components {comps}")
    conns = sorted((c.startElement or "", c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections)
    want = sorted([("", "Omega_ref", "motor", "Omega_ref"), ("motor", "Omega", "drum", "Omega"),
                   ("drum", "torque", "motor", "T_load")])
    if conns != want:
        failures.append(f"fmpy reads the connections {conns}")
    for f in failures:
        print("FAIL:", f)
    print(f"check_ssp_schema: SystemStructure.ssd valid against {xsd}; {len(conns)} connections")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
