"""The Takosoglu study as `cosim takosoglu` writes it, checked against the
paper's claims and against computations done here: the identification's
T0/T in the rule's range, PID better than P on the ramp, the valve command
inside 0-10 V, the regulators' hold amplitude reported, and the indices
of the PID step recomputed from an fmpy and a libcosim run of
dist/PneumaticMusclePair.ssp."""
import csv
import math

import numpy as np
import pytest

from packages import DIST
from libcosim_ssp import run as libcosim_ssp_run
from ssp_wiring import Wiring, gauss_seidel

SSP = DIST / "PneumaticMusclePair.ssp"
DEG = math.pi / 180


def table(out, name):
    """Rows of one of the study's CSV tables, keyed by the full header."""
    with open(out / name) as f:
        return list(csv.DictReader(f))


def test_p_cal_identification_lies_in_the_rules_range_and_p_nom_outside(study):
    out, _, _ = study
    rows = {(r["set"], r["method"]): r for r in table(out, "identification.csv")}
    tangent = rows[("P-CAL", "tangent")]
    ratio = float(tangent["T0/T [1]"])
    assert 0.15 <= ratio <= 0.6, ratio
    # The model's T0/T follows from its own columns.
    assert ratio == pytest.approx(float(tangent["T0 [s]"]) / float(tangent["T [s]"]), abs=2e-3)
    # The angle falls when the voltage falls below 5 V: the gain is negative.
    assert float(tangent["k [deg/V]"]) < 0
    # The nominal set's muscles answer too fast for the rule.
    assert float(rows[("P-NOM", "tangent")]["T0/T [1]"]) < 0.15


def test_pid_beats_p_on_the_ramp_and_every_command_stays_in_0_to_10_v(study):
    out, _, _ = study
    rows = {(r["controller"], r["test"]): r for r in table(out, "indices.csv")}
    assert float(rows[("PID", "ramp")]["IAE [deg s]"]) < float(rows[("P", "ramp")]["IAE [deg s]"])
    assert float(rows[("PID", "ramp")]["ISE [deg2 s]"]) < float(rows[("P", "ramp")]["ISE [deg2 s]"])
    for key, r in rows.items():
        assert r["hold amplitude [deg]"] not in ("", "n/a"), key
        if key[0] == "2 regulators":
            # They command pressures: the valve's voltage range does not apply.
            assert r["u range [V]"] == r["ISC (u - 5 V) [V2 s]"] == "", key
            continue
        lo, hi = (float(x) for x in r["u range [V]"].split(" - "))
        assert 0.0 <= lo <= hi <= 10.0, (key, lo, hi)
    # A ramp has no settling time.
    assert all(r["t_R (0.5 deg) [s]"] == "" for (_, test), r in rows.items() if test == "ramp")
    # The integrating controllers remove the steady-state error, P keeps one.
    assert abs(float(rows[("PID", "step")]["e_st [deg]"])) < 0.01
    assert abs(float(rows[("P", "step")]["e_st [deg]"])) > 0.5


def test_the_printed_verdict_on_the_regulators_quotes_the_table(study):
    out, stdout, _ = study
    rows = {(r["controller"], r["test"]): r for r in table(out, "indices.csv")}
    true = {(r["controller"], r["test"]): r for r in table(out, "true_indices.csv")}
    reg, pid = rows[("2 regulators", "ramp")], rows[("PID", "ramp")]
    treg, tpid = true[("2 regulators", "ramp")], true[("PID", "ramp")]
    assert f"judged on the true angle, the two pressure regulators give an IAE of {treg['IAE true [deg s]']} deg s " \
           f"against {tpid['IAE true [deg s]']} deg s" in stdout, stdout
    assert f"on the measured angle {reg['IAE [deg s]']} against {pid['IAE [deg s]']} deg s" in stdout
    assert f"hold amplitude of {reg['hold amplitude [deg]']} against {pid['hold amplitude [deg]']} deg" in stdout
    verdict = "holds" if float(treg["IAE true [deg s]"]) < float(tpid["IAE true [deg s]"]) else "does not hold"
    assert f"improve the accuracy {verdict} in the model" in stdout


