"""Fixtures of the Takosoglu 2020 tests: its FMUs from dist/, each unpacked
once per session."""
import pytest

from packages import packaged


@pytest.fixture(scope="session")
def pair(tmp_path_factory):
    return packaged("PneumaticMusclePair", tmp_path_factory)


@pytest.fixture(scope="session")
def pair_controller(tmp_path_factory):
    return packaged("PneumaticPairController", tmp_path_factory)


@pytest.fixture(scope="session")
def fopdt(tmp_path_factory):
    return packaged("FirstOrderDeadTime", tmp_path_factory)


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """The whole Takosoglu study through the Rust master (cosim takosoglu),
    once per session: (output folder, stdout, wall time in s)."""
    from packages import run_study
    return run_study("takosoglu", tmp_path_factory)
