"""PneumaticRobotArm with the muscles' friction (`hysteresis` = true, one
Dahl element per joint, docs/muscle-hysteresis.md) against the independent
oracle (oracle_robot.py, extended from that page only), H-SPEC: valve
commands that turn both joints back and forth (inside the stops), at 1 ms
and at random communication steps of 0.1-10 ms; and a very slow cycle of
joint 1's valves, whose torque-angle loop must show the doc's width: at
constant pressure the pull's loop is 2 F_c(p) wide per muscle, so the
muscles' torque r (F1 - F2) at one angle differs by 2 r (F_c(p1) + F_c(p2))
between the way up and the way down. The plant's pressures are gauge, the
oracle's absolute."""
import math
import random

import numpy as np

import oracle_robot as oracle
from robot_helpers import run_plant
from steps import random_steps

# F_h0 and a_h 2 and 2.5 times the defaults (2 N, 0.3 cm2), the default
# presliding travel: at 3-4.5 bar a joint's level is 2 (4 N + 0.75 cm2 *
# 3.5 bar) = 61 N, about 6 % of the pair's F1 + F2 (about 1000 N).
FRICTION = dict(hysteresis=True, F_h0=4.0, a_h=0.75e-4, delta_h=1e-3)
HOLD = 0.02
T_END = 3.0
SEED = 20240613
TOL_Q = 1e-6    # rad, the plant's accuracy contract
TOL_P = 10.0    # Pa


def command(t):
    """Valve commands: each pair filled on one side and vented on the other,
    two sines per joint; both joints turn back and forth within about -3 .. 11 deg."""
    a = 0.2 * math.sin(2 * math.pi * 0.8 * t) + 0.1 * math.sin(2 * math.pi * 2.1 * t)
    b = 0.2 * math.sin(2 * math.pi * 0.6 * t + 1.0) + 0.2 / 3 * math.sin(2 * math.pi * 1.9 * t)
    return np.array([a, -a, b, -b])


def held(u=command, hold=HOLD):
    return lambda t: u(math.floor(t / hold + 1e-9) * hold)


def as_inputs(u):
    def inputs(t):
        x = u(t)
        return {"u1": x[0], "u2": x[1], "u3": x[2], "u4": x[3]}
    return inputs


_oracle = {}


def reference(key, params, u, hold, t_end):
    """(t, outputs) of the oracle (LSODA, rtol 1e-10), once per module."""
    if key not in _oracle:
        t, Y = oracle.run(params, u, hold, t_end)
        _oracle[key] = t, oracle.outputs(params, Y)
    return _oracle[key]


def run_steps(robot, values, inputs, steps, hold):
    """The plant over steps of the given sizes, the inputs set at every
    communication point; the outputs at the start and at every hold point."""
    from robot_helpers import PLANT_OUT, start
    fmu = start(robot, values, "plant")
    vr = robot.vr
    out_vr = [vr[x] for x in PLANT_OUT]
    t, rows = 0.0, [fmu.getReal(out_vr)]
    for h in steps:
        u = inputs(t)
        fmu.setReal([vr[x] for x in u], list(u.values()))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        if abs(t / hold - round(t / hold)) < 1e-9:
            rows.append(fmu.getReal(out_vr))
    fmu.terminate()
    fmu.freeInstance()
    rows = np.array(rows)
    return {name: rows[:, i] for i, name in enumerate(PLANT_OUT)}


def errors(got, want):
    assert len(got["q1"]) == len(want["q1"])
    e_q = max(np.abs(got[q] - want[q]).max() for q in ("q1", "q2"))
    e_p = max(np.abs(got[p] - want[p]).max() for p in ("p1", "p2", "p3", "p4"))
    return e_q, e_p


def test_the_oracle_without_friction_is_the_old_one_bit_for_bit():
    """hysteresis false, 0 or absent: 12 states and the same numbers; on: 14,
    the friction states starting at zero."""
    u = held()
    old = {k: v for k, v in oracle.DEFAULTS.items() if k not in ("hysteresis", "F_h0", "a_h", "delta_h")}
    _, base = oracle.run(old, u, HOLD, 0.4)
    assert base.shape == (21, 12)
    for variant in (oracle.make_params(), oracle.make_params(hysteresis=0),
                    oracle.make_params(**dict(FRICTION, hysteresis=False))):
        assert np.array_equal(oracle.run(variant, u, HOLD, 0.4)[1], base)
    y0 = oracle.start_state(oracle.make_params(**FRICTION))
    assert y0.shape == (14,) and np.all(y0[12:] == 0.0) and np.array_equal(y0[:12], base[0])