def test_the_true_overshoot_is_recomputed_from_the_runs(study):
    """The step's overshoot on the true angle phi and on the measured phi_m,
    recomputed from each run's CSV: (peak - 10 deg) / 10 deg after the step."""
    out, _, _ = study
    files = {"P": "p", "PI": "pi", "PID": "pid", "2 regulators": "regulators"}
    rows = table(out, "step_response.csv")
    assert len(rows) == 4
    for r in rows:
        run = table(out, f"p_cal_{files[r['controller']]}_step.csv")
        after = [x for x in run if float(x["time [s]"]) >= 1.0]
        for column, key in (("phi [rad]", "overshoot true [%]"), ("phi_m [rad]", "overshoot [%]")):
            peak = max(float(x[column]) for x in after) / DEG
            # The CSVs keep every 10th sample: the peak may fall between.
            assert float(r[key]) == pytest.approx((peak - 10) / 10 * 100, abs=1.0), (r["controller"], key)
        assert float(r["overshoot true [%]"]) > float(r["overshoot [%]"]), "the arm overshoots more than the sensor shows"


def test_the_true_angle_indices_are_recomputed_from_the_runs(study):
    """The true-angle IAE, ISE and ITSE of every physical run, recomputed in
    numpy from its CSV (phi_ref - phi from the reference's change on),
    against true_indices.csv; and the measured columns against indices.csv."""
    out, _, _ = study
    measured = {(r["controller"], r["test"]): r for r in table(out, "indices.csv")}
    files = {"P": "p", "PI": "pi", "PID": "pid", "2 regulators": "regulators"}
    rows = table(out, "true_indices.csv")
    assert len(rows) == 8
    for r in rows:
        run = table(out, f"p_cal_{files[r['controller']]}_{r['test']}.csv")
        t = np.array([float(x["time [s]"]) for x in run])
        ref, phi = (np.array([float(x[c]) for x in run]) for c in ("phi_ref [rad]", "phi [rad]"))
        t0 = 1.0 if r["test"] == "step" else 0.0
        ours = indices(t, ref, phi, t0)
        for k in ("IAE", "ISE", "ITSE"):
            unit = {"IAE": "deg s", "ISE": "deg2 s", "ITSE": "deg2 s2"}[k]
            # The CSVs keep every 10th sample: the trapezoids differ a little.
            assert float(r[f"{k} true [{unit}]"]) == pytest.approx(ours[f"{k} [{unit}]"], rel=0.02, abs=2e-3), (r, k)
            assert r[f"{k} measured [{unit}]"] == measured[(r["controller"], r["test"])][f"{k} [{unit}]"]


def test_the_regulators_run_at_the_factor_that_ends_their_cycles(study):
    """The regulators are tuned like the valve: the rule's PID of their own
    step, kp_p lowered by 10 % steps while the step or the ramp's hold
    cycles; their runs use the lower factor and hold without a cycle."""
    out, _, _ = study
    tuning = {r["method"]: r for r in table(out, "regulator_tuning.csv")}
    factor = float(tuning["tangent"]["kp_p factor [1]"])
    found = [float(r["kp factor without a cycle [1]"]) for r in table(out, "limit_cycles.csv") if r["controller"] == "2 regulators"]
    assert sorted(r["test"] for r in table(out, "limit_cycles.csv") if r["controller"] == "2 regulators") == ["ramp", "step"]
    assert factor == min(found)
    # A factor is a power of 0.9 (the practitioner's 10 % steps), printed to 3 decimals.
    assert math.log(factor) / math.log(0.9) == pytest.approx(round(math.log(factor) / math.log(0.9)), abs=0.02)
    rows = {(r["controller"], r["test"]): r for r in table(out, "indices.csv")}
    for test in ("step", "ramp"):
        assert float(rows[("2 regulators", test)]["hold amplitude [deg]"]) < 0.05, test
    # The model of their step: a positive gain (p1 above p2 turns the arm the
    # positive way) and T0/T inside the rule's range.
    assert float(tuning["tangent"]["k [deg/bar]"]) > 0
    assert 0.15 <= float(tuning["tangent"]["T0/T [1]"]) <= 0.6


def pid_gains(out):
    row = next(r for r in table(out, "ziegler_nichols.csv")
               if r["set"] == "P-CAL" and r["controller"] == "PID" and r["form"].startswith("paper"))
    return {"kp": float(row["kp [V/deg]"]) / DEG, "Ti": float(row["Ti [s]"]), "Td": float(row["Td [s]"])}


