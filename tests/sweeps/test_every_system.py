"""cosim sweep and cosim fit on every system of the registry: the Takosoglu
pair and the Hildebrandt robot (the Meller arm has its own tests in
test_sweep_cli.py and test_identification_cli.py).

A sweep point's tracking error is checked against an independent path: the
same closed loop run from the packaged .ssp with `cosim run`, its log read
here and the error's RMS and largest magnitude computed with numpy. A fit
must recover a parameter that a recorded run of the .ssp was made with."""
import numpy as np

from sweep_helpers import ROOT, cosim, one_line_error, rows

DIST = ROOT / "dist"


def sweep_table(*args):
    lines = cosim("sweep", *args, "--grid", "--quiet").stdout.strip().splitlines()
    header = [h.split(" [")[0] for h in lines[0].split(",")]
    return [dict(zip(header, line.split(","))) for line in lines[1:]]


def logged_error(tmp_path, system, output, reference, stop):
    """The RMS and the largest magnitude of output - reference in a run of
    `system` (cosim run's arguments: an .ssp or FMUs, and settings);
    `reference` is a logged output, or a function of time."""
    out = tmp_path / "run.csv"
    logs = ["--log", output] + ([] if callable(reference) else ["--log", reference])
    cosim("run", *system, *logs, "--stop", stop, "--out", out)
    r = rows(out)
    column = lambda name: np.array([float(x[next(k for k in x if k.startswith(name + " ["))]) for x in r])
    ref = reference(column("time")) if callable(reference) else column(reference)
    e = column(output) - ref
    return float(np.sqrt(np.mean(e * e))), float(np.max(np.abs(e)))


def test_the_pair_s_sweep_measures_the_true_angle_s_error_as_a_plain_run_does(tmp_path):
    table = sweep_table("--system", "takosoglu2020", "--variants", "pid", "--experiments", "step",
                        "--param", "plant.b_v=0.5,2")
    assert [float(r["plant.b_v"]) for r in table] == [0.5, 2.0]
    # The loop wired here by hand, the master's step as the reference (the
    # .ssp's reference FMU would step after the controller, a step late).
    loop = ["--fmu", f"controller={DIST / 'PneumaticPairController.fmu'}", "--fmu", f"plant={DIST / 'PneumaticMusclePair.fmu'}",
            "--connect", "plant.phi_m=controller.phi", "--connect", "controller.u=plant.u",
            "--jump", f"controller.phi_ref=0,{float(np.radians(10))!r},1", "--param", "controller.mode=3"]
    for r in table:
        # The reference at each sample time (a logged input would show the
        # value it held over the step before).
        step = lambda t: np.where(t >= 1.0, np.radians(10), 0.0)
        rms, worst = logged_error(tmp_path, loop + ["--param", f"plant.b_v={r['plant.b_v']}"], "plant.phi", step, 10)
        assert abs(float(r["pid.step.phi_rms"]) / rms - 1) < 1e-6, (r, rms)
        assert abs(float(r["pid.step.phi_max"]) / worst - 1) < 1e-6, (r, worst)
        assert r["error"] == ""
    # More damping, a slower loop: the RMS error grows.
    assert float(table[1]["pid.step.phi_rms"]) > float(table[0]["pid.step.phi_rms"])


def test_the_robot_s_sweep_measures_the_true_tcp_s_error_as_a_plain_run_does(tmp_path):
    table = sweep_table("--system", "hildebrandt2005", "--variants", "max_stiffness", "--experiments", "line",
                        "--param", "plant.m_p=0.5,2")
    line = ["path.path=2", "path.x_a=-0.4", "path.y_a=0.5", "path.x_b=-0.35", "path.y_b=0.45", "path.t0=0.5",
            "path.duration=1.5", "controller.mode=1", "plant.q1_start=0", "plant.q2_start=0"]
    for r in table:
        for axis in ("x", "y"):
            settings = [a for p in line + [f"plant.m_p={r['plant.m_p']}"] for a in ("--param", p)]
            rms, worst = logged_error(tmp_path, [DIST / "PneumaticRobotArm.ssp", *settings], f"plant.{axis}_tcp", f"path.{axis}_ref", 3)
            assert abs(float(r[f"max_stiffness.line.{axis}_tcp_rms"]) / rms - 1) < 1e-6, (axis, r, rms)
            assert abs(float(r[f"max_stiffness.line.{axis}_tcp_max"]) / worst - 1) < 1e-6, (axis, r, worst)
    # The controller's model holds the default payload: a heavier one than it
    # knows tracks worse.
    assert float(table[1]["max_stiffness.line.y_tcp_rms"]) > float(table[0]["max_stiffness.line.y_tcp_rms"])


def test_a_sweep_names_what_a_system_lacks():
    line = one_line_error("sweep", "--system", "takosoglu2020", "--variants", "nope", "--param", "plant.b_v=1,2", "--grid")
    assert line.startswith("cosim: --variants nope: "), line
    line = one_line_error("sweep", "--system", "hildebrandt2005", "--param", "plant.nope=1,2", "--grid")
    assert "hildebrandt" not in line and "plant has no variable `nope`" in line, line


