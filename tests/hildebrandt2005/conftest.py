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
    """`cosim hildebrandt` once per session: (output folder, stdout, wall
    time of the command [s])."""
    from packages import run_study
    return run_study("hildebrandt", tmp_path_factory, timeout=120)
