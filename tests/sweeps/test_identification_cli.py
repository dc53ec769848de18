"""cosim meller identify and cosim fit from the command line: the values
found against the FMU's own parameters (read from its modelDescription.xml
with fmpy), the files and units written, and bad tables refused with one
line that says what is wrong."""
import math

from fmpy import read_model_description

from report_page import check_plot
from sweep_helpers import ROOT, cosim, one_line_error, rows

PLANT = ROOT / "dist" / "HydraulicMuscleArm.fmu"
# L/min/(V sqrt(bar)) per m3/(s V sqrt(Pa)): 6e4 * sqrt(1e5)
CV_DISPLAY = 6e4 * math.sqrt(1e5)


def start(name):
    md = read_model_description(str(PLANT))
    return float(next(v for v in md.modelVariables if v.name == name).start)


def test_identify_recovers_the_fmu_s_alpha0_and_c_v(tmp_path):
    out = tmp_path / "id"
    done = cosim("meller", "identify", "--out", out)
    summary = {r["quantity [1]"]: r for r in rows(out / "identification.csv")}
    alpha0 = float(summary["alpha0"]["identified [unit]"])
    c_v = float(summary["c_v"]["identified [unit]"])
    assert abs(math.radians(alpha0) / start("alpha0") - 1) < 1e-3
    assert abs(c_v / (start("c_v") * CV_DISPLAY) - 1) < 1e-3
    assert "alpha0 = 29.70" in done.stdout and "the paper 29.7 deg" in done.stdout
    # The gains: Eq. 5 against the FMU's c_v at each pressure, independently.
    gains = rows(out / "cv_gains.csv")
    assert [round(float(g["p_s [bar]"]) / 0.0689475729293, 3) for g in gains] == [50, 100, 150, 200, 250]
    for g in gains:
        expected = start("c_v") * math.sqrt(float(g["p_s [bar]"]) * 1e5 / 2) * 6e4
        assert abs(float(g["K_q0 [L/min/V]"]) / expected - 1) < 1e-3
    # The volume data: the model column is Eq. 8 of the FMU's geometry.
    vol = rows(out / "alpha0_volume.csv")
    assert len(vol) > 100 and float(vol[0]["volume [ml]"]) == 0
    n, r0, l0, R, th0 = (start(k) for k in ("N", "r0", "l0", "R", "theta0"))
    a0 = start("alpha0")

    def volume(theta):
        l = l0 - R * (math.sin(theta) - math.sin(th0))
        return n * math.pi * r0 ** 2 * (l / math.sin(a0) ** 2 - l ** 3 / (l0 ** 2 * math.tan(a0) ** 2))

    first = math.radians(float(vol[0]["theta [deg]"]))
    for v in vol[::40]:
        t = math.radians(float(v["theta [deg]"]))
        assert abs(float(v["volume [ml]"]) - (volume(t) - volume(first)) * 1e6) < 1e-6
    for f in ("alpha0.svg", "cv.svg", "report.html", "cv_no_load_flow.csv"):
        assert (out / f).stat().st_size > 1000
    for f in ("alpha0.svg", "cv.svg"):  # shown unscaled: no plot is wider than the page
        check_plot((out / f).read_text(), 1.0, f)


def test_user_tables_are_read_and_bad_ones_refused(tmp_path):
    # A user's flowmeter table, made from Eq. 8 with alpha0 = 31 deg and the FMU's geometry.
    n, r0, l0, R, th0 = (start(k) for k in ("N", "r0", "l0", "R", "theta0"))
    a0 = math.radians(31.0)

    def volume(theta):
        l = l0 - R * (math.sin(theta) - math.sin(th0))
        return n * math.pi * r0 ** 2 * (l / math.sin(a0) ** 2 - l ** 3 / (l0 ** 2 * math.tan(a0) ** 2))

    angles = [-40 + 2 * k for k in range(31)]
    good = tmp_path / "fig6.csv"
    good.write_text("theta [deg],volume [ml]\n" + "".join(
        f"{a},{(volume(math.radians(a)) - volume(math.radians(-40))) * 1e6:.6f}\n" for a in angles))
    out = tmp_path / "id"
    cosim("meller", "identify", "alpha0", "--csv", good, "--out", out)
    found = float(rows(out / "identification.csv")[0]["identified [unit]"])
    assert abs(found - 31.0) < 1e-3
    bad = tmp_path / "bad.csv"
    bad.write_text("theta [deg],volume [ml]\n-40,0\n-42,1\n")
    assert one_line_error("meller", "identify", "alpha0", "--csv", bad, "--out", out) == \
        f"cosim: {bad}: line 3: `theta` must increase from row to row (-42 after -40)"
    bad.write_text("theta [deg],volume [ml]\n-40,0\n-38,NaN\n")
    assert one_line_error("meller", "identify", "alpha0", "--csv", bad, "--out", out) == \
        f"cosim: {bad}: line 3, column `volume`: NaN is not a finite number"
    bad.write_text("time [s],u_v [V],flow [L/min],p_s [bar]\n0,0,0,3.45\n0.001,0.1,0.1,3.45\n")
    assert one_line_error("meller", "identify", "cv", "--csv", bad, "--out", out) == \
        f"cosim: {bad}: no column `q_v` (it has `time`: u_v, flow, p_s)"
    assert one_line_error("meller", "identify", "--csv", good, "--out", out) == \
        "cosim: --csv holds one experiment's data: give `identify alpha0 --csv FILE` or `identify cv --csv FILE`"
    assert one_line_error("meller", "identify", "alpha0", "--csv", tmp_path / "none.csv") == \
        f"cosim: --csv {tmp_path / 'none.csv'}: no such file"