def test_oracle_solvers_agree_through_the_reversals():
    """The oracle's own accuracy with the friction's |v| kinks: LSODA at rtol
    1e-10 against DOP853 at 1e-12 over the first second (several reversals)."""
    params = oracle.make_params(**FRICTION)
    _, a = oracle.run(params, held(), HOLD, 1.0)
    _, b = oracle.run(params, held(), HOLD, 1.0, method="DOP853", rtol=1e-12)
    d_q, d_h = np.abs(a[:, :2] - b[:, :2]).max(), np.abs(a[:, 12:] - b[:, 12:]).max()
    print(f"\noracle LSODA 1e-10 vs DOP853 1e-12: {d_q:.1e} rad, H {d_h:.1e} N")
    assert d_q < 1e-8 and np.sum(np.diff(np.sign(a[1:, 2])) != 0) >= 2


def test_1ms_steps_match_the_oracle_with_friction(robot):
    _, want = reference("on", oracle.make_params(**FRICTION), held(), HOLD, T_END)
    _, want_off = reference("off", oracle.make_params(), held(), HOLD, T_END)
    _, got = run_plant(robot, FRICTION, as_inputs(held()), T_END, 1e-3, hold=HOLD)
    _, off = run_plant(robot, {}, as_inputs(held()), T_END, 1e-3, hold=HOLD)
    e_q, e_p = errors(got, want)
    d_on_off = max(np.abs(got[q] - off[q]).max() for q in ("q1", "q2"))
    d_oracle = max(np.abs(want[q] - want_off[q]).max() for q in ("q1", "q2"))
    reversals = [int(np.sum(np.diff(np.sign(want[d][1:])) != 0)) for d in ("dq1", "dq2")]
    r = oracle.DEFAULTS["r"]
    params = oracle.make_params(**FRICTION)
    shares, crossings = [], []
    for j, (a, b) in enumerate((("p1", "p2"), ("p3", "p4")), start=1):
        level = np.array([oracle.friction_level(params, pa, pb) for pa, pb in zip(want[a], want[b])])
        h = want[f"H{j}"]
        crossings.append((np.min(h / level), np.max(h / level)))
        shares.append(np.max(np.abs(h)) / np.max(want[f"F{2 * j - 1}"] + want[f"F{2 * j}"]))
    q_max = max(np.abs(want["q1"]).max(), np.abs(want["q2"]).max())
    print(f"\nH-SPEC + friction, 1 ms: max |q error| = {e_q:.2e} rad, max |p error| = {e_p:.2e} Pa; friction on - off "
          f"{d_on_off:.2e} rad (oracle {d_oracle:.2e} rad); reversals {reversals}; H/level {crossings[0][0]:.3f} .. "
          f"{crossings[0][1]:.3f}, {crossings[1][0]:.3f} .. {crossings[1][1]:.3f}; friction "
          f"{100 * shares[0]:.1f} %, {100 * shares[1]:.1f} % of F_a + F_b; |q| up to {math.degrees(q_max):.2f} deg")
    assert e_q <= TOL_Q and e_p <= TOL_P
    # The muscle forces stay the ideal ones, and tau1, tau2 are r (F_a - F_b) as documented.
    assert max(np.abs(got[f] - want[f]).max() for f in ("F1", "F2", "F3", "F4")) < 1e-3
    assert np.abs(got["tau1"] - r * (got["F1"] - got["F2"])).max() < 1e-9
    assert d_on_off > 1e-3 and d_oracle > 1e-3
    assert min(reversals) >= 4
    assert all(lo < -0.8 and hi > 0.8 for lo, hi in crossings)
    assert all(0.02 < s < 0.15 for s in shares)
    assert q_max < oracle.DEFAULTS["q_max"]  # inside the stops: the friction, not the stops, at the reversals


def test_random_steps_from_0_1_to_10_ms_match_the_oracle_with_friction(robot):
    steps = random_steps(random.Random(SEED), HOLD, T_END)
    assert min(steps) >= 1e-4 - 1e-15 and max(steps) <= 1e-2 + 1e-15 and len(steps) > 2 * T_END / HOLD
    _, want = reference("on", oracle.make_params(**FRICTION), held(), HOLD, T_END)
    _, want_off = reference("off", oracle.make_params(), held(), HOLD, T_END)
    got = run_steps(robot, FRICTION, as_inputs(held()), steps, HOLD)
    e_q, e_p = errors(got, want)
    d_on_off = max(np.abs(want[q] - want_off[q]).max() for q in ("q1", "q2"))
    print(f"\nH-SPEC + friction, {len(steps)} random steps of {1e3 * min(steps):.2f}..{1e3 * max(steps):.2f} ms "
          f"(seed {SEED}): max |q error| = {e_q:.2e} rad, max |p error| = {e_p:.2e} Pa; friction on - off "
          f"{d_on_off:.2e} rad")
    assert e_q <= TOL_Q and e_p <= TOL_P
    assert d_on_off > 1e-3


