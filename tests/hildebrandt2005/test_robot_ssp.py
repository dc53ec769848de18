"""dist/PneumaticRobotArm.ssp, the TCP loop as declared in
systems/hildebrandt2005.toml, runs in masters other than cosim: its wiring
is the declaration's, and fmpy (Gauss-Seidel) and libcosim (Jacobi) both
track the 0.5 Hz circle of 5 cm."""
import numpy as np

import robot_ssp_master as ssp


def test_the_ssp_wires_path_controller_and_plant_in_the_declared_order():
    w = ssp.wiring()
    assert w.name == "PneumaticRobotArm"
    assert w.components == [("controller", "PneumaticRobotController"), ("plant", "PneumaticRobotArm"),
                            ("path", "TcpPath")]
    ends = {(a, b) for a, _, b, _ in w.connections}
    assert ends == {("path", "controller"), ("plant", "controller"), ("controller", "plant")}
    assert len(w.connections) == 16
    v = ssp.values(w, "circle_05", "fixed_mean")
    assert v["path.radius"] == 0.05 and v["path.path"] == 3 and v["controller.mode"] == 2


def test_the_ssp_tracks_the_circle_in_fmpy_and_in_libcosim(robot_packages):
    fm = ssp.fmpy_run(robot_packages, "circle_05", "max_stiffness", 5.0)
    lc = ssp.libcosim_run("circle_05", "max_stiffness", 5.0)
    e_fm, e_lc = ssp.tcp_error(fm, 1.0), ssp.tcp_error(lc, 1.0)
    print(f"TCP RMS / max error: fmpy {1e3 * e_fm[0]:.4f} / {1e3 * e_fm[1]:.4f} mm, "
          f"libcosim {1e3 * e_lc[0]:.4f} / {1e3 * e_lc[1]:.4f} mm")
    for rms, peak in (e_fm, e_lc):
        assert rms < 2e-3 and peak < 3e-3
    # libcosim applies each output one step later (Jacobi): a little worse,
    # within 5 % of the Gauss-Seidel loop.
    assert abs(e_lc[0] - e_fm[0]) <= 0.05 * e_fm[0]
    # Both really go round: 10 cm across in x.
    for tr in (fm, lc):
        late = tr["time"] >= 1.0
        assert np.ptp(tr["plant.x_tcp"][late]) > 0.095


def test_the_joint_space_ssp_moves_joint_2_in_libcosim_as_in_cosim(robot_study):
    """dist/PneumaticRobotJoints.ssp: the ReferenceSignals component drives
    the joint references; libcosim runs its default experiment (joint 2
    over 10 deg) and ends where cosim's run ends."""
    import math
    import libcosim_ssp
    import unit_csv
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from packages import DIST
    from ssp_wiring import Wiring
    log_output_level(CosimLogLevel.ERROR)
    ssp_path = DIST / "PneumaticRobotJoints.ssp"
    w = Wiring(ssp_path)
    assert [c for c, _ in w.components] == ["controller", "plant", "reference"]
    source = {(b, bc): (a, ac) for a, ac, b, bc in w.connections}
    assert source[("controller", "q2_ref")] == ("reference", "y2")
    t, (q1, q2, q2_ref) = libcosim_ssp.run(ssp_path, 6.0, {}, [("plant", "q1"), ("plant", "q2"), ("reference", "y2")])
    out, _, _ = robot_study
    rust = unit_csv.rows(out / "joint2_max_stiffness.csv")
    deg = math.pi / 180
    print(f"libcosim: q2 {q2[-1] / deg:.4f} deg at {t[-1]:.3f} s (reference {q2_ref[-1] / deg:.4f}), "
          f"cosim {float(rust[-1]['q2']) / deg:.4f} deg; max |q1| {np.abs(q1).max() / deg:.4f} deg")
    assert abs(q2_ref[-1] - 10 * deg) < 0.01 * deg
    assert abs(q2[-1] - q2_ref[-1]) < 0.1 * deg and abs(q2[-1] - float(rust[-1]["q2"])) < 0.05 * deg
    assert np.abs(q1).max() < 0.05 * deg  # joint 1 held
