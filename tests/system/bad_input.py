# SPDX-License-Identifier: BSD-2-Clause
"""drumsim system on broken systems: each is refused with exit 2 and one line on standard
error that names the element at fault (and, where there is one, its line in
SystemStructure.ssd). Each case edits the SSD of DrumMotor.ssp or the archive itself.
Usage: bad_input.py DRUMSIM DrumMotor.ssp WORKDIR"""
import os
import re
import subprocess
import sys
import zipfile


def variant(src, dst, edit=None, drop=None, extra=None):
    with zipfile.ZipFile(src) as z:
        items = {n: z.read(n) for n in z.namelist()}
    if edit:
        items["SystemStructure.ssd"] = edit(items["SystemStructure.ssd"].decode()).encode()
    for n in drop or ():
        items.pop(n)
    items.update(extra or {})
    with zipfile.ZipFile(dst, "w") as z:
        for n, data in items.items():
            z.writestr(n, data)


def two_drums(ssd):
    """A second drum, each drum's theta_dot driving the other's Omega: theta_dot depends directly
    on Omega (RotatingDrum's Outputs list no dependencies, so every output depends on every input)."""
    drum = re.search(r'<ssd:Component name="drum".*?</ssd:Component>', ssd, re.S).group(0)
    drum = drum.replace('<ssd:Connector name="theta" kind="output">',
                        '<ssd:Connector name="theta_dot" kind="output"><ssc:Real unit="rad/s" /></ssd:Connector>\n'
                        '<ssd:Connector name="theta" kind="output">')
    ssd = ssd.replace(re.search(r'<ssd:Component name="drum".*?</ssd:Component>', ssd, re.S).group(0),
                      drum + "\n" + drum.replace('name="drum"', 'name="drum2"'))
    ssd = re.sub(r'<ssd:Connection startConnector="Omega" endElement="drum" endConnector="Omega" startElement="motor" />',
                 '<ssd:Connection startElement="drum2" startConnector="theta_dot" endElement="drum" endConnector="Omega" />\n'
                 '<ssd:Connection startElement="drum" startConnector="theta_dot" endElement="drum2" endConnector="Omega" />',
                 ssd)
    return ssd


def two_motors(ssd):
    """A second motor whose speed sets the first one's set point and the other way round. No
    output depends directly on an input in the steps (Omega is a state), but at the start each
    motor's Omega is its Omega_ref (ModelStructure/InitialUnknowns): a loop at the start only."""
    motor = re.search(r'<ssd:Component name="motor".*?</ssd:Component>', ssd, re.S).group(0)
    ssd = ssd.replace(motor, motor + "\n" + motor.replace('name="motor"', 'name="motor2"'))
    return ssd.replace('<ssd:Connection startConnector="Omega_ref" endElement="motor" endConnector="Omega_ref" />',
                       '<ssd:Connection startElement="motor2" startConnector="Omega" endElement="motor" '
                       'endConnector="Omega_ref" />\n<ssd:Connection startElement="motor" startConnector="Omega" '
                       'endElement="motor2" endConnector="Omega_ref" />\n<ssd:Connection startConnector="Omega_ref" '
                       'endElement="drum" endConnector="Omega" />').replace(
                       '<ssd:Connection startConnector="Omega" endElement="drum" endConnector="Omega" startElement="motor" />',
                       '')


