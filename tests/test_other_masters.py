"""The closed loop in independent FMI masters gives the Rust master's
metrics within +-0.2 dB, +-2 deg and +-3 % (the Eq. 9 step and sines at
1/4 Hz and 1 Hz, for the three controllers). Masters here: libcosim
(libcosimpy) directly. See the README for what each master does
differently."""
import csv
import subprocess

import pytest

from conftest import ROOT
from fmpy_master import bode_point, max_abs, step_metrics
import libcosim_master

MODES = {1: "pi", 2: "piff", 3: "pipff"}


@pytest.fixture(scope="module")
def rust(tmp_path_factory):
    out = tmp_path_factory.mktemp("rust")
    subprocess.run(["cargo", "build", "--release", "--locked", "-q", "-p", "cosim"], cwd=ROOT, check=True)
    r = subprocess.run([str(ROOT / "target" / "release" / "cosim"), "meller", "--dist", str(ROOT / "dist"),
                        "--out", str(out), "--frequencies", "0.25,1"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    step = {row["controller"]: row for row in csv.DictReader(open(out / "step_metrics.csv"))}
    freq = {(row["controller"], float(row["frequency_Hz"])): row for row in csv.DictReader(open(out / "frequency_response.csv"))}
    return step, freq


@pytest.mark.parametrize("mode", [1, 2, 3])
def test_libcosim_step(reference, controller, plant, rust, mode):
    T, Y, R, U = libcosim_master.closed_loop(reference, controller, plant, mode, "step", 20.0)
    got = step_metrics(T, Y)
    row = rust[0][MODES[mode]]
    want = (float(row["rise_0_100_s"]), float(row["delay_s"]), float(row["settling_5pct_s"]), float(row["overshoot_pct"]))
    for g, w, name in zip(got, want, ("rise", "delay", "settling", "overshoot")):
        assert g == pytest.approx(w, rel=0.03), f"{name}: libcosim {g}, cosim {w}"
    assert max_abs(T, U, 5.0) == pytest.approx(float(row["max_u_V"]), rel=0.03)


@pytest.mark.parametrize("f", [0.25, 1.0])
@pytest.mark.parametrize("mode", [1, 2, 3])
def test_libcosim_sine(reference, controller, plant, rust, mode, f):
    T, Y, R, U = libcosim_master.closed_loop(reference, controller, plant, mode, f, 40.0)
    mag, phase, rms = bode_point(T, Y, R, f)
    row = rust[1][(MODES[mode], f)]
    assert abs(mag - float(row["magnitude_dB"])) <= 0.2
    assert abs(phase - float(row["phase_deg"])) <= 2.0
    assert rms == pytest.approx(float(row["rms_error_deg"]), rel=0.03)
