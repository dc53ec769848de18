"""Fixtures shared by the Python tests. tests/common runs over every
dist/*.fmu; each system's folder holds its own tests and its independent
oracles. The helpers are in common/packages.py."""
import pathlib
import sys

import pytest

HERE = pathlib.Path(__file__).resolve().parent
for folder in ["common", *sorted(p.name for p in HERE.iterdir() if p.is_dir() and p.name != "common" and not p.name.startswith((".", "_")))]:
    sys.path.insert(0, str(HERE / folder))

from packages import ALL_FMUS, factory, packaged, stop_benches  # noqa: E402


def pytest_sessionfinish(session, exitstatus):
    stop_benches()


# The longest files first: the test command runs pytest on two workers
# (pytest-xdist, whole files per worker), and a long file that starts last
# keeps one worker busy after the other has finished. Only the order changes.
LONGEST_FIRST = ["meller2018/test_plant_accuracy.py", "meller2018/test_experiments.py", "meller2018/test_reliability.py",
                 "takosoglu2020/test_pair_accuracy.py", "common/test_link_faults.py", "hildebrandt2005/test_oracle_robot.py"]


def pytest_collection_modifyitems(session, config, items):
    def rank(item):
        path = item.path.as_posix()
        return next((k for k, f in enumerate(LONGEST_FIRST) if path.endswith(f)), len(LONGEST_FIRST))
    items.sort(key=rank)  # stable: the order within each rank stays


@pytest.fixture(scope="session", params=ALL_FMUS)
def any_fmu(request, tmp_path_factory):
    return packaged(request.param, tmp_path_factory)


@pytest.fixture
def new_any(any_fmu):
    """Factory of raw instances of each FMU in turn, freed after the test."""
    make, made = factory(any_fmu)
    yield make, any_fmu
    for inst in made:
        inst.free()


@pytest.fixture
def new_raw():
    """Factory of raw instances of a package given at the call, freed after the test."""
    made = []

    def make(pkg, **kw):
        f, instances = factory(pkg)
        made.append(instances)
        return f(**kw)

    yield make
    for instances in made:
        for inst in instances:
            inst.free()


@pytest.fixture(scope="session")
def browser():
    """Debian's chromium, headless, through chromedriver: the reports are
    checked in a real browser."""
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    options = Options()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1200,900"):
        options.add_argument(a)
    options.binary_location = "/usr/bin/chromium"
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    yield driver
    driver.quit()
