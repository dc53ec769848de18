"""The closed loop in independent FMI masters gives the Rust master's
metrics within +-0.2 dB, +-2 deg and +-3 % (the Eq. 9 step and sines at
1/4 Hz and 1 Hz, for the three controllers). Masters here: libcosim
(libcosimpy) and Ecos (ecospy) directly, fmpy's and libcosim's SSP
loaders on the shipped .ssp, and an fmucontainer FMU run in fmpy (the
fmpy master loop is in test_experiments.py). See the README for what each
master does differently."""
import csv
import subprocess

import pytest

from packages import COSIM, ROOT
from fmpy_master import bode_point, max_abs, step_metrics
import ecos_master
import libcosim_master
from fmpy_master import WIRING
from libcosim_master import experiment_values
from libcosim_ssp import run as libcosim_ssp_run

DIRECT = [libcosim_master.closed_loop, ecos_master.closed_loop]

MODES = {1: "pi", 2: "piff", 3: "pipff"}


def assert_step_agrees(got, row):
    """Step metrics (rise, delay, settling, overshoot) within 3 % of cosim's CSV row."""
    want = (float(row["rise_0_100"]), float(row["delay"]), float(row["settling_5pct"]), float(row["overshoot"]))
    for g, w, name in zip(got, want, ("rise", "delay", "settling", "overshoot")):
        assert float(g) == pytest.approx(w, rel=0.03), f"{name}: {g}, cosim {w}"


def assert_sine_agrees(point, row):
    """Magnitude within 0.2 dB, phase within 2 deg, RMS within 3 % of cosim's CSV row."""
    mag, phase, rms = point
    assert abs(mag - float(row["magnitude"])) <= 0.2
    assert abs(phase - float(row["phase"])) <= 2.0
    assert rms == pytest.approx(float(row["rms_error"]), rel=0.03)


@pytest.fixture(scope="module")
def rust(rust_suite):
    return rust_suite[0], rust_suite[1]


@pytest.mark.parametrize("runner", DIRECT, ids=["libcosim", "ecos"])
@pytest.mark.parametrize("mode", [1, 2, 3])
def test_direct_step(reference, controller, plant, rust, mode, runner):
    T, Y, R, U = runner(reference, controller, plant, mode, "step", 20.0)
    got = step_metrics(T, Y)
    row = rust[0][MODES[mode]]
    assert_step_agrees(got, row)
    assert max_abs(T, U, 5.0) == pytest.approx(float(row["max_u"]), rel=0.03)


# Each controller at one frequency and each frequency with two
# controllers, per master: every pairing the masters could get wrong
# differently is covered, at half the runs of the full grid.
SINE_CASES = [(1, 1.0), (2, 0.25), (3, 1.0)]
SSP_SINE_CASES = [(1, 0.25), (2, 1.0), (3, 0.25)]


@pytest.mark.parametrize("runner", DIRECT, ids=["libcosim", "ecos"])
@pytest.mark.parametrize("mode,f", SINE_CASES)
def test_direct_sine(reference, controller, plant, rust, mode, f, runner):
    T, Y, R, U = runner(reference, controller, plant, mode, f, 40.0)
    assert_sine_agrees(bode_point(T, Y, R, f), rust[1][(MODES[mode], f)])


# ---------------------------------------------------------------- the .ssp

SSP = ROOT / "dist" / "MuscleArmClosedLoop.ssp"
DEG = 3.141592653589793 / 180


