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


def fmu_file(model):
    path = DIST / f"{model}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run build-scripts/build-fmus.sh first")
    return path


@pytest.fixture(scope="session")
def controller_fmu():
    return fmu_file(CONTROLLER)


@pytest.fixture(scope="session")
def controller_dir(controller_fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("controller")
    with zipfile.ZipFile(controller_fmu) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="session")
def controller_md(controller_fmu):
    return read_model_description(str(controller_fmu), validate=True)


@pytest.fixture(scope="session")
def vr(controller_md):
    return {v.name: v.valueReference for v in controller_md.modelVariables}


@pytest.fixture(scope="session")
def controller_lib(controller_dir):
    return Library(controller_dir / "binaries" / "linux64" / f"{CONTROLLER}.so")


@pytest.fixture
def new(controller_lib, controller_md):
    """Factory of raw instances, freed after the test."""
    made = []

    def make(**kw):
        kw.setdefault("guid", controller_md.guid.encode())
        inst = Instance(controller_lib, **kw)
        made.append(inst)
        return inst

    yield make
    for inst in made:
        inst.free()