def test_cosim_fit_recovers_a_known_bulk_modulus_of_the_ssp_system(tmp_path):
    ssp = ROOT / "dist" / "MuscleArmClosedLoop.ssp"
    run = tmp_path / "run.csv"
    cosim("run", ssp, "--param", "plant.beta_e=40bar", "--log", "plant.theta", "--stop", "7", "--out", run)
    out = tmp_path / "fit"
    done = cosim("fit", "--ssp", ssp, "--csv", run, "--param", "plant.beta_e=10bar..1000bar@150bar",
                 "--match", "plant.theta", "--out", out)
    fit = rows(out / "fit.csv")[0]
    value, ci = float(fit["value [SI]"]), float(fit["ci95 [SI]"])
    assert abs(value / 4e6 - 1) < 2e-3, done.stdout
    assert ci > 0
    trace = rows(out / "fit_trace.csv")
    assert len(trace) == 7001 and "plant.theta simulated [rad]" in trace[0]
    assert "warning" not in done.stderr, done.stderr
    # The true 40 bar lies outside the range: the fit stops on a bound and says so.
    done = cosim("fit", "--ssp", ssp, "--csv", run, "--param", "plant.beta_e=100bar..1000bar@150bar",
                 "--match", "plant.theta", "--out", tmp_path / "bound")
    assert "cosim: warning: fit: plant.beta_e ended on its bound 10000000 Pa: the record does not determine it inside 10000000..100000000" \
        in done.stderr, done.stderr
    # Bad input: named before any run.
    assert one_line_error("fit", "--ssp", ssp, "--csv", run, "--param", "plant.beta_e=1e9..1e6", "--match", "plant.theta") == \
        "cosim: --param plant.beta_e=1e9..1e6: LOW must be below HIGH"
    assert one_line_error("fit", "--ssp", ssp, "--csv", run, "--param", "plant.beta_e=1e6..1e8", "--match", "plant.omega") == \
        f"cosim: --match plant.omega: {run}: no column `plant.omega` (it has `time`: plant.theta)"
    nan = tmp_path / "nan.csv"
    nan.write_text("time [s],plant.theta [rad]\n0,-0.26\n0.001,nan\n")
    assert one_line_error("fit", "--ssp", ssp, "--csv", nan, "--param", "plant.beta_e=1e6..1e8", "--match", "plant.theta") == \
        f"cosim: {nan}: line 3, column `plant.theta`: nan is not a finite number"


def test_cosim_fit_drives_an_input_from_the_table_and_matches_two_outputs(tmp_path):
    """The plant alone, its valve command from the recorded table: the valve
    coefficient comes back from the angle and the pressure together (outputs
    in rad and Pa, weighted alike)."""
    plant = ROOT / "dist" / "HydraulicMuscleArm.fmu"
    u = tmp_path / "u.csv"
    u.write_text("time,value\n" + "".join(f"{k * 0.05:.2f},{0.3 * math.sin(2 * math.pi * 0.5 * k * 0.05):.6f}\n" for k in range(81)))
    run = tmp_path / "run.csv"
    truth = 1.2 * start("c_v")
    cosim("run", "--fmu", f"plant={plant}", "--param", f"plant.c_v={truth}", "--table", f"plant.u_v={u}",
          "--log", "plant.u_v", "--log", "plant.theta", "--log", "plant.p_m", "--stop", "4", "--out", run)
    out = tmp_path / "fit"
    cosim("fit", "--fmu", f"plant={plant}", "--csv", run, "--param", f"plant.c_v={start('c_v') * 0.5}..{start('c_v') * 2}",
          "--drive", "plant.u_v", "--match", "plant.theta", "--match", "plant.p_m", "--out", out)
    fit = rows(out / "fit.csv")[0]
    assert abs(float(fit["value [SI]"]) / truth - 1) < 2e-3
    assert "plant.p_m simulated [Pa]" in rows(out / "fit_trace.csv")[0]
