"""The PneumaticMusclePair FMU with the muscles' friction (`hysteresis` =
true, one Dahl element for the pair, docs/muscle-hysteresis.md) against the
independent oracle (oracle_pair.py, extended from that page only), P-NOM:
the valve moving the arm back and forth at 1 ms and at random
communication steps of 0.1-10 ms; and a very slow cycle of the two
pressure regulators (valve = 2), whose loops must show the doc's width:
at constant pressure the pull's loop is 2 F_c(p) wide per muscle, so the
pair's force difference F1 - F2 at one angle differs by 2 (F_c(p1) +
F_c(p2)) between the way up and the way down."""
import math
import random

import numpy as np
import pytest
from scipy.optimize import brentq

import oracle_pair as op
from pair_helpers import parameter_set, start
from steps import random_steps

# F_h0 and a_h 2 and 2.5 times the defaults (2 N, 0.3 cm2), the default
# presliding travel: with both muscles near 3.56 bar (the valve's rest at
# 5 V) the pair's level is 2 (4 N + 0.75 cm2 * 3.56 bar) = 61 N, about 11 %
# of F1 + F2.
FRICTION = dict(hysteresis=True, F_h0=4.0, a_h=0.75e-4, delta_h=1e-3)
HOLD = 0.02
T_END = 3.0
SEED = 20240612
TOL_PHI = 1e-6   # rad, the plant's accuracy contract
TOL_P = 10.0     # Pa


def command(t):
    """Valve voltage: two sines inside the useful band, the arm turns back and forth."""
    return 5.0 + 0.15 * math.sin(2 * math.pi * 0.6 * t) + 0.06 * math.sin(2 * math.pi * 1.9 * t)


def held(u=command, hold=HOLD):
    return lambda t: u(math.floor(t / hold + 1e-9) * hold)


def values(friction=True, **extra):
    """The FMU's parameter values: P-NOM (the shipped .ssv), the friction, extras."""
    return dict(parameter_set("P-NOM"), **(FRICTION if friction else {}), **extra)


def oracle_params(vals):
    return op.params_with(**{k: v for k, v in vals.items() if k in op.P_NOM})


_oracle = {}


def oracle(key, vals, inputs, hold, t_end):
    """(t, record) of the oracle's run_full (LSODA, rtol 1e-10), once per module."""
    if key not in _oracle:
        params = oracle_params(vals)
        t, Y = op.run_full(params, inputs, hold, t_end)
        _oracle[key] = t, Y, op.record(params, Y)
    return _oracle[key]


def fmu_run(pair, vals, inputs, steps, hold, outputs=("phi", "omega", "p1", "p2", "F1", "F2")):
    """Steps of the given sizes, the inputs (a dict or the valve voltage) set
    at every communication point; the outputs at the start and at every hold point."""
    fmu = start(pair, vals)
    vr = [pair.vr[o] for o in outputs]
    t, rows = 0.0, [fmu.getReal(vr)]
    for h in steps:
        x = inputs(t)
        x = x if isinstance(x, dict) else {"u": x}
        fmu.setReal([pair.vr[k] for k in x], list(x.values()))
        fmu.doStep(t, h)
        t += h
        if abs(t / hold - round(t / hold)) < 1e-9:
            rows.append(fmu.getReal(vr))
    fmu.terminate()
    fmu.freeInstance()
    return {o: np.array(c) for o, c in zip(outputs, zip(*rows))}


def errors(got, rec):
    assert len(got["phi"]) == len(rec["phi"])
    e_phi = np.max(np.abs(got["phi"] - rec["phi"]))
    e_p = max(np.max(np.abs(got[p] - rec[p])) for p in ("p1", "p2"))
    return e_phi, e_p