def test_cosim_fit_recovers_the_pair_s_inertia(tmp_path):
    ssp = DIST / "PneumaticMusclePair.ssp"
    run = tmp_path / "run.csv"
    cosim("run", ssp, "--param", "plant.J=0.08", "--log", "plant.phi", "--stop", 5, "--out", run)
    out = tmp_path / "fit"
    cosim("fit", "--ssp", ssp, "--csv", run, "--param", "plant.J=0.02..0.2@0.05", "--match", "plant.phi", "--out", out)
    fit = rows(out / "fit.csv")[0]
    assert abs(float(fit["value [SI]"]) / 0.08 - 1) < 2e-3, fit


def test_cosim_fit_recovers_the_robot_s_payload(tmp_path):
    ssp = DIST / "PneumaticRobotArm.ssp"
    run = tmp_path / "run.csv"
    cosim("run", ssp, "--param", "plant.m_p=1.2", "--log", "plant.x_tcp", "--log", "plant.y_tcp", "--stop", 3, "--out", run)
    out = tmp_path / "fit"
    # The controller reads the encoders, so the simulated outputs are rough
    # on the scale of small changes of the payload: a coarser difference
    # step, and a tolerance of 1 % (the fit lands about 0.4 % off, outside
    # its own 95 % interval, which does not know the roughness).
    cosim("fit", "--ssp", ssp, "--csv", run, "--param", "plant.m_p=0.1..3@0.5", "--match", "plant.x_tcp", "--match", "plant.y_tcp",
          "--relative-step", 0.05, "--out", out)
    fit = rows(out / "fit.csv")[0]
    assert abs(float(fit["value [SI]"]) / 1.2 - 1) < 1e-2, fit


ROUND_TRIPS = {
    # system: (stop time, parameter to fit from elsewhere, its default, the outputs to match, fit options, tolerance)
    "MuscleArmClosedLoop": (7, "plant.beta_e=10bar..1000bar@150bar", 6e6, ["plant.theta"], [], 2e-3),
    "PneumaticMusclePair": (5, "plant.J=0.02..0.2@0.12", 0.05, ["plant.phi"], [], 2e-3),
    # The robot's loop reads encoders: a coarser difference step and 1 %
    # (see test_cosim_fit_recovers_the_robot_s_payload).
    "PneumaticRobotArm": (3, "plant.b_j=0.1..5@1.5", 0.5, ["plant.x_tcp", "plant.y_tcp"], ["--relative-step", 0.05], 1e-2),
}


def test_cosim_run_logs_everything_when_told_nothing_and_fit_takes_its_csv(tmp_path):
    for system, (stop, param, truth, matched, options, tolerance) in ROUND_TRIPS.items():
        ssp = DIST / f"{system}.ssp"
        run = tmp_path / f"{system}.csv"
        done = cosim("run", ssp, "--stop", stop, "--out", run)
        assert "no --log given: logging every input and output" in done.stderr
        header = run.read_text().splitlines()[0].split(",")
        names = [h.split(" [")[0] for h in header]
        # Every Real input and output of every component, the true states
        # and the controller's command among them.
        assert names[0] == "time" and all(m in names for m in matched)
        command = {"MuscleArmClosedLoop": "controller.u_v", "PneumaticMusclePair": "controller.u", "PneumaticRobotArm": "controller.u1"}
        assert command[system] in names and len(names) == len(set(names)) > 10
        out = tmp_path / f"fit-{system}"
        matches = [a for m in matched for a in ("--match", m)]
        cosim("fit", "--ssp", ssp, "--csv", run, "--param", param, *matches, *options, "--out", out)
        fit = rows(out / "fit.csv")[0]
        assert abs(float(fit["value [SI]"]) / truth - 1) < tolerance, (system, fit)


def test_a_recorded_valve_step_of_cosim_run_is_identified_as_it_is(tmp_path):
    """`cosim takosoglu identify --csv` takes the columns `plant.u` and
    `plant.phi` of a plain run for `u` and `phi`; its gain agrees with the
    final rise of the angle over the step, computed here."""
    run = tmp_path / "step.csv"
    cosim("run", "--fmu", f"plant={DIST / 'PneumaticMusclePair.fmu'}", "--jump", "plant.u=5,4.9,1", "--stop", 10, "--out", run)
    done = cosim("takosoglu", "identify", "--csv", run)
    line = next(l for l in done.stdout.splitlines() if "least squares" in l)
    k = float(line.split(" k ")[1].split()[0])
    r = rows(run)
    phi = np.array([float(x["plant.phi [rad]"]) for x in r])
    gain = np.degrees(phi[-1] - phi[0]) / (4.9 - 5.0)
    assert abs(k / gain - 1) < 0.01, (k, gain)
