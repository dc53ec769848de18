"""cosim sweep on the Meller system: the same bytes on 1 and 2 threads and
in chunks, an interrupted sweep resumed without redoing its finished
points, every bad argument refused with one clear line before any work."""
import math
import os
import signal
import subprocess
import time

from sweep_helpers import COSIM, ROOT, SMALL, cosim, one_line_error


def test_one_and_two_threads_and_chunks_give_the_same_bytes():
    one = cosim("sweep", *SMALL, "--runs", 12, "--seed", 5, "--threads", 1, "--quiet").stdout
    two = cosim("sweep", *SMALL, "--runs", 12, "--seed", 5, "--threads", 2, "--quiet").stdout
    assert one == two
    lines = one.splitlines()
    assert lines[0] == ("point [1],plant.m_load [kg],plant.beta_e [Pa],pi.rise [s],pi.settling [s],pi.overshoot [%],error [1]")
    assert [int(l.split(",")[0]) for l in lines[1:]] == list(range(12))
    # Chunks of the same design hold the same rows.
    a = cosim("sweep", *SMALL, "--runs", 12, "--seed", 5, "--points", "0..5", "--quiet").stdout.splitlines()
    b = cosim("sweep", *SMALL, "--runs", 12, "--seed", 5, "--points", "5..12", "--quiet").stdout.splitlines()
    assert a[0] == b[0] == lines[0]
    assert a[1:] + b[1:] == lines[1:]
    # The values follow their distributions' ranges; the metrics are the step's.
    for l in lines[1:]:
        c = l.split(",")
        assert 0 <= float(c[1]) < 9.07 and float(c[2]) > 0
        assert 0.3 < float(c[3]) < 3 and c[-1] == ""
    assert cosim("sweep", *SMALL, "--runs", 12, "--count").stdout.strip() == "12"


def test_an_interrupted_sweep_resumes_where_it_stopped(tmp_path):
    reference = cosim("sweep", *SMALL, "--runs", 40, "--seed", 2, "--quiet").stdout
    out = tmp_path / "sweep.csv"
    partial = tmp_path / "sweep.csv.partial"
    args = [str(COSIM), "sweep", *SMALL, "--runs", "40", "--seed", "2", "--threads", "1", "--out", str(out)]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if partial.exists() and partial.read_text().count("\n") >= 6:
            break
        time.sleep(0.005)
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    assert not out.exists(), "killed before it finished"
    done_before = partial.read_text().count("\n") - 1
    assert 5 <= done_before < 40
    resumed = cosim("sweep", *SMALL, "--runs", 40, "--seed", 2, "--threads", 2, "--out", out)
    assert f"resuming: {done_before} of 40 points already done in the interrupted" in resumed.stderr
    assert f"[{40 - done_before}/{40 - done_before}]" in resumed.stderr, "only the missing points ran"
    assert f"sweep: {40 - done_before} points computed, {done_before} taken from the journal (resumed) in" in resumed.stderr
    assert out.read_text() == reference
    assert not partial.exists()
    again = cosim("sweep", *SMALL, "--runs", 40, "--seed", 2, "--threads", 2, "--out", out)
    assert "resuming: 40 of 40 points already done in the finished" in again.stderr
    assert "sweep: 0 points computed, 40 taken from the journal (resumed) in" in again.stderr
    assert out.read_text() == reference
    # Another sweep does not mix into a journal that is not its own.
    partial.write_text(reference.splitlines()[0] + "\n")
    (tmp_path / "sweep.csv.sweep").write_text("something else\n")
    bad = cosim("sweep", *SMALL, "--runs", 41, "--out", out, check=False)
    assert bad.returncode != 0 and "interrupted sweep with other arguments" in bad.stderr


def test_a_journal_is_refused_after_the_fmus_change_unless_forced(tmp_path):
    """The table's sidecar records each FMU's sha256: resuming with rebuilt
    FMUs (here the plant FMU with one more file in its archive) would mix
    two builds' rows, so it is refused, and --force overrides it."""
    import shutil
    import zipfile
    dist = tmp_path / "dist"
    shutil.copytree(ROOT / "dist", dist)
    out = tmp_path / "sweep.csv"
    args = [*SMALL, "--runs", 6, "--seed", 4, "--threads", 2, "--out", out]
    fresh = cosim("sweep", *args, "--dist", dist)
    assert "sweep: 6 points computed in" in fresh.stderr and "resumed" not in fresh.stderr
    sidecar = (tmp_path / "sweep.csv.sweep").read_text()
    assert "fmus:\nMuscleArmController.fmu " in sidecar and "\nHydraulicMuscleArm.fmu " in sidecar, sidecar
    with zipfile.ZipFile(dist / "HydraulicMuscleArm.fmu", "a") as z:
        z.writestr("documentation/rebuilt.txt", "another build")
    refused = cosim("sweep", *args, "--dist", dist, check=False)
    last = refused.stderr.strip().splitlines()[-1]
    assert refused.returncode != 0 and "other FMUs than these (HydraulicMuscleArm.fmu " in last and " recorded, " in last, refused.stderr
    assert "MuscleArmController" not in last and "--force" in last, last
    forced = cosim("sweep", *args, "--dist", dist, "--force")
    assert "sweep: 0 points computed, 6 taken from the journal (resumed)" in forced.stderr