def test_the_oracle_without_friction_is_the_old_one_bit_for_bit():
    """hysteresis false, 0 or absent: 11 states and the same numbers; on: 12,
    the friction state starting at zero; the 5-state model refuses it."""
    u = held()
    old = {k: v for k, v in op.P_NOM.items() if k not in ("hysteresis", "F_h0", "a_h", "delta_h")}
    _, base = op.run_full(old, u, HOLD, 0.4, merge=False)
    assert base.shape == (21, 11)
    for variant in (op.P_NOM, op.params_with(hysteresis=0), op.params_with(**dict(FRICTION, hysteresis=False))):
        assert np.array_equal(op.run_full(variant, u, HOLD, 0.4, merge=False)[1], base)
    on = op.params_with(**FRICTION)
    y0 = op.start_state(on)
    assert y0.shape == (12,) and y0[op.IDX_H] == 0.0 and np.array_equal(y0[:11], op.start_state(op.P_NOM))
    assert op.active_states(on) == [0, 1, 2, 3, 4, op.IDX_H]
    with pytest.raises(ValueError):
        op.run(on, u, HOLD, 0.1)
    with pytest.raises(ValueError):
        op.start_state(op.params_with(**dict(FRICTION, delta_h=0.0)))


def test_oracle_solvers_agree_through_the_reversals():
    """The oracle's own accuracy with the friction's |v| kink: LSODA and
    DOP853 (rtol 1e-10) over the first 1.4 s, which hold two reversals."""
    params = op.params_with(**FRICTION)
    _, a = op.run_full(params, held(), HOLD, 1.4, method="LSODA")
    _, b = op.run_full(params, held(), HOLD, 1.4, method="DOP853")
    d_phi, d_h = np.max(np.abs(a[:, 0] - b[:, 0])), np.max(np.abs(a[:, op.IDX_H] - b[:, op.IDX_H]))
    print(f"\noracle LSODA vs DOP853: {d_phi:.1e} rad, H {d_h:.1e} N")
    assert d_phi < 1e-8 and np.sum(np.diff(np.sign(a[1:, 1])) != 0) >= 2


def test_1ms_steps_match_the_oracle_with_friction(pair):
    _, Y, rec = oracle("valve on", values(), held(), HOLD, T_END)
    _, _, rec_off = oracle("valve off", values(False), held(), HOLD, T_END)
    got = fmu_run(pair, values(), held(), [1e-3] * int(round(T_END / 1e-3)), HOLD)
    off = fmu_run(pair, values(False), held(), [1e-3] * int(round(T_END / 1e-3)), HOLD)
    e_phi, e_p = errors(got, rec)
    d_on_off = np.max(np.abs(got["phi"] - off["phi"]))
    d_oracle = np.max(np.abs(rec["phi"] - rec_off["phi"]))
    reversals = int(np.sum(np.diff(np.sign(rec["omega"][1:])) != 0))
    level = np.array([op.friction_level(op.P_NOM, y[2], y[3]) for y in Y])
    share = np.max(np.abs(rec["H"])) / np.max(rec["F1"] + rec["F2"])
    print(f"\nP-NOM + friction, 1 ms: max |phi error| = {e_phi:.2e} rad, max |p error| = {e_p:.2e} Pa; "
          f"friction on - off {d_on_off:.2e} rad (oracle {d_oracle:.2e} rad); {reversals} reversals; "
          f"H {rec['H'].min():.1f} .. {rec['H'].max():.1f} N, {100 * share:.1f} % of F1 + F2; "
          f"phi {math.degrees(rec['phi'].min()):.2f} .. {math.degrees(rec['phi'].max()):.2f} deg")
    assert e_phi <= TOL_PHI and e_p <= TOL_P
    # F1, F2 stay the ideal muscle forces (the friction is the pair's, r_a cos(phi) H)
    assert max(np.max(np.abs(got[f] - rec[f])) for f in ("F1", "F2")) < 1e-3
    assert d_on_off > 1e-3 and d_oracle > 1e-3
    assert reversals >= 4
    assert np.min(rec["H"] / level) < -0.8 and np.max(rec["H"] / level) > 0.8
    assert 0.03 < share < 0.15


