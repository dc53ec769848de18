"""The experiments of `cosim hildebrandt` checked from outside: the
stiffness ordering of the mean-pressure choices in all three measures
(fmpy runs of the FMUs for joint 1, the report's CSV for both joints and
every fixed mean), the position loop's settled deflection, the TCP error
bounds, the pressure bounds of mode 1, and the agreement of the Rust
master with an fmpy loop on the tracking metrics and the stiffness."""
import math

import numpy as np
import pytest

import oracle_robot as oracle
import robot_ssp_master as ssp
import unit_csv
from robot_helpers import closed_loop

TAU, T_STEP, EARLY, PULSE = 5.0, 0.5, 0.05, 0.02
P_MIN, P_MAX = 0.3e5, 5e5
K_P = (2 * math.pi * 3.0) ** 2


@pytest.fixture(scope="module")
def stiffness_csv(robot_study):
    out, _, _ = robot_study
    return unit_csv.rows(out / "stiffness.csv")


@pytest.fixture(scope="module")
def tracking_csv(robot_study):
    out, _, _ = robot_study
    return {(r["experiment"], r["variant"]): r for r in unit_csv.rows(out / "tracking.csv")}


def fmpy_stiffness(robot, controller, path, mode, p_mean):
    """Joint 1 at the neutral pose, 5 N m from 0.5 s: (deflection 50 ms after
    a step, peak under a 20 ms pulse, static deflection with the references
    frozen at the step and b_j = 5 N m s/rad, mean over the last 0.5 s)."""
    c = {"mode": mode, "p_mean": p_mean}
    step = lambda t: (TAU if t >= T_STEP - 1e-12 else 0.0, 0.0)
    pulse = lambda t: (TAU if T_STEP - 1e-12 <= t < T_STEP + PULSE - 1e-12 else 0.0, 0.0)
    k0 = int(round(T_STEP / 1e-3))
    t, out = closed_loop(robot, controller, path, T_STEP + EARLY + 1e-3, controller_values=c, tau_ext=step)
    early = out["q1"][-1] - out["q1"][k0]
    t, out = closed_loop(robot, controller, path, T_STEP + 0.4, controller_values=c, tau_ext=pulse)
    peak = (out["q1"] - out["q1"][k0]).max()
    t, out = closed_loop(robot, controller, path, T_STEP + 2.5, plant_values={"b_j": 5.0},
                         controller_values={**c, "freeze_at": T_STEP}, tau_ext=step)
    frozen = np.mean(out["q1"][t >= t[-1] - 0.5] - out["q1"][k0])
    return early, peak, frozen


def test_fmpy_runs_find_maximum_stiffness_stiffest_in_all_three_measures(robot, robot_controller, tcp_path,
                                                                         stiffness_csv):
    # Mode 2 at 4 bar is mode 1's closest rival (mode 1 holds 5 bar at rest).
    m1 = fmpy_stiffness(robot, robot_controller, tcp_path, 1, 3e5)
    m2 = fmpy_stiffness(robot, robot_controller, tcp_path, 2, 4e5)
    print("fmpy, joint 1, deflections early / pulse peak / static [mrad]: mode 1",
          [f"{1e3 * x:.4f}" for x in m1], "mode 2 at 4 bar", [f"{1e3 * x:.4f}" for x in m2])
    for a, b in zip(m1, m2):
        assert 0 < a < b
    # The same runs through the Rust master, to 0.5 %.
    rust = {r["mean pressure"]: r for r in stiffness_csv if r["joint"] == "1"}
    for (run, row) in ((m1, rust["max. stiffness (mode 1)"]), (m2, rust["fixed 4 bar (mode 2)"])):
        for x, key in zip(run, ["early deflection", "pulse peak", "static deflection"]):
            assert abs(1e3 * x - float(row[key])) <= 5e-3 * float(row[key]) + 1e-4, (key, 1e3 * x, row[key])