def error_of(*args):
    return one_line_error("sweep", *args)


def test_bad_arguments_are_refused_with_one_line():
    base = ["--system", "meller2018", "--controllers", "pi", "--experiments", "step"]
    assert error_of(*base, "--param", "plant.m_load=uniform:0..9") == \
        "cosim: say which points: --runs N (Monte Carlo) or --grid (levels)"
    assert error_of(*base, "--param", "plant.nope=uniform:0..9", "--runs", "3") == \
        "cosim: --param plant.nope=uniform:0..9: `plant.nope`: plant has no variable `nope`"
    assert error_of(*base, "--param", "plant.theta=1,2", "--grid") == \
        "cosim: --param plant.theta=1,2: `plant.theta` is a continuous output, not a parameter"
    assert error_of(*base, "--param", "plant.m_load=uniform:9..0", "--runs", "3") == \
        "cosim: --param plant.m_load=uniform:9..0: `uniform:9..0`: a uniform distribution needs LOW < HIGH, both finite"
    assert error_of(*base, "--param", "plant.m_load=uniform:0..9", "--grid") == \
        "cosim: plant.m_load: a grid needs levels (A,B,C or LOW..HIGH:N), not a uniform 0..9"
    assert error_of(*base, "--param", "plant.m_load=uniform:0..9", "--runs", "3", "--points", "2..9") == \
        "cosim: --points `2..9`: need FIRST < END <= 3, the number of points"
    assert error_of(*base, "--param", "plant.p_s=uniform:6psx..8bar", "--runs", "3").startswith("cosim: --param plant.p_s=uniform:6psx..8bar: ")
    assert error_of("--system", "meller2018", "--controllers", "pid", "--param", "plant.m_load=1,2", "--grid").startswith(
        "cosim: --controllers pid: ")
    assert error_of(*base[:2], "--experiments", "ramp", "--param", "plant.m_load=1,2", "--grid").startswith(
        "cosim: --experiments ramp: no such experiment")


def test_a_grid_in_display_units_reproduces_the_suite_and_names_refused_points(tmp_path):
    out = cosim("sweep", "--system", "meller2018", "--controllers", "piff,pipff", "--grid",
                "--param", "plant.p_s=7.6bar", "--param", "plant.m_load=0,4.54,9.07", "--quiet").stdout.splitlines()
    rows = [l.split(",") for l in out[1:]]
    assert [(float(r[1]), float(r[2])) for r in rows] == [(7.6e5, m) for m in (0.0, 4.54, 9.07)]
    # The plant refuses no load at all, and the row says so.
    assert rows[0][3:-1] == [""] * 12
    assert "parameter `m_load` = 0 is invalid: must be > 0" in rows[0][-1]
    # The nominal plant gives the suite's own metrics (cosim meller).
    suite = tmp_path / "suite"
    cosim("meller", "--controllers", "piff,pipff", "--frequencies", "1", "--out", suite)
    header = out[0].split(",")
    steps = {l.split(",")[0]: l.split(",") for l in (suite / "step_metrics.csv").read_text().splitlines()[1:]}
    bode = {l.split(",")[0]: l.split(",") for l in (suite / "frequency_response.csv").read_text().splitlines()[1:]}
    for c in ("piff", "pipff"):
        value = lambda m: float(rows[1][header.index(f"{c}.{m}")])
        assert abs(value("rise [s]") - float(steps[c][1])) < 1e-9
        assert abs(value("settling [s]") - float(steps[c][4])) < 1e-9
        assert abs(value("overshoot [%]") - float(steps[c][5])) < 0.005
        assert abs(value("magnitude_1Hz [dB]") - float(bode[c][2])) < 0.005
        assert abs(math.degrees(value("rms_1Hz [rad]")) - float(bode[c][4])) < 0.0005
    # More load: a larger overshoot for both (the same valve against more weight).
    for c in ("piff", "pipff"):
        k = header.index(f"{c}.overshoot [%]")
        assert float(rows[2][k]) > float(rows[1][k])
