"""The plant FMU with the muscles' friction (`hysteresis` = true, a Dahl
element, docs/muscle-hysteresis.md) against the independent reference
(reference_plant.py, extended from that page only): a valve command that
moves the arm back and forth, at 1 ms and at random communication steps of
0.1-10 ms; and a very slow cycle, whose pressure-angle loop must be
2 n F_c(p) wider with the friction than without it (the doc: at constant
pressure the pull's loop is 2 F_c(p) wide, one muscle)."""
import math
import random

import numpy as np
import pytest

from plant_helpers import parameter_set, start
from reference_plant import M_CAL, Arm, reference_run
from steps import random_steps

# Friction parameters of the test: F_h0 and a_h 2.3 times the defaults (1 N,
# 0.15 cm2), the default presliding travel. Six muscles at the holding
# pressure (about 2.1 bar at -10 deg) then give 6 (2 N + 0.35 cm2 * 2.1 bar)
# = 56 N of friction against the muscles' 578 N: about 10 %.
FRICTION = dict(hysteresis=True, F_h0=2.0, a_h=0.35e-4, delta_h=0.5e-3)
HOLD = 0.02      # the valve command is held over 20 ms
T_END = 3.0
SEED = 20240611  # the random communication steps
TOL_THETA = 1e-6  # rad, the plant's accuracy contract
TOL_P = 10.0      # Pa


def command(t):
    """Valve command [V]: two sines, the arm goes up and down several times."""
    return 0.5 * math.sin(2 * math.pi * 0.8 * t) + 0.25 * math.sin(2 * math.pi * 2.1 * t) - 0.05


def held(t, hold=HOLD, u=command):
    return u(math.floor(t / hold + 1e-9) * hold)


_reference = {}


def reference(params_key, u=command, hold=HOLD, t_end=T_END):
    """The reference's states at every hold point (DOP853 at rtol 1e-10;
    test_oracle_solvers_agree_through_the_reversals checks it against Radau)."""
    key = (params_key, u, hold, t_end)
    if key not in _reference:
        params = dict(M_CAL, **FRICTION) if params_key == "on" else dict(M_CAL)
        _reference[key] = reference_run(params, lambda t: held(t, hold, u), hold, t_end, method="DOP853")
    return _reference[key]


def fmu_run(plant, values, steps, u=command, hold=HOLD):
    """Steps of the given sizes with u_v held over every `hold`; returns
    (theta, omega, p_m, F_m) at the start and at every hold point."""
    fmu = start(plant, values)
    vr = plant.vr
    outs = [vr["theta"], vr["omega"], vr["p_m"], vr["F_m"]]
    t, rows = 0.0, [fmu.getReal(outs)]
    for h in steps:
        fmu.setReal([vr["u_v"]], [held(t, hold, u)])
        fmu.doStep(t, h)
        t += h
        if abs(t / hold - round(t / hold)) < 1e-9:
            rows.append(fmu.getReal(outs))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def with_friction():
    return dict(parameter_set("M-CAL"), **FRICTION)


def test_the_reference_without_friction_is_the_old_one_bit_for_bit():
    """hysteresis false, 0 or absent: four states, the same numbers, whatever
    the friction parameters say."""
    u = lambda t: held(t)  # noqa: E731
    old = {k: v for k, v in M_CAL.items() if k not in ("hysteresis", "F_h0", "a_h", "delta_h")}
    base = reference_run(old, u, HOLD, 0.4)
    assert base.shape == (21, 4)
    for variant in (dict(M_CAL), dict(M_CAL, hysteresis=0), dict(M_CAL, **dict(FRICTION, hysteresis=False))):
        assert np.array_equal(reference_run(variant, u, HOLD, 0.4), base)
    on = reference_run(dict(M_CAL, **FRICTION), u, HOLD, 0.4)
    assert on.shape == (21, 5) and on[0, 4] == 0.0  # the friction starts at zero


