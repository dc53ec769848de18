"""Fixtures of the Hildebrandt 2005 tests: the robot's three FMUs from
dist/, unpacked once per session."""
import pytest

from packages import packaged

PLANT = "PneumaticRobotArm"
CONTROLLER = "PneumaticRobotController"
PATH = "TcpPath"


@pytest.fixture(scope="session")
def robot(tmp_path_factory):
    return packaged(PLANT, tmp_path_factory)


@pytest.fixture(scope="session")
def robot_controller(tmp_path_factory):
    return packaged(CONTROLLER, tmp_path_factory)


@pytest.fixture(scope="session")
def tcp_path(tmp_path_factory):
    return packaged(PATH, tmp_path_factory)


@pytest.fixture(scope="session")
def robot_packages(robot, robot_controller, tcp_path):
    """{modelIdentifier: package} for the masters that wire the .ssp."""
    return {PLANT: robot, CONTROLLER: robot_controller, PATH: tcp_path}


@pytest.fixture(scope="session")
def robot_study(tmp_path_factory):
    """`cosim hildebrandt` once per session (build-fmus.sh built the binary):
    (output folder, stdout, wall time of the command [s])."""
    import subprocess
    import time
    from packages import COSIM, DIST
    out = tmp_path_factory.mktemp("hildebrandt")
    started = time.perf_counter()
    r = subprocess.run([str(COSIM), "hildebrandt", "--dist", str(DIST), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    wall = time.perf_counter() - started
    assert r.returncode == 0, r.stderr
    return out, r.stdout, wall