def indices(t, phi_ref, phi_m, t0=1.0):
    """The paper's Table 3 integrals of e = phi_ref - phi_m from t0 on, in deg (trapezoids)."""
    keep = t >= t0 - 1e-9
    t, e = t[keep], (phi_ref[keep] - phi_m[keep]) / DEG
    return {"IAE [deg s]": np.trapezoid(np.abs(e), t), "ISE [deg2 s]": np.trapezoid(e * e, t),
            "ITSE [deg2 s2]": np.trapezoid((t - t0) * e * e, t)}


def fmpy_ssp(gains, t_end):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, read_ssv
    ps = read_ssv(str(SSP), resource="resources/PneumaticMusclePair.plant.P-CAL.step.ssv")
    for f in ("reference.step", "variant.pid"):
        ps.parameters += read_ssv(str(SSP), resource=f"resources/PneumaticMusclePair.{f}.ssv").parameters
    ps.parameters += [Parameter(name=f"controller.{k}", type="Real", value=v) for k, v in gains.items()]
    res = simulate_ssp(str(SSP), stop_time=t_end, step_size=1e-3, parameter_set=ps)
    # fmpy labels the values after a step with the step's start time.
    return res["time"] + 1e-3, res["reference.y1"], res["plant.phi_m"]


def libcosim_ssp(gains, t_end):
    # The bindings are P-CAL's step and the reference's step; the PID on top.
    initial = {("controller", "mode"): 3, **{("controller", k): v for k, v in gains.items()}}
    t, (ref, phi_m) = libcosim_ssp_run(SSP, t_end, initial, [("reference", "y1"), ("plant", "phi_m")])
    return t, ref, phi_m


def fmpy_gauss_seidel(gains, t_end, pair, pair_controller):
    """A plain fmpy master in cosim's order (the .ssp's components, each
    taking its sources' latest outputs), the reference a function of t."""
    wiring = Wiring(SSP)
    values = {}
    for resource in ("plant.P-CAL.step", "variant.pid"):
        values.update(wiring.parameters(f"resources/PneumaticMusclePair.{resource}.ssv"))
    values.update({f"controller.{k}": v for k, v in gains.items()})
    signals = {"y1": lambda t: 10 * DEG if t >= 1.0 - 1e-12 else 0.0, "y1_der": lambda t: 0.0}
    packages = {"PneumaticMusclePair": pair, "PneumaticPairController": pair_controller}
    trace = gauss_seidel(wiring, packages, values, signals, t_end, ["y1", "plant.phi_m"])
    return trace["time"], trace["y1"], trace["plant.phi_m"]


def pid_step_row(out):
    return {(r["controller"], r["test"]): r for r in table(out, "indices.csv")}[("PID", "step")]


def test_fmpy_in_cosims_order_gives_the_rust_indices_within_0_1_percent(study, pair, pair_controller):
    out, _, _ = study
    got = indices(*fmpy_gauss_seidel(pid_gains(out), 10.0, pair, pair_controller))
    want = pid_step_row(out)
    print("\nfmpy: " + ", ".join(f"{k} {v:.5f} (cosim {want[k]})" for k, v in got.items()))
    for k, v in got.items():
        # The CSV's 3 decimals are within 0.02 % of these values.
        assert v == pytest.approx(float(want[k]), rel=1e-3), k


@pytest.mark.parametrize("runner", [fmpy_ssp, libcosim_ssp], ids=["fmpy-ssp", "libcosim-ssp"])
def test_the_ssp_runs_in_fmpy_and_libcosim_close_to_the_rust_indices(study, runner):
    """These masters step the ReferenceSignals FMU as one more component
    and pass the outputs of the previous communication point (libcosim
    steps all at once): the controller sees the reference and the angle a
    step later than in cosim, which costs about 1.3 % of IAE. 3 % bounds it."""
    out, _, _ = study
    t, ref, phi_m = runner(pid_gains(out), 10.0)
    assert ref[0] == 0.0 and ref[-1] == pytest.approx(10 * DEG)
    got = indices(t, ref, phi_m)
    want = pid_step_row(out)
    print(f"\n{runner.__name__}: " + ", ".join(f"{k} {v:.4f} (cosim {want[k]})" for k, v in got.items()))
    for k, v in got.items():
        assert v == pytest.approx(float(want[k]), rel=0.03), k