@pytest.mark.parametrize("joint", ["1", "2"])
def test_the_report_finds_maximum_stiffness_stiffest_in_all_three_measures(stiffness_csv, joint):
    rows = [r for r in stiffness_csv if r["joint"] == joint]
    m1 = next(r for r in rows if r["mean pressure"].startswith("max."))
    fixed = [r for r in rows if r is not m1]
    assert len(fixed) >= 3
    for key in ("K early", "K pulse", "K static"):
        assert all(float(m1[key]) > float(r[key]) for r in fixed), key
        # Mode 2's stiffness rises with its mean pressure in every measure.
        by_p = sorted(fixed, key=lambda r: float(r["p_m at the step"]))
        ks = [float(r[key]) for r in by_p]
        assert ks == sorted(ks), (key, ks)
    # The opened loop's static stiffness is the drive's own and the same on
    # both joints (the same muscles and pulleys): about 323 N m/rad at 5/5 bar.
    assert 250 < float(m1["K static"]) < 400


def test_the_settled_deflection_is_set_by_k_p_whatever_the_mean_pressure(stiffness_csv):
    for joint in ("1", "2"):
        rows = [r for r in stiffness_csv if r["joint"] == joint]
        settled = np.array([float(r["settled deflection"]) for r in rows])
        want = np.array([float(r["M(q)^-1 tau/K_P"]) for r in rows])
        # Within 2 % of M^-1 tau/K_P and of each other (the 20000-count
        # encoder and the torque loop's residual set the rest).
        assert np.all(np.abs(settled - want) <= 0.02 * np.abs(want)), (joint, settled, want)
        assert np.ptp(settled) <= 0.02 * np.abs(settled).mean()
    # Independently: M(0)^-1 tau/K_P of the oracle for joint 1 (the pose hardly moves).
    m = oracle.mass_matrix(oracle.DEFAULTS, np.zeros(2))
    want1 = np.linalg.solve(m, [TAU, 0.0])[0] / K_P
    row = next(r for r in stiffness_csv if r["joint"] == "1")
    assert abs(float(row["settled deflection"]) * 1e-3 - want1) <= 0.02 * want1


# The TCP bounds [mm] with their measured RMS errors (mode 1):
# circle 0.25 Hz 0.84, circle 0.5 Hz 1.54, line 0.53: about 30 % margin.
RMS_BOUND = {"circle_025": 1.1, "circle_05": 2.0, "line": 0.7}


@pytest.mark.parametrize("experiment", sorted(RMS_BOUND))
def test_tcp_rms_error_stays_below_its_bound(tracking_csv, experiment):
    rms = float(tracking_csv[(experiment, "max_stiffness")]["TCP RMS error"])
    print(f"{experiment}: TCP RMS error {rms:.4f} mm (bound {RMS_BOUND[experiment]} mm)")
    assert 0 < rms < RMS_BOUND[experiment]


@pytest.fixture(scope="module")
def fmpy_circle(robot_packages):
    return ssp.fmpy_run(robot_packages, "circle_05", "max_stiffness", 5.0)


def test_mode_1_keeps_every_pressure_reference_in_its_bounds_on_the_circle(fmpy_circle, robot_controller):
    p_min = robot_controller.variables["p_min"].start
    p_max = robot_controller.variables["p_max"].start
    assert (float(p_min), float(p_max)) == (P_MIN, P_MAX)
    p_d = np.column_stack([fmpy_circle[f"controller.p{i}_d"] for i in range(1, 5)])
    print(f"p_d in [{p_d.min() / 1e5:.4f}, {p_d.max() / 1e5:.4f}] bar")
    assert p_d.min() >= P_MIN and p_d.max() <= P_MAX
    # Maximum stiffness puts one muscle of each pair at p_max all along.
    for j in range(2):
        assert np.all(np.abs(p_d[1:, 2 * j:2 * j + 2].max(axis=1) - P_MAX) < 1e-6)


