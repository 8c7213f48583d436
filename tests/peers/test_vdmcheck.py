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


def vdmcheck(folder, fmu):
    proc = subprocess.run(["java", "-jar", str(pathlib.Path(folder, "vdmcheck2.jar").resolve()), str(fmu)],
                          capture_output=True, text=True, timeout=600)
    return proc.stdout + proc.stderr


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
    report = vdmcheck(folder, fmu)
    print("VDMCheck2 on the FMU:", report.strip())
    assert report.strip().endswith("No errors found."), "VDMCheck2 finds errors in RotatingDrum.fmu"
    with tempfile.TemporaryDirectory(prefix="drum_vdm_") as tmp:
        broken = pathlib.Path(tmp, "broken.fmu")
        without_first_output(fmu, broken)
        report = vdmcheck(folder, broken)
    print("VDMCheck2 on a copy with one output left out of ModelStructure:", report.strip().splitlines()[0])
    assert "validOutputs" in report and "Errors found." in report, "VDMCheck2 misses a broken ModelStructure"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