CASES = [
    # name, how to make it, a pattern the one-line message must match
    ("not_a_zip", lambda s, d: open(d, "wb").write(b"PK\x03\x04 this is not an archive"), r"not a readable zip archive"),
    ("no_ssd", lambda s, d: variant(s, d, drop=["SystemStructure.ssd"]), r"has no SystemStructure\.ssd"),
    ("malformed", lambda s, d: variant(s, d, edit=lambda x: x.replace("</ssd:System>", "</ssd:Sys>")),
     r"SystemStructure\.ssd line \d+: malformed XML"),
    ("unknown_connector", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        'endElement="drum" endConnector="Omega"', 'endElement="drum" endConnector="Omegaa"')),
     r"line \d+: connection to drum\.Omegaa: the component declares no connector 'Omegaa'"),
    ("unknown_variable", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        '<ssd:Connector name="flux" kind="output">', '<ssd:Connector name="fluxx" kind="output">')),
     r"line \d+: connector 'fluxx' of component 'drum': RotatingDrum has no variable 'fluxx'"),
    ("unknown_element", lambda s, d: variant(s, d, edit=lambda x: x.replace('startElement="drum"', 'startElement="drun"')),
     r"line \d+: connection from drun\.torque: the system has no element 'drun'"),
    ("type_connector", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        '<ssd:Connector name="torque" kind="output">\n            <ssc:Real unit="N.m" />',
        '<ssd:Connector name="torque" kind="output">\n            <ssc:Integer />')),
     r"line \d+: connector 'drum\.torque' is declared Integer but the FMU's variable is Real: mismatched types"),
    ("type_connection", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        'startElement="drum"', 'startElement="drum"').replace('startConnector="torque"', 'startConnector="flowing"')),
     r"line \d+: connection drum\.flowing \(Boolean\) -> motor\.T_load \(Real\): mismatched types"),
    ("unit_connector", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        '<ssd:Connector name="T_load" kind="input">\n            <ssc:Real unit="N.m" />',
        '<ssd:Connector name="T_load" kind="input">\n            <ssc:Real unit="rad/s" />')),
     r"line \d+: connector 'motor\.T_load' has unit rad/s but the FMU's variable has N\.m: mismatched units"),
    ("unit_connection", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        'startConnector="torque" endElement="motor" endConnector="T_load"',
        'startConnector="theta" endElement="motor" endConnector="Omega_ref"').replace(
        '<ssd:Connection startConnector="Omega_ref" endElement="motor" endConnector="Omega_ref" />', '').replace(
        '<ssd:Connector name="Omega_ref" kind="input">\n        <ssc:Real unit="rad/s" />\n      </ssd:Connector>\n', '')),
     r"line \d+: connection drum\.theta \[rad\] -> motor\.Omega_ref \[rad/s\]: mismatched units"),
    ("loop", lambda s, d: variant(s, d, edit=two_drums),
     r"algebraic loop of direct feedthrough: drum2?\.(theta_dot|Omega) -> .* -> drum2?\.(theta_dot|Omega) "),
    ("loop_at_start", lambda s, d: variant(s, d, edit=two_motors),
     r"algebraic loop of direct feedthrough at the start: motor2?\.(Omega|Omega_ref) -> .* \(each output depends "
     r"directly on the input before it, by ModelStructure/InitialUnknowns\)"),
    ("driven_twice", lambda s, d: variant(s, d, edit=lambda x: x.replace(
        "</ssd:Connections>", '<ssd:Connection startElement="drum" startConnector="theta" endElement="motor" '
        'endConnector="T_load" /></ssd:Connections>')),
     r"line \d+: motor\.T_load is already driven by the connection on line \d+"),
    ("escaping_source", lambda s, d: variant(s, d, edit=lambda x: x.replace('source="resources/DCMotorPI.fmu"',
                                                                            'source="../DCMotorPI.fmu"')),
     r"line \d+: component 'motor' source=\"\.\./DCMotorPI\.fmu\""),
    ("missing_fmu", lambda s, d: variant(s, d, drop=["resources/DCMotorPI.fmu"]),
     r"line \d+: component 'motor' \(resources/DCMotorPI\.fmu\): cannot open FMU"),
    ("nested_system", lambda s, d: variant(s, d, edit=lambda x: x.replace("</ssd:Elements>",
                                                                          '<ssd:System name="inner" /></ssd:Elements>')),
     r"line \d+: element <System>: drumsim runs a flat system"),
    ("wrong_kind", lambda s, d: variant(s, d, edit=lambda x: x.replace('<ssd:Connector name="current" kind="output">',
                                                                       '<ssd:Connector name="current" kind="input">')),
     r"line \d+: connector 'motor\.current' has kind input but the FMU's variable has causality output"),
]


def main(drumsim, ssp, work):
    os.makedirs(work, exist_ok=True)
    failures = 0
    for name, make, pattern in CASES:
        path = os.path.join(work, name + ".ssp")
        make(ssp, path)
        p = subprocess.run([drumsim, "system", path, "--stop-time", "0.1", "--output-file", os.devnull],
                           capture_output=True, text=True, timeout=120)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        ok = p.returncode == 2 and len(lines) == 1 and re.search(pattern, lines[0])
        print(f"{'ok  ' if ok else 'FAIL'} {name}: exit {p.returncode}: {' | '.join(lines)[:400]}")
        failures += not ok
    print(f"bad_input: {len(CASES) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
