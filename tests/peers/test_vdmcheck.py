# SPDX-License-Identifier: BSD-2-Clause
"""VDMCheck2 (INTO-CPS), a formal model of FMI 2.0's static rules for modelDescription.xml in
VDM-SL, on RotatingDrum.fmu: it must find no error. It checks what the XSD cannot: the
ModelStructure against the variables' causalities, the combinations of causality,
variability and initial, start values against min and max, units and types. So that this is
not a pass by construction, the same FMU with one output left out of ModelStructure/Outputs
must be reported, by the rule that names it.
Usage: test_vdmcheck.py RotatingDrum.fmu vdmcheck2-folder"""
import pathlib
import re
import subprocess
import sys
import tempfile
import zipfile


def vdmcheck(folder, fmu, vdm_out):
    """VDMCheck2's exit status and the lines of its report (stdout). The JVM may add lines of
    its own on stderr (JAVA_TOOL_OPTIONS, say); they are shown, not judged. -v keeps the VDM
    source it writes for a failing FMU out of the tool's folder."""
    proc = subprocess.run(["java", "-jar", str(pathlib.Path(folder, "vdmcheck2.jar").resolve()), "-v", str(vdm_out),
                           str(fmu)], capture_output=True, text=True, timeout=600)
    if proc.stderr.strip():
        print("VDMCheck2's stderr:", proc.stderr.strip())
    return proc.returncode, [line.strip() for line in proc.stdout.splitlines() if line.strip()]


def without_first_output(fmu, out):
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode("utf-8")
                broken, n = re.subn(r"(<Outputs>\s*)<Unknown [^>]*/>", r"\1", text, count=1)
                assert n == 1, "no output in ModelStructure to leave out"
                data = broken.encode("utf-8")
            dst.writestr(item, data)


def main(fmu, folder):
    if not pathlib.Path(folder, "vdmcheck2.jar").is_file():
        raise SystemExit(f"{folder}/vdmcheck2.jar is missing: tools/setup.sh --peers fetches it")
    with tempfile.TemporaryDirectory(prefix="drum_vdm_") as tmp:
        rc, lines = vdmcheck(folder, fmu, pathlib.Path(tmp, "good.vdm"))
        print(f"VDMCheck2 on the FMU (exit {rc}):", " / ".join(lines))
        assert rc == 0 and "No errors found." in lines, "VDMCheck2 finds errors in RotatingDrum.fmu"
        broken = pathlib.Path(tmp, "broken.fmu")
        without_first_output(fmu, broken)
        rc, lines = vdmcheck(folder, broken, pathlib.Path(tmp, "broken.vdm"))
    print(f"VDMCheck2 on a copy with one output left out of ModelStructure (exit {rc}):", lines[0] if lines else "")
    assert rc == 1 and "Errors found." in lines and any(line.startswith("validOutputs:") for line in lines), \
        "VDMCheck2 misses a broken ModelStructure"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