def test_random_steps_from_0_1_to_10_ms_match_the_oracle_with_friction(pair):
    steps = random_steps(random.Random(SEED), HOLD, T_END)
    assert min(steps) >= 1e-4 - 1e-15 and max(steps) <= 1e-2 + 1e-15 and len(steps) > 2 * T_END / HOLD
    _, _, rec = oracle("valve on", values(), held(), HOLD, T_END)
    _, _, rec_off = oracle("valve off", values(False), held(), HOLD, T_END)
    got = fmu_run(pair, values(), held(), steps, HOLD)
    e_phi, e_p = errors(got, rec)
    d_on_off = np.max(np.abs(rec["phi"] - rec_off["phi"]))
    print(f"\nP-NOM + friction, {len(steps)} random steps of {1e3 * min(steps):.2f}..{1e3 * max(steps):.2f} ms "
          f"(seed {SEED}): max |phi error| = {e_phi:.2e} rad, max |p error| = {e_p:.2e} Pa; friction on - off "
          f"{d_on_off:.2e} rad")
    assert e_phi <= TOL_PHI and e_p <= TOL_P
    assert d_on_off > 1e-3


# --------------------------------------------------------------------------
# Quasi-static: the two regulators (valve = 2) around 2.5 bar, the pressure
# difference a slow sine of +-3 bar over 1.25 periods: up (from rest, no
# friction stored), down over the whole range, up over the whole range.
# --------------------------------------------------------------------------
T_CYCLE = 6.0
QS_END = 1.25 * T_CYCLE
QS_HOLD = 0.01
P_MEAN, DP = 2.5e5, 3e5


def delta(t):
    return DP * math.sin(2 * math.pi * t / T_CYCLE)


def regulators(t):
    d = delta(math.floor(t / QS_HOLD + 1e-9) * QS_HOLD)
    return {"p1_cmd": P_MEAN + d / 2, "p2_cmd": P_MEAN - d / 2}


def command_branches(n):
    """Index ranges of the command going down (T/4 .. 3T/4) and up after it (3T/4 .. 5T/4)."""
    i1, i3 = round(T_CYCLE / 4 / QS_HOLD), round(3 * T_CYCLE / 4 / QS_HOLD)
    return np.arange(i1, i3 + 1), np.arange(i3, n)


def angle_branches(phi):
    """Index ranges of the angle going down (from its highest to its lowest value) and up after it."""
    top = int(np.argmax(phi[: round(0.75 * T_CYCLE / QS_HOLD)]))
    bottom = top + int(np.argmin(phi[top:]))
    return np.arange(top, bottom + 1), np.arange(bottom, len(phi))


def on_branch(x, y, idx, grid):
    order = np.argsort(x[idx])
    return np.interp(grid, x[idx][order], y[idx][order])


def static_angle(params, d, force_difference):
    """The angle at which F1 - F2 = force_difference with the regulators at rest at the commands."""
    pa = params["p_atm"]
    p1, p2 = pa + P_MEAN + d / 2, pa + P_MEAN - d / 2

    def g(phi):
        l1, l2 = op.lengths(params, phi)
        return op.force(params, l1, p1) - op.force(params, l2, p2) - force_difference

    return brentq(g, -0.6, 0.6, xtol=1e-14), op.friction_level(params, p1, p2)


