"""The plant's load-torque input `tau_load` against the independent
reference (reference_plant.py, where the load enters the torque balance and
the holding pressure): a step of the load moves the arm the physically
right way and along the reference's trajectory, and a load set before
initialization ends is held at rest from the start."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from plant_helpers import parameter_set, start
from reference_plant import M_CAL, Arm

DEG = math.pi / 180


def reference(params, load, t_step, t_end, every):
    """States (theta, omega, p_m, x_v) every `every` s, valve closed (u = 0),
    the load `load` from t_step on; the arm starts at rest without it."""
    arm = Arm(params)
    y = np.array(arm.start())
    out = [y.copy()]
    for (a, b, tau) in ((0.0, t_step, 0.0), (t_step, t_end, load)):
        loaded = Arm(dict(params, tau_load=tau))
        t_eval = np.arange(1, round((b - a) / every) + 1) * every + a
        sol = solve_ivp(loaded.rhs, (a, b), y, method="Radau", rtol=1e-10, atol=[1e-12, 1e-11, 1e-5, 1e-11],
                        t_eval=t_eval, args=(0.0,))
        assert sol.success, sol.message
        out.extend(sol.y.T)
        y = sol.y[:, -1]
    return np.array(out)


def fmu_run(plant, load, t_step, t_end, every, values=None):
    fmu = start(plant, values or parameter_set("M-CAL"))
    vr = plant.vr
    out = [fmu.getReal([vr["theta"], vr["omega"], vr["p_m"]])]
    n, k_every = round(t_end / 1e-3), round(every / 1e-3)
    for k in range(n):
        t = k * 1e-3
        fmu.setReal([vr["u_v"], vr["tau_load"]], [0.0, load if t >= t_step - 1e-12 else 0.0])
        fmu.doStep(t, 1e-3)
        if (k + 1) % k_every == 0:
            out.append(fmu.getReal([vr["theta"], vr["omega"], vr["p_m"]]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


@pytest.mark.parametrize("load", [2.0, -2.0])
def test_a_load_step_moves_the_arm_as_the_reference_does(plant, load):
    ref = reference(M_CAL, load, 1.0, 3.0, 0.01)
    got = fmu_run(plant, load, 1.0, 3.0, 0.01)
    e_theta = np.max(np.abs(got[:, 0] - ref[:, 0]))
    e_p = np.max(np.abs(got[:, 2] - ref[:, 2]))
    print(f"\ntau_load {load:+} N m: max |theta error| {e_theta:.2e} rad, max |p_m error| {e_p:.2e} Pa")
    assert e_theta <= 1e-6 and e_p <= 10.0
    # At rest until the step, then the locked oil column gives way: a
    # lifting load raises the arm and unloads the muscles, a pulling one the
    # opposite. The valve is closed, so the arm settles near where it was.
    before, after = got[100], got[-1]
    assert np.max(np.abs(got[:101, 0] - got[0, 0])) < 1e-9
    assert np.sign(after[0] - before[0]) == np.sign(load) and abs(after[0] - before[0]) > 1e-4
    assert np.sign(after[2] - before[2]) == -np.sign(load)


def test_a_load_set_before_initialization_ends_is_held_at_rest(plant):
    load = -3.0
    values = dict(parameter_set("M-CAL"), tau_load=load)
    got = fmu_run(plant, load, 0.0, 1.0, 0.1, values)
    assert np.max(np.abs(got[:, 0] - got[0, 0])) < 1e-9 and np.max(np.abs(got[:, 1])) < 1e-9
    arm = Arm(dict(M_CAL, tau_load=load))
    held = arm.holding_pressure(M_CAL["theta_start"])
    assert abs(got[0, 2] / held - 1) < 1e-12, (got[0, 2], held)
    assert held > Arm(M_CAL).holding_pressure(M_CAL["theta_start"]), "a pulling load needs more pressure"


def test_a_load_the_muscles_cannot_hold_at_the_start_is_refused_naming_it(new_plant):
    make, pkg = new_plant
    vr = pkg.vr
    for load, words in ((50.0, "lifts the arm harder than gravity"), (-200.0, "is not below p_s")):
        inst = make()
        assert inst.set_real([vr["tau_load"]], [load]) == 0
        assert inst.setup() == 0 and inst.lib.fmi2EnterInitializationMode(inst.c) == 0
        assert inst.lib.fmi2ExitInitializationMode(inst.c) == 3, load
        msg = inst.errors()[0]
        assert f"input `tau_load` = {load:g} N.m" in msg and words in msg, msg
