"""The supply-pressure input `p_supply` and its switch `use_p_supply` on the
three plant FMUs (HydraulicMuscleArm, PneumaticMusclePair with its MPYE valve
and with its two regulators, PneumaticRobotArm), against the independent
oracles of each system's folder (reference_plant.py, oracle_pair.py,
oracle_robot.py), which take the supply as their parameter p_s.

From the docs (meller2018.md "Supply pressure", takosoglu2020.md "Interface",
hildebrandt2005.md "Joints"): with use_p_supply = true the input p_supply is
the supply at every step and at initialization instead of the parameter p_s
(the pair: the MPYE's supply and the regulators' limit clamp(p_cmd, 0, p_s);
the robot: the valves' supply); with it false (the default) the input is
ignored. So:

1. a step of p_supply during a motion that draws on the supply moves the plant
   along the oracle integrated piecewise, p_s switched at the step time
   (angles within 1e-6 rad, pressures within 10 Pa), and the physically right
   way: a drop slows the filling muscle and the motion, a rise speeds them;
2. with use_p_supply = false, p_supply set to anything changes no output by a
   bit;
3. with use_p_supply = true and p_supply equal to p_s, the outputs are those of
   use_p_supply = false bit for bit (and p_s is then not used at all);
4. the direction check can fail: the step moves the angle by far more than the
   tolerance (> 1e-3 rad) against the run without it, with the predicted sign.

The runs are short (2 s, the step at 0.5 s, 1 ms communication steps) and
every FMU run and oracle solution is made once per session.

"rise" starts at a lower supply given through p_supply at initialization (the
pair's p_s may not exceed 5 bar, its default) and rises to the default, so
the start at initialization from p_supply is exercised too."""
import math
import time

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import oracle_pair as op
import oracle_robot as orob
import pair_helpers
import plant_helpers
from packages import packaged
from reference_plant import M_CAL, Arm

H = 1e-3                          # communication step [s]
K_STEP, K_END = 500, 2000         # the supply step at 0.5 s, the end at 2 s
T_GRID = np.arange(K_END + 1) * H
TOL_ANGLE, TOL_P = 1e-6, 10.0     # rad, Pa
MOVED = 1e-3                      # rad: what the step must move an angle by, at least


class Plant:
    """One plant configuration: its FMU, parameter values, held inputs, the
    supplies of the scenarios, the outputs compared with its oracle and the
    direction physics predicts."""

    def __init__(self, key, model, values, inputs, p_default, p_low, angles, pressures, filling, oracle):
        self.key, self.model, self.values, self.inputs = key, model, values, inputs
        self.p_default, self.p_low = p_default, p_low
        self.angles, self.pressures = angles, pressures
        # {angle or pressure: +1 or -1}: the way it goes while the filling muscle
        # fills; a higher supply makes it go further, a lower one less far.
        self.filling = filling
        self.oracle = oracle


# --------------------------------------------------------------------------------------
# The oracles, integrated piecewise: p_s = p_before on [0, 0.5 s], p_after on [0.5 s, 2 s]
# --------------------------------------------------------------------------------------
def meller_oracle(p_before, p_after):
    """theta and p_m (gauge) at every communication point; u_v = 0.2 V held from rest at -10 deg."""
    y = np.array(Arm(dict(M_CAL, p_s=p_before)).start())
    rows = [y.copy()]
    for (a, b, ps) in ((0, K_STEP, p_before), (K_STEP, K_END, p_after)):
        arm = Arm(dict(M_CAL, p_s=ps))
        sol = solve_ivp(arm.rhs, (T_GRID[a], T_GRID[b]), y, method="Radau", rtol=1e-10, atol=arm.atol(),
                        t_eval=T_GRID[a + 1:b + 1], args=(MELLER_U,))
        assert sol.success, sol.message
        rows.extend(sol.y.T)
        y = sol.y[:, -1]
    rows = np.array(rows)
    return {"theta": rows[:, 0], "p_m": rows[:, 2]}


