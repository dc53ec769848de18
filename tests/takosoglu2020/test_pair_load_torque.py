"""The pair's load-torque input `tau_load` against the independent oracle
(oracle_pair.py, where the load enters the arm's torque balance): a step of
the load turns the arm the physically right way and along the oracle's
trajectory, with the valve held at 5 V (P-NOM: the oracle's five states)."""
import math

import numpy as np
import pytest

import oracle_pair as op
from pair_helpers import parameter_set, start

T_STEP, T_END, EVERY = 1.0, 3.0, 0.01


def fmu_run(pair, load):
    fmu = start(pair, parameter_set("P-NOM"))
    vr = pair.vr
    outputs = [vr["phi"], vr["p1"], vr["p2"]]
    out = [fmu.getReal(outputs)]
    for k in range(round(T_END / 1e-3)):
        t = k * 1e-3
        fmu.setReal([vr["u"], vr["tau_load"]], [5.0, load if t >= T_STEP - 1e-12 else 0.0])
        fmu.doStep(t, 1e-3)
        if (k + 1) % round(EVERY / 1e-3) == 0:
            out.append(fmu.getReal(outputs))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


def oracle(load):
    y0 = op.steady_state(op.P_NOM)
    calm = op.run(op.P_NOM, lambda t: 5.0, EVERY, T_STEP, y0)
    loaded = op.run(dict(op.P_NOM, tau_load=load), lambda t: 5.0, EVERY, T_END - T_STEP, calm[-1])
    return np.vstack([calm, loaded[1:]])


@pytest.mark.parametrize("load", [0.5, -0.5])
def test_a_load_step_turns_the_arm_as_the_oracle_does(pair, load):
    ref = oracle(load)
    got = fmu_run(pair, load)
    assert got.shape[0] == ref.shape[0]
    e_phi = np.max(np.abs(got[:, 0] - ref[:, 0]))
    e_p = np.max(np.abs(got[:, 1:3] - (ref[:, 2:4] - op.P_NOM["p_atm"])))
    print(f"\ntau_load {load:+} N m: max |phi error| {e_phi:.2e} rad, max |p error| {e_p:.2e} Pa")
    assert e_phi <= 1e-6 and e_p <= 10.0
    # At rest until the step; then the arm turns with the load, against the
    # muscles' stiffness, and settles (the valve holds its blocked pressures).
    k = round(T_STEP / EVERY)
    assert np.max(np.abs(got[: k + 1, 0] - got[0, 0])) < 1e-9
    turned = got[-1, 0] - got[k, 0]
    assert np.sign(turned) == np.sign(load) and abs(turned) > math.radians(0.05), turned
