import pathlib
import sys
import zipfile

import pytest
from fmpy import read_model_description

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from fmi2_ctypes import Instance, Library  # noqa: E402

CONTROLLER = "MuscleArmController"
PLANT = "HydraulicMuscleArm"
REFERENCE = "MellerReference"
MODELS = [CONTROLLER, PLANT, REFERENCE]


class Packaged:
    """One packaged FMU from dist/, unpacked once per test session."""

    def __init__(self, model, tmp_path_factory):
        self.model = model
        self.path = DIST / f"{model}.fmu"
        if not self.path.exists():
            pytest.fail(f"{self.path} is missing: run build-scripts/build-fmus.sh first")
        self.dir = tmp_path_factory.mktemp(model)
        with zipfile.ZipFile(self.path) as z:
            z.extractall(self.dir)
        self.md = read_model_description(str(self.path), validate=True)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.so = self.dir / "binaries" / "linux64" / f"{model}.so"
        self.lib = Library(self.so)
        self.guid = self.md.guid.encode()

    def slave(self, name="slave"):
        from fmpy.fmi2 import FMU2Slave
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.dir), modelIdentifier=self.model,
                        instanceName=name)
        fmu.instantiate()
        return fmu


_packaged = {}


def packaged(model, tmp_path_factory):
    if model not in _packaged:
        _packaged[model] = Packaged(model, tmp_path_factory)
    return _packaged[model]


@pytest.fixture(scope="session")
def controller(tmp_path_factory):
    return packaged(CONTROLLER, tmp_path_factory)


@pytest.fixture(scope="session")
def plant(tmp_path_factory):
    return packaged(PLANT, tmp_path_factory)


@pytest.fixture(scope="session")
def reference(tmp_path_factory):
    return packaged(REFERENCE, tmp_path_factory)


@pytest.fixture(scope="session", params=MODELS)
def any_fmu(request, tmp_path_factory):
    return packaged(request.param, tmp_path_factory)


# Older names used by the controller tests.
@pytest.fixture(scope="session")
def controller_fmu(controller):
    return controller.path


@pytest.fixture(scope="session")
def controller_dir(controller):
    return controller.dir


@pytest.fixture(scope="session")
def controller_md(controller):
    return controller.md


@pytest.fixture(scope="session")
def vr(controller):
    return controller.vr


@pytest.fixture(scope="session")
def controller_lib(controller):
    return controller.lib


def _factory(pkg):
    made = []

    def make(**kw):
        kw.setdefault("guid", pkg.guid)
        inst = Instance(pkg.lib, **kw)
        made.append(inst)
        return inst

    return make, made


@pytest.fixture
def new(controller):
    """Factory of raw controller instances, freed after the test."""
    make, made = _factory(controller)
    yield make
    for inst in made:
        inst.free()


@pytest.fixture
def new_any(any_fmu):
    """Factory of raw instances of each FMU in turn."""
    make, made = _factory(any_fmu)
    yield make, any_fmu
    for inst in made:
        inst.free()


@pytest.fixture
def new_plant(plant):
    """Factory of raw plant instances, freed after the test."""
    make, made = _factory(plant)
    yield make, plant
    for inst in made:
        inst.free()


@pytest.fixture
def new_proxy_raw():
    """Factory of raw instances of a package given at the call (freed after the test)."""
    made = []

    def make(pkg, **kw):
        factory, instances = _factory(pkg)
        made.append(instances)
        return factory(**kw)

    yield make
    for instances in made:
        for inst in instances:
            inst.free()
