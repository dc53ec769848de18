"""The packaged controller FMU against the standard's tooling and the
project's own rules: fmpy validation, fmutool's check, exported symbols,
the committed modelDescription, the documentation."""
import subprocess
import zipfile

from fmpy.validation import validate_fmu

from conftest import CONTROLLER, ROOT

FMI2_CS_FUNCTIONS = sorted("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())


def test_fmpy_validation_reports_no_problem(controller_fmu):
    assert validate_fmu(str(controller_fmu)) == []


def test_fmutool_check_passes(controller_fmu):
    fmutool = ROOT / ".venv" / "bin" / "fmutool"
    r = subprocess.run([str(fmutool), "-input", str(controller_fmu), "-check"],
                       capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "This FMU seems to be compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out
    assert "ERROR" not in out, out


def test_exports_exactly_the_fmi2_cosimulation_api(controller_dir):
    so = controller_dir / "binaries" / "linux64" / f"{CONTROLLER}.so"
    r = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    symbols = sorted(line.split()[-1] for line in r.stdout.splitlines() if line.strip())
    assert symbols == FMI2_CS_FUNCTIONS
    assert len(symbols) == 34


def test_archive_layout_and_committed_model_description(controller_fmu):
    with zipfile.ZipFile(controller_fmu) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", f"binaries/linux64/{CONTROLLER}.so",
                "documentation/index.html"} <= names
        packed = z.read("modelDescription.xml").decode()
        html = z.read("documentation/index.html").decode()
    committed = (ROOT / "modelDescription" / f"{CONTROLLER}.xml").read_text()
    assert packed == committed


def test_documentation_lists_every_variable_with_its_unit(controller_fmu, controller_md):
    with zipfile.ZipFile(controller_fmu) as z:
        html = z.read("documentation/index.html").decode()
    for v in controller_md.modelVariables:
        assert f"<code>{v.name}</code>" in html
        if v.unit:
            assert v.unit in html
    assert "Tyreus-Luyben" in html and "[S0 p.5]" in html
    assert "t<sub>k</sub> = t<sub>start</sub> + k Ts" in html


def test_model_description_contract(controller_md):
    md = controller_md
    cs = md.coSimulation
    assert md.fmiVersion == "2.0" and cs.modelIdentifier == CONTROLLER
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canInterpolateInputs and not cs.providesDirectionalDerivative and not cs.canRunAsynchronuously
    assert float(md.defaultExperiment.stepSize) == 0.001
    by_name = {v.name: v for v in md.modelVariables}
    for name in ["theta_ref", "theta_ref_der", "theta", "p_m"]:
        assert by_name[name].causality == "input"
    for name in ["u_v", "u_ff", "p_ref"]:
        assert by_name[name].causality == "output"
    units = {"theta_ref": "rad", "theta_ref_der": "rad/s", "theta": "rad", "p_m": "Pa", "u_v": "V",
             "u_ff": "V", "p_ref": "Pa", "Kp": "V/rad", "Ki": "V/(rad.s)", "Kp_outer": "Pa/rad",
             "Ki_outer": "Pa/(rad.s)", "Kp_inner": "V/Pa", "u_min": "V", "u_max": "V", "Ts": "s"}
    for name, unit in units.items():
        assert by_name[name].unit == unit, name
    defaults = {"Kp": 2.984, "Ki": 3.598, "Kp_outer": 1.109e6, "Ki_outer": 1.532e6, "Kp_inner": 2e-5,
                "Ts": 1e-3, "u_min": -10.0, "u_max": 10.0, "r0": 6.35e-3, "l0": 0.1778, "R": 0.034,
                "c_v": 7.062e-8, "p_s": 7.6e5}
    for name, value in defaults.items():
        assert float(by_name[name].start) == value, name
    assert int(by_name["mode"].start) == 1 and int(by_name["N"].start) == 6
    display = {u.name: {d.name: d.factor for d in u.displayUnits} for u in md.unitDefinitions}
    assert abs(display["rad"]["deg"] - 57.29577951308232) < 1e-12
    assert display["Pa"]["bar"] == 1e-5
    outputs = [u.variable.name for u in md.outputs]
    assert outputs == ["u_v", "u_ff", "p_ref"]
    cats = [c.name for c in md.logCategories]
    assert {"logStatusError", "logStatusWarning", "logAll"} <= set(cats)