def test_oracle_solvers_agree_through_the_reversals():
    """The reference's own accuracy with the friction's |v| kink: DOP853 and
    Radau (both rtol 1e-10) over the first second, which holds two reversals."""
    params = dict(M_CAL, **FRICTION)
    a = reference_run(params, lambda t: held(t), HOLD, 1.0, method="DOP853")
    b = reference_run(params, lambda t: held(t), HOLD, 1.0, method="Radau")
    d_theta, d_f = np.max(np.abs(a[:, 0] - b[:, 0])), np.max(np.abs(a[:, 4] - b[:, 4]))
    print(f"\nreference DOP853 vs Radau: {d_theta:.1e} rad, F_h {d_f:.1e} N")
    assert d_theta < 1e-8 and np.sum(np.diff(np.sign(a[1:, 1])) != 0) >= 2


def test_1ms_steps_match_the_reference_with_friction(plant):
    ref = reference("on")
    got = fmu_run(plant, with_friction(), [1e-3] * int(round(T_END / 1e-3)))
    e_theta = np.max(np.abs(got[:, 0] - ref[:, 0]))
    e_p = np.max(np.abs(got[:, 2] - ref[:, 2]))
    # The friction matters: without it the arm takes another path, by far
    # more than the tolerance (the FMU's and the reference's own runs).
    off = fmu_run(plant, parameter_set("M-CAL"), [1e-3] * int(round(T_END / 1e-3)))
    d_on_off = np.max(np.abs(got[:, 0] - off[:, 0]))
    d_ref = np.max(np.abs(ref[:, 0] - reference("off")[:, 0]))
    # the motion reverses several times and the friction crosses over each time
    reversals = int(np.sum(np.diff(np.sign(ref[1:, 1])) != 0))
    arm = Arm(dict(M_CAL, **FRICTION))
    level = np.array([M_CAL["N"] * arm.friction_level(p) for p in ref[:, 2]])
    share = np.max(np.abs(ref[:, 4])) / np.max(got[:, 3])
    print(f"\nM-CAL + friction, 1 ms: max |theta error| = {e_theta:.2e} rad, max |p_m error| = {e_p:.2e} Pa; "
          f"friction on - off: {d_on_off:.2e} rad (reference {d_ref:.2e} rad); {reversals} reversals; "
          f"F_h {ref[:, 4].min():.1f} .. {ref[:, 4].max():.1f} N, {100 * share:.1f} % of the muscles' pull")
    assert e_theta <= TOL_THETA and e_p <= TOL_P
    assert d_on_off > 1e-3 and d_ref > 1e-3
    assert reversals >= 4
    assert np.min(ref[:, 4] / level) < -0.8 and np.max(ref[:, 4] / level) > 0.8
    assert 0.03 < share < 0.15


def test_random_steps_from_0_1_to_10_ms_match_the_reference_with_friction(plant):
    steps = random_steps(random.Random(SEED), HOLD, T_END)
    assert min(steps) >= 1e-4 - 1e-15 and max(steps) <= 1e-2 + 1e-15 and len(steps) > 2 * T_END / HOLD
    ref = reference("on")
    got = fmu_run(plant, with_friction(), steps)
    assert got.shape[0] == ref.shape[0]
    e_theta = np.max(np.abs(got[:, 0] - ref[:, 0]))
    e_p = np.max(np.abs(got[:, 2] - ref[:, 2]))
    d_on_off = np.max(np.abs(ref[:, 0] - reference("off")[:, 0]))
    print(f"\nM-CAL + friction, {len(steps)} random steps of {1e3 * min(steps):.2f}..{1e3 * max(steps):.2f} ms "
          f"(seed {SEED}): max |theta error| = {e_theta:.2e} rad, max |p_m error| = {e_p:.2e} Pa; "
          f"friction on - off {d_on_off:.2e} rad")
    assert e_theta <= TOL_THETA and e_p <= TOL_P
    assert d_on_off > 1e-3


# --------------------------------------------------------------------------
# Quasi-static: one slow cycle of the valve command, the arm up by about
# 18 deg and back (the valve's out-flow gain is lower: the down half is
# commanded harder).
# --------------------------------------------------------------------------
T_CYCLE = 12.0
QS_HOLD = 0.01


