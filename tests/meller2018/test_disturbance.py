"""Table 2's disturbance rejection, measured: the arm holds -10 deg and a
load torque of -2 N m comes on at 5 s (the `disturbance` experiment). The
same closed loop run in a plain fmpy loop (fmpy_master.py), its numbers
computed with numpy, must give what `cosim meller` writes to
disturbance.csv; and the physics must show: the load pulls the arm down,
the feedforward does not see it, and every controller recovers."""
import math

import numpy as np
import pytest

import unit_csv
from fmpy_master import DEG, closed_loop

T0, TAU, LOAD, HOLD, BAND = 5.0, 0.04, -2.0, -10 * DEG, 0.1 * DEG
MODES = {1: "pi", 2: "piff", 3: "pipff"}


def load(t):
    s = max(min((t - T0) / TAU, 50.0), -50.0)
    return LOAD * (1 + math.tanh(s)) / 2


@pytest.fixture(scope="module")
def fmpy_rejection(controller, plant):
    """{mode: (peak deviation [deg], IAE [deg s], recovery [s], deviation at the peak [deg])}."""
    out = {}
    for mode in MODES:
        T, Y, R, U, P = closed_loop(controller, plant, mode, lambda t: (HOLD, 0.0), 20.0, load=load)
        m = T >= T0 - 1e-9
        t, e = T[m], (Y - R)[m]
        iae = float(np.sum(0.5 * (np.abs(e[1:]) + np.abs(e[:-1])) * np.diff(t)))
        outside = np.nonzero(np.abs(e) > BAND)[0]
        recovery = t[outside[-1] + 1] - T0 if len(outside) and outside[-1] + 1 < len(t) else math.nan
        k = int(np.argmax(np.abs(e)))
        out[mode] = (abs(e[k]) / DEG, iae / DEG, recovery, e[k] / DEG)
    return out


def test_cosim_writes_what_a_plain_fmpy_loop_measures(rust_suite, fmpy_rejection):
    _, _, stdout, out = rust_suite
    rows = {row["controller"]: row for row in unit_csv.rows(out / "disturbance.csv")}
    for mode, key in MODES.items():
        peak, iae, recovery, _ = fmpy_rejection[mode]
        row = rows[key]
        assert float(row["peak_deviation"]) == pytest.approx(peak, abs=1e-3), (key, row, peak)
        assert float(row["iae"]) == pytest.approx(iae, rel=1e-3), (key, row, iae)
        assert float(row["recovery"]) == pytest.approx(recovery, abs=1.5e-3), (key, row, recovery)
    assert "Disturbance rejection" in stdout and "verdict:" in stdout


def test_the_load_pulls_the_arm_down_and_every_controller_recovers(fmpy_rejection):
    for mode, (peak, iae, recovery, signed) in fmpy_rejection.items():
        assert signed < 0 and peak > 0.2, (mode, signed)  # about a tenth of the gravity torque
        assert recovery < 10.0, (mode, recovery)
    # The feedforward acts on the reference, which does not move: PI and
    # PI+FF reject the load identically.
    assert fmpy_rejection[1][:3] == pytest.approx(fmpy_rejection[2][:3], rel=1e-9)