def pair_oracle(base, inputs):
    def oracle(p_before, p_after):
        """phi and p1, p2 (gauge) at every communication point, the inputs held from rest."""
        par = op.copy_params(base, {"p_s": p_before})
        y = op.start_state(par)
        parts = []
        for (a, b, ps) in ((0, K_STEP, p_before), (K_STEP, K_END, p_after)):
            par = op.copy_params(base, {"p_s": ps})
            _, Y = op.simulate(par, [inputs] * (b - a), T_GRID[a:b + 1], y)
            parts.append(Y if a == 0 else Y[1:])
            y = Y[-1]
        Y = np.vstack(parts)
        pa = base["p_atm"]
        return {"phi": Y[:, 0], "p1": Y[:, 2] - pa, "p2": Y[:, 3] - pa}
    return oracle


def robot_oracle(p_before, p_after):
    """q1, q2 and p1..p4 (gauge) at every communication point, the valve commands held from rest."""
    par = orob.make_params(p_s=p_before, **ROBOT_ORACLE)
    y = orob.start_state(par)
    rows = [y.copy()]
    u, tau = np.array(ROBOT_U), np.zeros(2)
    for (a, b, ps) in ((0, K_STEP, p_before), (K_STEP, K_END, p_after)):
        par = orob.make_params(p_s=ps, **ROBOT_ORACLE)
        sol = solve_ivp(orob.rhs, (T_GRID[a], T_GRID[b]), y, method="LSODA", rtol=orob.RTOL, atol=orob.ATOL,
                        t_eval=T_GRID[a + 1:b + 1], args=(u, tau, par))
        assert sol.success, sol.message
        rows.extend(sol.y.T)
        y = sol.y[:, -1]
    out = orob.outputs(par, np.array(rows))
    return {k: out[k] for k in ("q1", "q2", "p1", "p2", "p3", "p4")}


# --------------------------------------------------------------------------------------
# The plants and their motions
# --------------------------------------------------------------------------------------
# Meller: the valve opened a little towards filling (below its flow limit q_sat,
# so that the inflow c_v x_v s(p_s - p_m) depends on the supply); the arm rises
# from -10 deg to about +2 deg in 2 s, well inside its stops.
MELLER_U = 0.2
# Takosoglu, MPYE: 4.8 V opens port 2 (muscle 1) to the supply and port 4 to the
# exhaust: muscle 1 fills, phi grows. Regulators: muscle 1 commanded to 4.5 bar,
# muscle 2 to 2 bar; a 4 bar supply limits muscle 1 to 4 bar.
PAIR_VALVE_U = {"u": 4.8}
PAIR_REG_CMD = {"p1_cmd": 4.5e5, "p2_cmd": 2.0e5}
# Hildebrandt: the vertical plane (gravity); muscle 1 (towards +q1) and muscle 4
# (towards -q2) filled slowly, muscles 2 and 3 centred (only their leakage): q1
# rises to about 5 deg and q2 falls to about -7 deg, inside the 15 deg stops.
ROBOT_U = [0.08, 0.0, 0.0, 0.12]
ROBOT_ORACLE = {"incl": math.pi / 2}

PLANTS = {
    "HydraulicMuscleArm": Plant(
        "HydraulicMuscleArm", "HydraulicMuscleArm", plant_helpers.parameter_set("M-CAL"), {"u_v": MELLER_U},
        7.6e5, 6.0e5, ["theta"], ["p_m"], {"theta": +1, "p_m": +1}, meller_oracle),
    "PneumaticMusclePair-valve": Plant(
        "PneumaticMusclePair-valve", "PneumaticMusclePair", pair_helpers.parameter_set("P-CAL"), PAIR_VALVE_U,
        5.0e5, 4.0e5, ["phi"], ["p1", "p2"], {"phi": +1, "p1": +1}, pair_oracle(op.P_CAL, PAIR_VALVE_U)),
    "PneumaticMusclePair-regulators": Plant(
        "PneumaticMusclePair-regulators", "PneumaticMusclePair", dict(pair_helpers.parameter_set("P-CAL"), valve=2),
        PAIR_REG_CMD, 5.0e5, 4.0e5, ["phi"], ["p1", "p2"], {"phi": +1, "p1": +1},
        pair_oracle(op.copy_params(op.P_CAL, {"valve": 2}), PAIR_REG_CMD)),
    "PneumaticRobotArm": Plant(
        "PneumaticRobotArm", "PneumaticRobotArm", {"incl": math.pi / 2},
        dict(zip(["u1", "u2", "u3", "u4"], ROBOT_U)), 6.0e5, 5.0e5, ["q1", "q2"], ["p1", "p2", "p3", "p4"],
        {"q1": +1, "q2": -1, "p1": +1, "p4": +1}, robot_oracle),
}
# Each scenario: (supply from the start, supply from the step on).
SCENARIOS = {"drop": lambda pl: (pl.p_default, pl.p_low), "rise": lambda pl: (pl.p_low, pl.p_default)}


