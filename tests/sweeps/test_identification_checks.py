"""The identifications check their own assumptions: no-load tests recorded
in a plain fmpy loop (not cosim) give c_v without the bias of the valve's
start-up, because each recorded test's first period is skipped; a record
too short for that is refused in one line; a noisy flow that crosses the
+-40 % levels more than once per edge is warned about; and a fit that ends
on its bound is refused instead of passing as a result."""
import math

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from sweep_helpers import ROOT, cosim, one_line_error, rows

PLANT = ROOT / "dist" / "HydraulicMuscleArm.fmu"
PSI = 6894.757293168361
PRESSURES = [50 * k * PSI for k in range(1, 6)]
F, A, H = 0.25, 10.0, 1e-3  # the paper's command: +-10 V at 1/4 Hz, 1 kHz


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Three periods per pressure from rest, the valve's ports connected
    (load = 1): time, command, flow and supply pressure, as a rig logs them."""
    md = read_model_description(str(PLANT))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    c_v = float(next(v for v in md.modelVariables if v.name == "c_v").start)
    unzipped = extract(str(PLANT), str(tmp_path_factory.mktemp("plant")))
    tests = []
    t_offset = 0.0
    for p_s in PRESSURES:
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="HydraulicMuscleArm", instanceName="rig")
        fmu.instantiate()
        fmu.setInteger([vr["load"]], [1])
        fmu.setReal([vr["p_s"]], [p_s])
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        n = int(round(3 / F / H))
        t = np.arange(n + 1) * H
        u = A * np.sin(2 * math.pi * F * t)
        q = np.empty(n + 1)
        for k in range(n + 1):
            fmu.setReal([vr["u_v"]], [u[k]])
            q[k] = fmu.getReal([vr["q_v"]])[0]
            if k < n:
                fmu.doStep(currentCommunicationPoint=t[k], communicationStepSize=H)
        fmu.terminate()
        fmu.freeInstance()
        tests.append((t + t_offset, u, q * 6e4, np.full(n + 1, p_s / 1e5)))
        t_offset += t[-1] + H
    return tests, c_v


def write(path, tests, keep=None, noise=None):
    lines = ["time [s],u_v [V],q_v [L/min],p_s [bar]"]
    rng = np.random.default_rng(7)
    for t, u, q, p in tests:
        n = len(t) if keep is None else int(keep * len(t))
        q = q + (rng.normal(0.0, noise, len(q)) if noise else 0.0)
        lines += [f"{a:.4f},{b:.6f},{c:.6f},{d:.5f}" for a, b, c, d in zip(t[:n], u[:n], q[:n], p[:n])]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_recorded_c_v_skips_the_start_up_and_finds_the_fmu_s(recorded, tmp_path):
    tests, c_v = recorded
    csv = write(tmp_path / "noload.csv", tests)
    done = cosim("meller", "identify", "cv", "--csv", csv, "--out", tmp_path / "id")
    assert "one period of its command after its first sample" in done.stdout
    assert "warning" not in done.stderr, done.stderr
    found = rows(tmp_path / "id" / "identification.csv")[0]
    ours = float(found["identified [unit]"]) / (6e4 * math.sqrt(1e5))
    print(f"c_v from the recording: {ours:.6e} against the FMU's {c_v:.6e} ({(ours / c_v - 1) * 100:+.3f} %)")
    assert abs(ours / c_v - 1) < 0.002


def test_a_record_too_short_is_refused(recorded, tmp_path):
    tests, _ = recorded
    csv = write(tmp_path / "short.csv", tests, keep=0.5)
    line = one_line_error("meller", "identify", "cv", "--csv", csv, "--out", tmp_path / "id")
    assert line.startswith("cosim: the test at 3.45 bar lasts 1.50 periods of its command (4.000 s each); "
                           "c_v needs at least 2 (the first is skipped as start-up)"), line


def test_a_noisy_flow_is_warned_about(recorded, tmp_path):
    tests, _ = recorded
    csv = write(tmp_path / "noisy.csv", tests, noise=0.02)
    done = cosim("meller", "identify", "cv", "--csv", csv, "--out", tmp_path / "id")
    warnings = [l for l in done.stderr.splitlines() if l.startswith("cosim: warning: c_v: the test at")]
    assert warnings and all("crosses +40 % of q_sat" in w and "may be biased" in w for w in warnings), done.stderr


def test_an_alpha0_the_data_do_not_determine_is_refused(tmp_path):
    """All-zero volumes used to fit 53.7 +- 0.8 deg; volumes of noise alone
    fit near the neutral angle too. Both are refused."""
    flat = tmp_path / "flat.csv"
    flat.write_text("theta [deg],volume [ml]\n-40,0\n-30,0\n-20,0\n")
    line = one_line_error("meller", "identify", "alpha0", "--csv", flat, "--out", tmp_path / "id")
    assert line == "cosim: the delivered volume does not change (0 ml in every row): alpha0 cannot be identified", line
    rng = np.random.default_rng(3)
    noise = tmp_path / "noise.csv"
    noise.write_text("theta [deg],volume [ml]\n" + "".join(f"{a},{rng.normal(0, 0.1):.4f}\n" for a in range(-40, 21, 2)))
    line = one_line_error("meller", "identify", "alpha0", "--csv", noise, "--out", tmp_path / "id")
    assert line.startswith("cosim: Eq. 8 explains only ") and "alpha0 cannot be identified from these pairs" in line, line


def test_a_rig_s_own_geometry_is_given_with_units(tmp_path):
    """alpha0 from the table of a rig unlike the paper's (4 muscles of 5 mm
    radius, 200 mm long, on a 30 mm arm, neutral at -30 deg), made from
    Eq. 8 with alpha0 = 31 deg: --geometry recovers it; the set's geometry
    does not; a wrong name or value is refused in one line."""
    n, r0, l0, R, th0, a0 = 4, 5e-3, 0.2, 0.03, math.radians(-30), math.radians(31)

    def volume(theta):
        l = l0 - R * (math.sin(theta) - math.sin(th0))
        return n * math.pi * r0 ** 2 * (l / math.sin(a0) ** 2 - l ** 3 / (l0 ** 2 * math.tan(a0) ** 2))

    table = tmp_path / "rig.csv"
    table.write_text("theta [deg],volume [ml]\n" + "".join(
        f"{a},{(volume(math.radians(a)) - volume(math.radians(-40))) * 1e6:.6f}\n" for a in range(-40, 21, 2)))
    rig = ["--geometry", "N=4", "--geometry", "r0=5mm", "--geometry", "l0=200mm", "--geometry", "R=30mm",
           "--geometry", "theta0=-30deg"]
    done = cosim("meller", "identify", "alpha0", "--csv", table, *rig, "--out", tmp_path / "id")
    assert "your rig's geometry, SI: N 4, l0 0.2, r0 0.005, R 0.03, theta0 -0.523599" in done.stdout, done.stdout
    assert abs(float(rows(tmp_path / "id" / "identification.csv")[0]["identified [unit]"]) - 31.0) < 1e-3
    other = cosim("meller", "identify", "alpha0", "--csv", table, "--out", tmp_path / "set", check=False)
    if other.returncode == 0:
        assert abs(float(rows(tmp_path / "set" / "identification.csv")[0]["identified [unit]"]) - 31.0) > 1.0
    assert one_line_error("meller", "identify", "alpha0", "--csv", table, "--geometry", "alpha0=30deg") == \
        "cosim: --geometry alpha0=30deg: `alpha0` is not a geometry parameter (one of N, l0, r0, R, theta0)"
    assert one_line_error("meller", "identify", "alpha0", "--csv", table, "--geometry", "theta=-30deg").endswith(
        "did you mean `theta0`?")
    assert one_line_error("meller", "identify", "alpha0", "--csv", table, "--geometry", "r0=-1mm").startswith(
        "cosim: --geometry r0=-1mm: `r0` = -0.001 (SI) must be")
    assert one_line_error("meller", "identify", "cv", "--geometry", "N=4") == \
        "cosim: --geometry describes your rig: give it with `identify alpha0 --csv FILE`"
