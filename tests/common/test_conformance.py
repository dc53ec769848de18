"""Every packaged FMU of dist/ against the standard's tooling and the
project's own rules: fmpy validation, fmutool's check, exported symbols,
the archive's layout, the committed modelDescription, the documentation."""
import datetime
import re
import struct
import subprocess
import zipfile

from fmpy.validation import validate_fmu

from packages import ROOT, library_suffix, platform_folder

FMI2_CS_FUNCTIONS = sorted("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())


def test_fmpy_validation_reports_no_problem(any_fmu):
    assert validate_fmu(str(any_fmu.path)) == []


def test_fmutool_check_passes(any_fmu):
    fmutool = ROOT / ".venv" / "bin" / "fmutool"
    r = subprocess.run([str(fmutool), "-input", str(any_fmu.path), "-check"],
                       capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "This FMU seems to be compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out
    assert "ERROR" not in out, out


def test_exports_exactly_the_fmi2_cosimulation_api(any_fmu):
    r = subprocess.run(["nm", "-D", "--defined-only", str(any_fmu.so)], capture_output=True, text=True, check=True)
    symbols = sorted(line.split()[-1] for line in r.stdout.splitlines() if line.strip())
    assert symbols == FMI2_CS_FUNCTIONS
    assert len(symbols) == 34


def test_archive_layout_and_committed_model_description(any_fmu):
    """The packed modelDescription is the committed one plus the build's
    generationDateAndTime (ISO 8601, UTC); the icon is a 100 x 100 PNG."""
    m = any_fmu.model
    with zipfile.ZipFile(any_fmu.path) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", f"binaries/{platform_folder()}/{m}{library_suffix()}", "documentation/index.html",
                "model.png"} <= names
        packed = z.read("modelDescription.xml").decode()
        icon = z.read("model.png")
    stamp = re.search(r' generationDateAndTime="([^"]*)"', packed)
    assert stamp, "no generationDateAndTime"
    datetime.datetime.strptime(stamp[1], "%Y-%m-%dT%H:%M:%SZ")
    committed = (ROOT / "modelDescription" / f"{m}.xml").read_text()
    assert packed.replace(stamp[0], "") == committed
    assert icon[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", icon[16:24]) == (100, 100)


def test_licence_in_the_model_description_and_the_archive(any_fmu):
    """Every FMU may be embedded in a commercial tool: its model description
    names the copyright and the licence (SPDX MIT OR Apache-2.0, as the
    source's LICENSE says), and it carries the licence texts themselves."""
    assert any_fmu.md.copyright.startswith("Copyright (c) 2026 the McKibben muscle FMUs authors")
    assert any_fmu.md.license.startswith("MIT OR Apache-2.0")
    with zipfile.ZipFile(any_fmu.path) as z:
        for name in ("LICENSE", "LICENSE-MIT", "LICENSE-APACHE"):
            assert z.read(f"documentation/licenses/{name}") == (ROOT / name).read_bytes(), name
    assert "Permission is hereby granted, free of charge" in (ROOT / "LICENSE-MIT").read_text()
    assert "Apache License" in (ROOT / "LICENSE-APACHE").read_text()
    assert "MIT OR Apache-2.0" in (ROOT / "LICENSE").read_text()


def test_documentation_lists_every_variable_and_stands_on_its_own(any_fmu):
    with zipfile.ZipFile(any_fmu.path) as z:
        html = z.read("documentation/index.html").decode()
    for v in any_fmu.md.modelVariables:
        assert f"<code>{v.name}</code>" in html
        if v.unit:
            assert v.unit.replace("<", "&lt;") in html
    # The page of docs/ that documents it, rendered: equations and sources.
    assert html.count("<h2>") >= 3 and "<pre><code>" in html or "<table>" in html
    assert len(html) > 4000
    # A user who clones the repository has no ../shared.
    for word in ("MODEL_SPEC", "../shared", "spec §"):
        assert word not in html, word