@pytest.fixture(scope="session")
def packages_of(tmp_path_factory):
    return lambda model: packaged(model, tmp_path_factory)


# --------------------------------------------------------------------------------------
# FMU runs, each made once
# --------------------------------------------------------------------------------------
_runs, _oracles, _times = {}, {}, {}


def fmu_run(pkg, plant, values=(), supply=None):
    """All Real outputs (name -> array) at every communication point. `values`:
    parameters over the plant's (e.g. use_p_supply, p_s); `supply`: None (p_supply
    never touched) or (before, after): p_supply set before initialization to
    `before` and at every step, `after` from the step on."""
    key = (plant.key, tuple(sorted(dict(values).items())), supply)
    if key in _runs:
        return _runs[key]
    started = time.perf_counter()
    vals = dict(plant.values, **dict(values))
    if supply is not None:
        vals["p_supply"] = supply[0]
    fmu = pair_helpers.start(pkg, vals, "plant")   # sets Real, Integer and Boolean values by name
    names = [v.name for v in pkg.md.modelVariables if v.causality == "output" and v.type == "Real"]
    out_vr = [pkg.vr[n] for n in names]
    in_names = list(plant.inputs) + (["p_supply"] if supply is not None else [])
    in_vr = [pkg.vr[n] for n in in_names]
    rows = [fmu.getReal(out_vr)]
    for k in range(K_END):
        held = list(plant.inputs.values())
        if supply is not None:
            held.append(supply[0] if k < K_STEP else supply[1])
        fmu.setReal(in_vr, held)
        fmu.doStep(k * H, H)
        rows.append(fmu.getReal(out_vr))
    fmu.terminate()
    fmu.freeInstance()
    rows = np.array(rows)
    _runs[key] = {n: rows[:, i] for i, n in enumerate(names)}
    _times[("fmu",) + key] = time.perf_counter() - started
    return _runs[key]


def oracle_run(plant, before, after):
    key = (plant.key, before, after)
    if key not in _oracles:
        started = time.perf_counter()
        _oracles[key] = plant.oracle(before, after)
        _times[("oracle",) + key] = time.perf_counter() - started
    return _oracles[key]


def differing(a, b):
    """Names of the outputs whose runs differ in any bit (NaN equal to NaN)."""
    return [n for n in a if a[n].tobytes() != b[n].tobytes()]