def test_quasi_static_regulator_loop_has_the_docs_width(pair):
    n = int(round(QS_END / 1e-3))
    vals_on, vals_off = values(valve=2), values(False, valve=2)
    got = fmu_run(pair, vals_on, regulators, [1e-3] * n, QS_HOLD)
    off = fmu_run(pair, vals_off, regulators, [1e-3] * n, QS_HOLD)
    _, _, rec = oracle("regulators on", vals_on, regulators, QS_HOLD, QS_END)
    e_phi, e_p = errors(got, rec)
    for run in (got, off):  # each branch monotonic, up to the presliding's small ringing at a reversal
        down, up = angle_branches(run["phi"])
        assert np.all(np.diff(run["phi"][down]) <= 1e-4) and np.all(np.diff(run["phi"][up]) >= -1e-4)

    # (1) The force loop at one angle: (F1 - F2) on the way up minus on the
    # way down, over the middle 60 % of the swing (more than 7 presliding
    # travels from the turning points).
    def force_gap(run):
        phi, f = run["phi"], run["F1"] - run["F2"]
        down, up = angle_branches(phi)
        span = min(phi[down].max(), phi[up].max(), -phi[down].min(), -phi[up].min())
        grid = np.linspace(-0.6 * span, 0.6 * span, 7)
        p_sum = 0.5 * (on_branch(phi, run["p1"] + run["p2"], up, grid) + on_branch(phi, run["p1"] + run["p2"], down, grid))
        return on_branch(phi, f, up, grid) - on_branch(phi, f, down, grid), p_sum, grid

    gap_on, p_sum, grid = force_gap(got)
    gap_off, _, _ = force_gap(off)
    gap_oracle, _, _ = force_gap(rec)
    params = oracle_params(vals_on)
    # 2 (F_c(p1) + F_c(p2)): the pressures enter only through their sum here
    want = 2 * (2 * FRICTION["F_h0"] + FRICTION["a_h"] * p_sum)
    ratio = (gap_on - gap_off) / want

    # (2) The angle loop at one command: the way down minus the way up at the
    # same pressure difference, against the static balances F1 - F2 = -+ level.
    # Only the middle +-30 % of the command: after each reversal the arm
    # sticks (presliding) until F1 - F2 has changed by 2 levels, which takes
    # about half of the command's swing.
    d_of_t = np.array([delta(k * QS_HOLD) for k in range(len(got["phi"]))])
    d_grid = np.linspace(-0.3 * DP, 0.3 * DP, 5)
    down, up = command_branches(len(d_of_t))
    angle_gap = {name: on_branch(d_of_t, r["phi"], down, d_grid) - on_branch(d_of_t, r["phi"], up, d_grid)
                 for name, r in (("on", got), ("off", off), ("oracle", rec))}
    static = []
    for d in d_grid:
        lv = static_angle(params, d, 0.0)[1]
        static.append(static_angle(params, d, -lv)[0] - static_angle(params, d, lv)[0])
    static = np.array(static)
    angle_ratio = (angle_gap["on"] - angle_gap["off"]) / static

    print(f"\nregulators, slow cycle {T_CYCLE:g} s, +-{DP / 1e5:g} bar: phi {math.degrees(got['phi'].min()):.2f} .. "
          f"{math.degrees(got['phi'].max()):.2f} deg (without friction +-{math.degrees(np.max(np.abs(off['phi']))):.2f}); "
          f"max |phi error| = {e_phi:.2e} rad, max |p error| = {e_p:.2e} Pa")
    print(f"loop width in F1 - F2 at phi = {math.degrees(grid[0]):.1f} .. {math.degrees(grid[-1]):.1f} deg: with friction "
          f"{gap_on.min():.2f} .. {gap_on.max():.2f} N, without {gap_off.min():.2f} .. {gap_off.max():.2f} N, the oracle "
          f"{gap_oracle.min():.2f} .. {gap_oracle.max():.2f} N; 2 (F_c(p1) + F_c(p2)) = {want.min():.2f} .. {want.max():.2f} N; "
          f"(on - off)/width = {ratio.min():.4f} .. {ratio.max():.4f}")
    print(f"loop width in phi at p1 - p2 = {d_grid[0] / 1e5:.1f} .. {d_grid[-1] / 1e5:.1f} bar: with friction "
          f"{math.degrees(angle_gap['on'].min()):.3f} .. {math.degrees(angle_gap['on'].max()):.3f} deg, without "
          f"{math.degrees(angle_gap['off'].min()):.3f} .. {math.degrees(angle_gap['off'].max()):.3f} deg, the oracle "
          f"{math.degrees(angle_gap['oracle'].min()):.3f} .. {math.degrees(angle_gap['oracle'].max()):.3f} deg; static balance "
          f"{math.degrees(static.min()):.3f} .. {math.degrees(static.max()):.3f} deg; (on - off)/static = "
          f"{angle_ratio.min():.4f} .. {angle_ratio.max():.4f}")
    assert e_phi <= TOL_PHI and e_p <= TOL_P
    assert np.max(np.abs(gap_on - gap_oracle)) < 0.01
    assert np.max(np.abs(angle_gap["on"] - angle_gap["oracle"])) < 1e-5
    assert np.all(np.abs(ratio - 1) < 0.03) and np.all(gap_off < 0.1 * want)
    assert np.all(np.abs(angle_ratio - 1) < 0.05) and np.all(angle_gap["off"] < 0.3 * static)
