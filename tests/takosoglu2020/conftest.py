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
    import subprocess
    import time

    from packages import COSIM, DIST
    out = tmp_path_factory.mktemp("takosoglu")
    started = time.perf_counter()
    r = subprocess.run([str(COSIM), "takosoglu", "--dist", str(DIST), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    wall = time.perf_counter() - started
    assert r.returncode == 0, r.stderr
    return out, r.stdout, wall