# --------------------------------------------------------------------------------------
# 1 and 4: a step of p_supply against the oracle, and the way it moves the plant
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("scenario", sorted(SCENARIOS))
@pytest.mark.parametrize("key", sorted(PLANTS))
def test_a_supply_step_moves_the_plant_as_the_oracle_does(packages_of, key, scenario):
    plant = PLANTS[key]
    pkg = packages_of(plant.model)
    before, after = SCENARIOS[scenario](plant)
    got = fmu_run(pkg, plant, {"use_p_supply": True}, (before, after))
    want = oracle_run(plant, before, after)
    e_angle = max(np.max(np.abs(got[a] - want[a])) for a in plant.angles)
    e_p = max(np.max(np.abs(got[p] - want[p])) for p in plant.pressures)
    # The run without the step: the supply held at its start value.
    calm = fmu_run(pkg, plant, {"use_p_supply": True}, (before, before))
    moved = {n: got[n][-1] - calm[n][-1] for n in plant.filling}
    print(f"\n{key}, supply {before / 1e5:g} -> {after / 1e5:g} bar at {K_STEP * H:g} s: max |angle error| "
          f"{e_angle:.2e} rad, max |p error| {e_p:.2e} Pa; at {K_END * H:g} s against the run without the step: "
          + ", ".join(f"{n} {v:+.3e} {'rad' if n in plant.angles else 'Pa'}" for n, v in moved.items()))
    assert e_angle <= TOL_ANGLE and e_p <= TOL_P
    # Up to the step the two runs are the same run, bit for bit.
    assert not differing({n: v[:K_STEP + 1] for n, v in got.items()},
                             {n: v[:K_STEP + 1] for n, v in calm.items()})
    # The motion draws on the supply: without the step the filling muscle fills
    # and the angles go its way, well beyond the tolerance.
    for n, way in plant.filling.items():
        if n in plant.angles:
            assert way * (calm[n][-1] - calm[n][0]) > math.radians(3), (n, calm[n][-1] - calm[n][0])
    # A drop slows the filling and the motion, a rise speeds them up: every angle
    # and the filling muscle's pressure end short of (drop) or beyond (rise) the
    # run without the step, by far more than the tolerance.
    sign = +1 if after > before else -1
    for n, way in plant.filling.items():
        assert np.sign(moved[n]) == sign * way, (n, moved[n])
        assert abs(moved[n]) > (MOVED if n in plant.angles else 100 * TOL_P), (n, moved[n])


# --------------------------------------------------------------------------------------
# 2: switched off, the input changes nothing
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("key", sorted(PLANTS))
def test_p_supply_is_ignored_while_use_p_supply_is_false(packages_of, key):
    plant = PLANTS[key]
    pkg = packages_of(plant.model)
    untouched = fmu_run(pkg, plant)
    # A very different supply at initialization and a step during the motion.
    for values, supply in (({"use_p_supply": False}, (0.5 * plant.p_low, plant.p_low)),
                           ({}, (plant.p_low, 0.5 * plant.p_low))):
        ignored = fmu_run(pkg, plant, values, supply)
        assert not differing(untouched, ignored), (values, supply)
    # ... while switched on, the same input moves the plant (so the runs above could have differed).
    on = fmu_run(pkg, plant, {"use_p_supply": True}, (plant.p_default, plant.p_low))
    assert differing(untouched, on)


# --------------------------------------------------------------------------------------
# 3: switched on with p_supply = p_s, the run of p_s
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("level", ["default", "low"])
@pytest.mark.parametrize("key", sorted(PLANTS))
def test_p_supply_equal_to_p_s_gives_the_run_of_p_s(packages_of, key, level):
    plant = PLANTS[key]
    pkg = packages_of(plant.model)
    p = plant.p_default if level == "default" else plant.p_low
    off = fmu_run(pkg, plant, {"p_s": p})
    on = fmu_run(pkg, plant, {"use_p_supply": True, "p_s": p}, (p, p))
    assert not differing(off, on)
    # Switched on, p_s is not used: another p_s gives the same run.
    other = plant.p_low if level == "default" else plant.p_default
    assert not differing(off, fmu_run(pkg, plant, {"use_p_supply": True, "p_s": other}, (p, p)))
    # The low supply is a different run from the default one (the check above has teeth).
    if level == "low":
        default = fmu_run(pkg, plant, {"p_s": plant.p_default})
        assert differing(off, default)
        # Switched on and never set, the input keeps its start, the default of p_s
        # (the docs: "its start the default p_s"), whatever p_s is set to.
        assert not differing(default, fmu_run(pkg, plant, {"use_p_supply": True, "p_s": p}))


@pytest.fixture(scope="module", autouse=True)
def print_runtimes():
    """Prints, after the file's tests, what its runs cost (each made once)."""
    yield
    fmu = [v for k, v in _times.items() if k[0] == "fmu"]
    oracle = [v for k, v in _times.items() if k[0] == "oracle"]
    print(f"\nsupply input: {len(fmu)} FMU runs {sum(fmu):.2f} s, {len(oracle)} oracle runs {sum(oracle):.2f} s")
