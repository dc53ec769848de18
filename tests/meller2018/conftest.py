"""Fixtures of the Meller 2018 tests: its FMUs from dist/ and factories of
raw instances."""
import pytest

from packages import factory, packaged

CONTROLLER = "MuscleArmController"
PLANT = "HydraulicMuscleArm"
REFERENCE = "ReferenceSignals"


@pytest.fixture(scope="session")
def controller(tmp_path_factory):
    return packaged(CONTROLLER, tmp_path_factory)


@pytest.fixture(scope="session")
def plant(tmp_path_factory):
    return packaged(PLANT, tmp_path_factory)


@pytest.fixture(scope="session")
def reference(tmp_path_factory):
    return packaged(REFERENCE, tmp_path_factory)


@pytest.fixture(scope="session")
def proxy(tmp_path_factory):
    return packaged("HydraulicMuscleArmProxy", tmp_path_factory)


@pytest.fixture
def new(controller):
    """Factory of raw controller instances, freed after the test."""
    make, made = factory(controller)
    yield make
    for inst in made:
        inst.free()


@pytest.fixture
def new_plant(plant):
    """Factory of raw plant instances, freed after the test."""
    make, made = factory(plant)
    yield make, plant
    for inst in made:
        inst.free()


@pytest.fixture(scope="session")
def rust_suite(tmp_path_factory):
    """The whole Meller suite through the Rust master (cosim meller), once
    per session: (step rows by controller, frequency rows by (controller,
    f), stdout, output folder)."""
    import unit_csv
    from packages import run_study
    out, stdout, _ = run_study("meller", tmp_path_factory)
    step = {row["controller"]: row for row in unit_csv.rows(out / "step_metrics.csv")}
    freq = {(row["controller"], float(row["frequency"])): row for row in unit_csv.rows(out / "frequency_response.csv")}
    return step, freq, stdout, out