def test_the_rust_master_and_fmpy_agree_on_the_tracking_metrics(fmpy_circle, tracking_csv, robot_packages):
    runs = {("circle_05", 1.0): fmpy_circle, ("line", 0.0): ssp.fmpy_run(robot_packages, "line", "max_stiffness", 3.0)}
    for (experiment, t_from), trace in runs.items():
        rms, peak = ssp.tcp_error(trace, t_from)
        row = tracking_csv[(experiment, "max_stiffness")]
        print(f"{experiment}: fmpy RMS {1e3 * rms:.4f} mm, max {1e3 * peak:.4f} mm; "
              f"cosim {row['TCP RMS error']}, {row['TCP max error']} mm")
        for mine, key in ((rms, "TCP RMS error"), (peak, "TCP max error")):
            assert abs(1e3 * mine - float(row[key])) <= 5e-3 * float(row[key]), (experiment, key)


@pytest.fixture(scope="module")
def modelling_csv(robot_study):
    out, _, _ = robot_study
    return unit_csv.rows(out / "modelling.csv")


def membrane_stiffness():
    """The passive stiffness of a pair from the linear membrane force
    F(z) = f1 z: d(r (F(z_a) - F(z_b)))/dq = 2 r^2 f1 / l_n [N m/rad]."""
    d = oracle.DEFAULTS
    assert d["f2"] == d["f3"] == d["f4"] == 0  # linear, so the stiffness is one number
    return 2 * d["r"] ** 2 * d["f1"] / d["l_n"]


def test_a_matching_force_law_tracks_and_a_mismatched_one_does_not(modelling_csv):
    by = {(r["experiment"], r["variant"]): r for r in modelling_csv}
    experiments = {e for e, _ in by}
    assert experiments == {"joint2", "circle_025", "circle_05", "line"}
    for e in experiments:
        # Both with F = p A: within 10 % of the paper's law in both.
        assert float(by[(e, "both_proportional")]["RMS against the paper's law"]) < 1.1, e
        # Either one alone: at least ten times worse.
        for v in ("plant_proportional", "controller_proportional"):
            assert float(by[(e, v)]["RMS against the paper's law"]) > 10, (e, v)


def test_a_controller_without_the_membrane_settles_where_the_stiffnesses_balance(robot_study):
    # At rest M K_P (q_ref - q) = k_m q: the plant's membrane stiffness k_m,
    # which the controller leaves out, against the position loop.
    out, _, _ = robot_study
    last = unit_csv.rows(out / "joint2_controller_proportional.csv")[-1]
    q = np.array([float(last["q1"]), float(last["q2"])])
    q_ref = np.array([float(last["q1_ref"]), float(last["q2_ref"])])
    m = oracle.mass_matrix(oracle.DEFAULTS, q)
    want = np.linalg.solve(K_P * m + membrane_stiffness() * np.eye(2), K_P * m @ q_ref)
    print(f"controller F = p A: q = {np.degrees(q)} deg, balance {np.degrees(want)} deg of the 10 deg")
    assert np.abs(q - want).max() < math.radians(0.02)
    assert q[1] < 0.4 * q_ref[1]


def test_a_controller_compensating_a_membrane_the_plant_lacks_drives_joint_2_into_its_stop(robot_study):
    # The extra -k_m outweighs joint 2's K_P M22: K_P M - k_m I is indefinite.
    out, _, _ = robot_study
    rows = unit_csv.rows(out / "joint2_plant_proportional.csv")
    m = oracle.mass_matrix(oracle.DEFAULTS, np.zeros(2))
    assert np.linalg.eigvalsh(K_P * (m + m.T) / 2 - membrane_stiffness() * np.eye(2)).min() < 0
    q2 = np.array([float(r["q2"]) for r in rows])
    assert q2.max() > oracle.DEFAULTS["q_max"]