def fmpy_ssp(mode, test):
    """fmpy's SSP simulation: it applies no ParameterBinding, so the
    system-level parameter files of the .ssp go in as its parameter_set."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, read_ssv
    if test == "step":
        files = ["plant.M-CAL.step", "reference.step", "variant." + MODES[mode]]
        extra = []
        t_end = 20.0
    else:
        files = ["plant.M-CAL.sine", "reference.sine", "variant." + MODES[mode]]
        extra = [Parameter(name="reference.frequency1", type="Real", value=float(test))]
        t_end = 40.0
    ps = read_ssv(str(SSP), resource=f"resources/MuscleArmClosedLoop.{files[0]}.ssv")
    for f in files[1:]:
        ps.parameters += read_ssv(str(SSP), resource=f"resources/MuscleArmClosedLoop.{f}.ssv").parameters
    # A later entry of the same name wins in fmpy: the frequency after the sine set.
    ps.parameters += extra
    res = simulate_ssp(str(SSP), stop_time=t_end, step_size=1e-3, parameter_set=ps)
    # fmpy labels the values after a step with the step's start time.
    return res["time"] + 1e-3, res["plant.theta"], res["reference.y1"], res["controller.u_v"]


def libcosim_ssp(mode, test):
    """libcosim's SSP loader: it applies the first ParameterBinding of each
    component (the step's); other experiments set initial values on top."""
    initial = {("controller", "mode"): mode}
    t_end = 20.0
    if test != "step":
        t_end = 40.0
        initial.update({tuple(path.split(".", 1)): value for path, value in experiment_values(test).items()})
    t, (theta, y1, u_v) = libcosim_ssp_run(SSP, t_end, initial, [("plant", "theta"), ("reference", "y1"), ("controller", "u_v")])
    return t, theta, y1, u_v


@pytest.mark.parametrize("runner", [fmpy_ssp, libcosim_ssp], ids=["fmpy-ssp", "libcosim-ssp"])
@pytest.mark.parametrize("mode", [1, 2, 3])
def test_ssp_step(runner, rust, mode):
    T, Y, R, U = runner(mode, "step")
    got = step_metrics(T, Y)
    row = rust[0][MODES[mode]]
    assert_step_agrees(got, row)


@pytest.mark.parametrize("runner", [fmpy_ssp, libcosim_ssp], ids=["fmpy-ssp", "libcosim-ssp"])
@pytest.mark.parametrize("mode,f", SSP_SINE_CASES)
def test_ssp_sine(runner, rust, mode, f):
    T, Y, R, U = runner(mode, f)
    assert_sine_agrees(bode_point(T, Y, R, f), rust[1][(MODES[mode], f)])


def test_ssp_structure_validates_and_lists_the_parameter_sets():
    import zipfile
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(str(SSP), validate=True)  # against the SSP 1.0 schema fmpy ships
    names = sorted(c.name for c in ssd.system.elements)
    assert names == ["controller", "plant", "reference"]
    assert len(ssd.system.connections) == 6  # the controller's loop, theta_ref and its derivative, tau_load
    with zipfile.ZipFile(SSP) as z:
        files = set(z.namelist())
    for s in ("M-CAL", "M-STIFF"):
        assert f"resources/plant.{s}.ssv" in files and f"resources/plant.{s}.step.ssv" in files
        assert f"resources/MuscleArmClosedLoop.plant.{s}.ssv" in files
    variant = read_ssd(str(ROOT / "dist" / "MuscleArmClosedLoop.input.ssp"), validate=True)
    assert sorted(c.name for c in variant.system.connectors) == ["tau_load", "theta_ref", "theta_ref_der"]


def test_ssp_with_the_reference_as_system_input_in_fmpy(rust):
    """The variant for masters that drive system inputs (fmpy's `input`)."""
    import math
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, read_ssv
    from fmpy_master import eq9
    path = ROOT / "dist" / "MuscleArmClosedLoop.input.ssp"
    ps = read_ssv(str(path), resource="resources/MuscleArmClosedLoop.plant.M-CAL.step.ssv")
    ps.parameters += read_ssv(str(path), resource="resources/MuscleArmClosedLoop.variant.pipff.ssv").parameters
    res = simulate_ssp(str(path), stop_time=20.0, step_size=1e-3, parameter_set=ps,
                       input={"theta_ref": lambda t: eq9(t)[0], "theta_ref_der": lambda t: eq9(t)[1]})
    got = step_metrics(res["time"] + 1e-3, res["plant.theta"])
    row = rust[0]["pipff"]
    assert got[0] == pytest.approx(float(row["rise_0_100"]), rel=0.03)
    assert got[3] == pytest.approx(float(row["overshoot"]), rel=0.03)


# ------------------------------------------- an FMU container (fmucontainer)

@pytest.fixture(scope="module")
def container(tmp_path_factory):
    """The three FMUs in one FMU, built by fmu-manipulation-toolbox's
    fmucontainer in sequential mode (the instances step in the listed
    order, as in cosim), parameters exposed as the container's own."""
    import json
    import shutil
    d = tmp_path_factory.mktemp("container")
    fmu = {name: f"{model}.fmu" for name, model in WIRING.components}
    for m in fmu.values():
        shutil.copy(ROOT / "dist" / m, d)
    config = {
        "name": "MuscleArmClosedLoopContainer.fmu", "sequential": True, "step_size": 0.001,
        "auto_link": False, "auto_input": False, "auto_output": False, "auto_parameter": True, "auto_local": False,
        # The .ssp's order, in which a sequential container steps them.
        "fmu": [fmu[name] for name, _ in WIRING.components],
        "link": [[fmu[a], ac, fmu[b], bc] for a, ac, b, bc in WIRING.connections],
        "output": [[fmu["plant"], "theta", "theta"], [fmu["reference"], "y1", "theta_ref"],
                   [fmu["controller"], "u_v", "u_v"]],
    }
    (d / "loop.json").write_text(json.dumps(config))
    r = subprocess.run([str(ROOT / ".venv" / "bin" / "fmucontainer"), "-fmu-directory", str(d), "-container", "loop.json"],
                       cwd=d, capture_output=True, text=True, timeout=300)
    path = d / "MuscleArmClosedLoopContainer.fmu"
    assert r.returncode == 0 and path.exists(), r.stdout + r.stderr
    return path


@pytest.fixture(scope="module")
def container2(tmp_path_factory):
    """Built from the two FMUs alone: the reference enters as container
    inputs, which fmpy drives."""
    import json
    import shutil
    d = tmp_path_factory.mktemp("container2")
    fmu = {name: f"{model}.fmu" for name, model in WIRING.components if name != "reference"}
    for m in fmu.values():
        shutil.copy(ROOT / "dist" / m, d)
    targets = WIRING.signal_targets()
    config = {
        "name": "MuscleArmLoop2.fmu", "sequential": True, "step_size": 0.001,
        "auto_link": False, "auto_input": False, "auto_output": False, "auto_parameter": True, "auto_local": False,
        "fmu": list(fmu.values()),
        "input": [[name, fmu[t.split(".")[0]], t.split(".")[1]]
                  for channel, name in (("y1", "theta_ref"), ("y1_der", "theta_ref_der")) for t in targets[channel]],
        "link": [[fmu[a], ac, fmu[b], bc] for a, ac, b, bc in WIRING.connections if a in fmu and b in fmu],
        "output": [[fmu["plant"], "theta", "theta"], [fmu["controller"], "u_v", "u_v"]],
    }
    (d / "loop.json").write_text(json.dumps(config))
    r = subprocess.run([str(ROOT / ".venv" / "bin" / "fmucontainer"), "-fmu-directory", str(d), "-container", "loop.json"],
                       cwd=d, capture_output=True, text=True, timeout=300)
    path = d / "MuscleArmLoop2.fmu"
    assert r.returncode == 0 and path.exists(), r.stdout + r.stderr
    return path


@pytest.mark.parametrize("mode", [1, 3])
def test_two_fmu_container_driven_by_fmpy_inputs(container2, rust, mode):
    import numpy as np
    from fmpy import simulate_fmu
    from fmpy_master import eq9
    t = np.arange(0.0, 20.0 + 5e-4, 1e-3)
    ref = np.array([eq9(x) for x in t])
    sig = np.array(list(zip(t, ref[:, 0], ref[:, 1])), dtype=[("time", float), ("theta_ref", float), ("theta_ref_der", float)])
    r = simulate_fmu(str(container2), stop_time=20.0, step_size=1e-3, output_interval=1e-3, input=sig,
                     start_values={"musclearmcontroller.mode": mode, "hydraulicmusclearm.theta_start": -15 * DEG},
                     output=["theta", "u_v"])
    got = step_metrics(r["time"], r["theta"])
    row = rust[0][MODES[mode]]
    assert_step_agrees(got, row)


def container_run(path, mode, test):
    from fmpy import simulate_fmu
    # fmucontainer exposes the parameters as <fmu in lower case>.<name>.
    prefix = {name: model.lower() for name, model in WIRING.components}
    start = {f"{prefix[p.split('.')[0]]}.{p.split('.', 1)[1]}": v for p, v in experiment_values(test).items()}
    start["musclearmcontroller.mode"] = mode
    t_end = 20.0 if test == "step" else 40.0
    r = simulate_fmu(str(path), stop_time=t_end, step_size=1e-3, output_interval=1e-3, start_values=start,
                     output=["theta", "theta_ref", "u_v"])
    return r["time"], r["theta"], r["theta_ref"], r["u_v"]


@pytest.mark.parametrize("mode", [1, 2, 3])
def test_container_step(container, rust, mode):
    T, Y, R, U = container_run(container, mode, "step")
    got = step_metrics(T, Y)
    row = rust[0][MODES[mode]]
    assert_step_agrees(got, row)


@pytest.mark.parametrize("f", [0.25, 1.0])
@pytest.mark.parametrize("mode", [1, 2, 3])
def test_container_sine(container, rust, mode, f):
    T, Y, R, U = container_run(container, mode, f)
    assert_sine_agrees(bode_point(T, Y, R, f), rust[1][(MODES[mode], f)])
