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
    m = any_fmu.model
    with zipfile.ZipFile(any_fmu.path) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", f"binaries/linux64/{m}.so", "documentation/index.html"} <= names
        packed = z.read("modelDescription.xml").decode()
    committed = (ROOT / "modelDescription" / f"{m}.xml").read_text()
    assert packed == committed


def test_documentation_lists_every_variable_with_its_unit(any_fmu):
    with zipfile.ZipFile(any_fmu.path) as z:
        html = z.read("documentation/index.html").decode()
    for v in any_fmu.md.modelVariables:
        assert f"<code>{v.name}</code>" in html
        if v.unit:
            assert v.unit.replace("<", "&lt;") in html
    assert "[S0" in html
    if any_fmu.model == CONTROLLER:
        assert "Tyreus-Luyben" in html and "t<sub>k</sub> = t<sub>start</sub> + k Ts" in html
    elif any_fmu.model == "HydraulicMuscleArm":
        assert "A_eff(x) = dV_m/dx" in html and "RODAS" in html
    else:
        assert "tanh((t - t0)/tau)" in html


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


PLANT_PARAMETERS = """N l0 r0 alpha0 R theta0 theta_max m_load m_arm L b_v tau_c w_eps k_stop c_stop p_s p_t c_v
tau_v q_sat beta_e V_h G_L dp_reg p_floor enc_counts theta_start""".split()


def test_plant_model_description_contract(plant):
    md = plant.md
    assert md.coSimulation.modelIdentifier == "HydraulicMuscleArm"
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["u_v"].causality == "input" and by_name["u_v"].unit == "V"
    outputs = {"theta": "rad", "theta_enc": "rad", "omega": "rad/s", "p_m": "Pa", "q_v": "m3/s", "x_v": "V",
               "V_m": "m3", "F_m": "N"}
    for name, unit in outputs.items():
        assert by_name[name].causality == "output" and by_name[name].unit == unit, name
    for name in PLANT_PARAMETERS:
        assert by_name[name].causality == "parameter", name
    defaults = {"l0": 0.1778, "r0": 6.35e-3, "R": 0.034, "m_load": 4.54, "m_arm": 0.5, "L": 0.4182, "b_v": 3.4,
                "tau_c": 0.5, "w_eps": 0.01, "k_stop": 5e3, "c_stop": 50.0, "p_s": 7.6e5, "p_t": 0.0,
                "c_v": 7.062e-8, "beta_e": 6e6, "V_h": 30e-6, "G_L": 0.0, "dp_reg": 2000.0, "p_floor": -0.9e5}
    for name, value in defaults.items():
        assert float(by_name[name].start) == value, name
    import math
    assert abs(float(by_name["alpha0"].start) - math.radians(29.7)) < 1e-15
    assert abs(float(by_name["theta_start"].start) - math.radians(-10)) < 1e-15
    assert abs(float(by_name["tau_v"].start) - 1 / (2 * math.pi * 10)) < 1e-15
    assert abs(float(by_name["q_sat"].start) * 6e4 - 4.0) < 1e-12
    assert int(by_name["N"].start) == 6 and int(by_name["enc_counts"].start) == 10000
    assert by_name["p_m"].displayUnit == "bar" and by_name["q_v"].displayUnit == "L/min"
    assert by_name["theta"].displayUnit == "deg"
    assert [u.variable.name for u in md.outputs][:8] == list(outputs)
