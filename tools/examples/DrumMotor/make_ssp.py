#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Writes DrumMotor.ssp, the SSP 1.0 archive of RotatingDrum driven by DCMotorPI:

    SystemStructure.ssd          the system: two components, their connectors, the connections
    resources/RotatingDrum.fmu   copied in as they are
    resources/DCMotorPI.fmu

Connections (README, "Coupling to a motor"):
    DrumMotor.Omega_ref -> motor.Omega_ref   the speed set point, the system's input
    motor.Omega         -> drum.Omega        direct drive: the shaft speed is the drum's rate
    drum.torque         -> motor.T_load      the bed's torque, positive opposes positive Omega

Every connector carries its type and unit (the units are declared in the SSD's Units, with
the SI exponents of the FMUs' modelDescription.xml), so a master can check each connection.
Parameters given with --set INSTANCE.NAME=VALUE become the component's ParameterBindings, an
inline ssv:ParameterSet, each value typed as the FMU's variable is. The file is written with the standard library's ElementTree; the test
tests/system/check_ssp_schema.py validates it against the SSP 1.0 schema that fmpy ships.

--no-system-input leaves out the system's connector and its connection, for masters that read
only connections between components (libcosim): the set point is then the motor's own
Omega_ref, its start value or one bound with --set motor.Omega_ref=V.

Usage: make_ssp.py --drum RotatingDrum.fmu --motor DCMotorPI.fmu -o DrumMotor.ssp
                   [--set drum.theta_0=0.3] [--stop-time 120] [--no-system-input]
"""
import argparse
import sys
import xml.etree.ElementTree as ET
import zipfile

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"

# Units of the connectors, as BaseUnit exponents (the same as the FMUs declare).
UNITS = {
    "rad/s": {"rad": 1, "s": -1},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "rad": {"rad": 1},
    "A": {"A": 1},
    "V": {"kg": 1, "m": 2, "s": -3, "A": -1},
    "m2/s": {"m": 2, "s": -1},
}

# (name, kind, type, unit) of each component's connectors: the connected variables and the
# outputs a user of the example plots.
MOTOR = [("Omega_ref", "input", "Real", "rad/s"), ("T_load", "input", "Real", "N.m"),
         ("Omega", "output", "Real", "rad/s"), ("current", "output", "Real", "A"),
         ("voltage", "output", "Real", "V")]
DRUM = [("Omega", "input", "Real", "rad/s"), ("torque", "output", "Real", "N.m"),
        ("theta", "output", "Real", "rad"), ("flux", "output", "Real", "m2/s"),
        ("flowing", "output", "Boolean", None)]
CONNECTIONS = [(None, "Omega_ref", "motor", "Omega_ref"), ("motor", "Omega", "drum", "Omega"),
               ("drum", "torque", "motor", "T_load")]


def q(ns, tag):
    return f"{{{ns}}}{tag}"


def connectors(parent, items):
    cs = ET.SubElement(parent, q(SSD, "Connectors"))
    for name, kind, typ, unit in items:
        c = ET.SubElement(cs, q(SSD, "Connector"), name=name, kind=kind)
        t = ET.SubElement(c, q(SSC, typ))
        if unit:
            t.set("unit", unit)


def variable_types(fmu):
    """Name -> type element (Real, Integer, Boolean, String, Enumeration) of the FMU's variables."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    types = {}
    for v in root.iter("ScalarVariable"):
        for child in v:
            types[v.get("name")] = child.tag
    return types


def bindings(comp, values, types):
    if not values:
        return
    pb = ET.SubElement(ET.SubElement(comp, q(SSD, "ParameterBindings")), q(SSD, "ParameterBinding"))
    ps = ET.SubElement(ET.SubElement(pb, q(SSD, "ParameterValues")), q(SSV, "ParameterSet"), version="1.0",
                       name=comp.get("name") + "_parameters")
    params = ET.SubElement(ps, q(SSV, "Parameters"))
    for name, value in values:
        if name not in types:
            raise SystemExit(f"make_ssp.py: --set {comp.get('name')}.{name}: the FMU has no variable '{name}'")
        kind = {"Enumeration": "Integer"}.get(types[name], types[name])
        p = ET.SubElement(params, q(SSV, "Parameter"), name=name)
        text = repr(float(value)) if kind == "Real" else str(int(float(value))) if kind == "Integer" else value
        ET.SubElement(p, q(SSV, kind), value=text)


def ssd(sets, stop_time, types, system_input=True):
    ET.register_namespace("ssd", SSD)
    ET.register_namespace("ssc", SSC)
    ET.register_namespace("ssv", SSV)
    root = ET.Element(q(SSD, "SystemStructureDescription"), version="1.0", name="DrumMotor")
    system = ET.SubElement(root, q(SSD, "System"), name="DrumMotor",
                           description="RotatingDrum driven by a DC motor under PI speed control")
    if system_input:
        connectors(system, [("Omega_ref", "input", "Real", "rad/s")])
    elements = ET.SubElement(system, q(SSD, "Elements"))
    for name, source, items in (("motor", "resources/DCMotorPI.fmu", MOTOR),
                                ("drum", "resources/RotatingDrum.fmu", DRUM)):
        comp = ET.SubElement(elements, q(SSD, "Component"), name=name, type="application/x-fmu-sharedlibrary",
                             source=source)
        connectors(comp, items)
        bindings(comp, [(n, v) for inst, n, v in sets if inst == name], types[name])
    conns = ET.SubElement(system, q(SSD, "Connections"))
    for se, sc, ee, ec in CONNECTIONS:
        if se is None and not system_input:
            continue
        c = ET.SubElement(conns, q(SSD, "Connection"), startConnector=sc, endElement=ee, endConnector=ec)
        if se:
            c.set("startElement", se)
    units = ET.SubElement(root, q(SSD, "Units"))
    for name, exps in UNITS.items():
        u = ET.SubElement(units, q(SSC, "Unit"), name=name)
        ET.SubElement(u, q(SSC, "BaseUnit"), {k: str(v) for k, v in exps.items()})
    ET.SubElement(root, q(SSD, "DefaultExperiment"), startTime="0", stopTime=repr(float(stop_time)))
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True) + b"\n"


def parse_set(text):
    name, eq, value = text.partition("=")
    inst, dot, var = name.partition(".")
    if not eq or not dot or inst not in ("drum", "motor") or not var:
        raise SystemExit(f"make_ssp.py: --set {text}: expected drum.NAME=VALUE or motor.NAME=VALUE")
    try:
        float(value)
    except ValueError:
        raise SystemExit(f"make_ssp.py: --set {text}: expected a number after '='")
    return inst, var, value


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--drum", required=True)
    ap.add_argument("--motor", required=True)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--set", action="append", default=[], type=parse_set)
    ap.add_argument("--stop-time", type=float, default=120.0)
    ap.add_argument("--no-system-input", action="store_true")
    a = ap.parse_args(argv)
    types = {"drum": variable_types(a.drum), "motor": variable_types(a.motor)}
    text = ssd(a.set, a.stop_time, types, not a.no_system_input)
    with zipfile.ZipFile(a.output, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        z.write(a.drum, "resources/RotatingDrum.fmu")
        z.write(a.motor, "resources/DCMotorPI.fmu")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