def slow_command(t):
    s = math.sin(2 * math.pi * t / T_CYCLE)
    return 0.16 * s if t < T_CYCLE / 2 else 0.26 * s


def loop_gap(theta, force, p_m, grid):
    """Up and down branches (split at the highest angle), interpolated on
    `grid`: (F_m up - F_m down, mean pressure of the two branches)."""
    k = int(np.argmax(theta))
    up, down = slice(0, k + 1), slice(k, None)
    assert np.all(np.diff(theta[up]) >= 0) and np.all(np.diff(theta[down]) <= 0)

    def at(branch, y):
        x, y = theta[branch], y[branch]
        order = np.argsort(x)
        return np.interp(grid, x[order], y[order])

    return at(up, force) - at(down, force), 0.5 * (at(up, p_m) + at(down, p_m))


def test_quasi_static_loop_is_2_n_F_c_wider_with_friction(plant):
    n = int(round(T_CYCLE / 1e-3))
    on = fmu_run(plant, with_friction(), [1e-3] * n, slow_command, QS_HOLD)
    off = fmu_run(plant, parameter_set("M-CAL"), [1e-3] * n, slow_command, QS_HOLD)
    ref = reference("on", slow_command, QS_HOLD, T_CYCLE)
    e_theta = np.max(np.abs(on[:, 0] - ref[:, 0]))
    arm = Arm(dict(M_CAL, **FRICTION))
    ref_force = np.array([max(p, 0.0) * max(arm.geometry(th)[1], 0.0) for th, p in zip(ref[:, 0], ref[:, 2])])
    # The range both branches cover, 6 presliding travels (R cos(theta) dtheta
    # = delta_h is about 0.85 deg) from the start and the turning point: there
    # the friction has crossed over to within e^-6 of its level.
    margin = 6 * FRICTION["delta_h"] / (M_CAL["R"] * math.cos(math.radians(10)))
    lo = max(on[0, 0], on[-1, 0], off[0, 0], off[-1, 0])
    hi = min(on[:, 0].max(), off[:, 0].max())
    grid = np.linspace(lo + margin, hi - margin, 9)
    gap_on, p_on = loop_gap(on[:, 0], on[:, 3], on[:, 2], grid)
    gap_off, _ = loop_gap(off[:, 0], off[:, 3], off[:, 2], grid)
    gap_ref, _ = loop_gap(ref[:, 0], ref_force, ref[:, 2], grid)
    want = np.array([2 * M_CAL["N"] * arm.friction_level(p) for p in p_on])  # 2 n F_c(p)
    # Expected a little below 1: the pressure is not constant along the loop,
    # and the element lags its rising level by delta_h dL/dx (about 1 %).
    ratio = (gap_on - gap_off) / want
    print(f"\nslow cycle {T_CYCLE:g} s, theta {math.degrees(on[:, 0].min()):.1f} .. {math.degrees(on[:, 0].max()):.1f} deg: "
          f"max |theta error| = {e_theta:.2e} rad")
    print(f"loop width in F_m at theta = {math.degrees(grid[0]):.1f} .. {math.degrees(grid[-1]):.1f} deg: "
          f"with friction {gap_on.min():.1f} .. {gap_on.max():.1f} N, without {gap_off.min():.1f} .. {gap_off.max():.1f} N "
          f"(viscous and Coulomb joint friction), the reference {gap_ref.min():.1f} .. {gap_ref.max():.1f} N; "
          f"2 n F_c(p) = {want.min():.1f} .. {want.max():.1f} N; (on - off)/(2 n F_c) = {ratio.min():.4f} .. {ratio.max():.4f}")
    assert e_theta <= TOL_THETA
    assert np.max(np.abs(gap_on - gap_ref)) < 0.05  # N: the FMU's loop is the reference's
    assert np.all(np.abs(ratio - 1) < 0.03)
    assert np.all(gap_off < 0.5 * want)