# --------------------------------------------------------------------------
# Quasi-static: joint 1's valves a slow sine over 1.5 periods (muscle 1
# filled while muscle 2 vents, and back), the overlap of +-0.05 skipped so
# that the flow follows the sine without a dead time; joint 2's valves
# closed. Joint damping 5 N m s/rad as in the docs' stiffness experiment
# (H-SPEC's 0.5 lets the arm ring at 2.7 Hz); the same in both runs and in
# the oracle.
# --------------------------------------------------------------------------
T_CYCLE = 4.0
QS_END = 1.5 * T_CYCLE
QS_HOLD = 0.01
SLOW = dict(b_j=5.0)


def slow_command(t):
    s = math.sin(2 * math.pi * t / T_CYCLE)
    a = math.copysign(oracle.DEFAULTS["u_ov"], s) + 0.05 * s if s != 0.0 else 0.0
    return np.array([a, -a, 0.0, 0.0])


def branches(q):
    """q1 down from its highest value to its lowest, and up from there to
    the next highest: (indices down, indices up, the three turning angles)."""
    top = int(np.argmax(q[: len(q) // 2]))
    bottom = top + int(np.argmin(q[top:]))
    top2 = bottom + int(np.argmax(q[bottom:]))
    down, up = np.arange(top, bottom + 1), np.arange(bottom, top2 + 1)
    assert np.all(np.diff(q[down]) <= 1e-6) and np.all(np.diff(q[up]) >= -1e-6)
    return down, up, (q[top], q[bottom], q[top2])


def torque_gap(run, grid):
    """tau1 on the way up minus on the way down at the angles `grid`, and
    the mean of p1 + p2 on the two branches there."""
    q = run["q1"]
    down, up, _ = branches(q)

    def at(idx, y):
        order = np.argsort(q[idx])
        return np.interp(grid, q[idx][order], y[idx][order])

    p_sum = run["p1"] + run["p2"]
    return at(up, run["tau1"]) - at(down, run["tau1"]), 0.5 * (at(up, p_sum) + at(down, p_sum))


def test_quasi_static_torque_loop_has_the_docs_width(robot):
    inputs = as_inputs(held(slow_command, QS_HOLD))
    params = oracle.make_params(**FRICTION, **SLOW)
    t_ref, want = reference("slow on", params, held(slow_command, QS_HOLD), QS_HOLD, QS_END)
    want["tau1"] = params["r"] * (want["F1"] - want["F2"])
    _, got = run_plant(robot, dict(FRICTION, **SLOW), inputs, QS_END, 1e-3, hold=QS_HOLD)
    _, off = run_plant(robot, SLOW, inputs, QS_END, 1e-3, hold=QS_HOLD)
    e_q, e_p = errors(got, want)
    # The range both loops cover, 6 presliding travels (r dq = delta_h is
    # 0.57 deg) from the turning points: there the friction has crossed over
    # to within e^-6 of its level.
    turns, turns_off = branches(got["q1"])[2], branches(off["q1"])[2]
    margin = 6 * FRICTION["delta_h"] / params["r"]
    grid = np.linspace(max(turns[1], turns_off[1]) + margin, min(turns[2], turns_off[2]) - margin, 7)
    gap_on, p_sum = torque_gap(got, grid)
    gap_off, _ = torque_gap(off, grid)
    gap_oracle, _ = torque_gap(want, grid)
    r = params["r"]
    width = 2 * r * (2 * FRICTION["F_h0"] + FRICTION["a_h"] * p_sum)  # 2 r (F_c(p1) + F_c(p2))
    ratio = (gap_on - gap_off) / width
    print(f"\nslow cycle {T_CYCLE:g} s of joint 1's valves: q1 turns at {', '.join(f'{math.degrees(x):.2f}' for x in turns)} deg; "
          f"max |q error| = {e_q:.2e} rad, max |p error| = {e_p:.2e} Pa")
    print(f"loop width in r (F1 - F2) at q1 = {math.degrees(grid[0]):.2f} .. {math.degrees(grid[-1]):.2f} deg: with friction "
          f"{gap_on.min():.3f} .. {gap_on.max():.3f} N m, without {gap_off.min():.3f} .. {gap_off.max():.3f} N m "
          f"(joint damping), the oracle {gap_oracle.min():.3f} .. {gap_oracle.max():.3f} N m; "
          f"2 r (F_c(p1) + F_c(p2)) = {width.min():.3f} .. {width.max():.3f} N m; (on - off)/width = "
          f"{ratio.min():.4f} .. {ratio.max():.4f}")
    assert e_q <= TOL_Q and e_p <= TOL_P
    assert np.max(np.abs(gap_on - gap_oracle)) < 1e-3
    assert np.all(np.abs(ratio - 1) < 0.03) and np.all(gap_off < 0.3 * width)
