"""The packaged FMUs of dist/ for the Python tests: each unpacked once per
session, raw ctypes instances, and a bench emulator for the proxy FMUs.
Test modules import from here; tests/conftest.py makes the fixtures."""
import pathlib
import socket
import subprocess
import sys
import threading
import time
import zipfile

import pytest
from fmpy import read_model_description

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
DIST = ROOT / "dist"
COSIM = ROOT / "target" / "release" / "cosim"
# The same FMUs and systems with the selectors declared as Integers: libcosim
# and ecos skip FMI 2.0 Enumeration variables, so their tests use these.
INTEGER_DIST = DIST / "integer-selectors"

from fmi2_ctypes import Instance, Library

# Every FMU the build wrote; the tests of tests/common run over all of them.
ALL_FMUS = sorted(p.stem for p in DIST.glob("*.fmu"))


def platform_folder():
    return {"linux": "linux64", "win32": "win64", "darwin": "darwin64"}.get(sys.platform, "linux64")


def library_suffix():
    return {"win32": ".dll", "darwin": ".dylib"}.get(sys.platform, ".so")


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
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.so = self.dir / "binaries" / platform_folder() / f"{model}{library_suffix()}"
        self.lib = Library(self.so)
        self.guid = self.md.guid.encode()
        self.resources = (self.dir / "resources").as_uri().encode()
        # A bench proxy reads its interface from the FMU and needs a bench.
        self.is_proxy = "bench_port" in self.vr
        self.bench_port = None

    def prepare(self, set_integer, set_real):
        """Parameters an instance needs before it can initialize (the bench
        port of a proxy); `set_integer(vrs, values)`, `set_real(vrs, values)`.
        A proxy also waits up to 2 s for each reply instead of its default
        0.1 s: the session's bench answers in well under a millisecond, but
        on a loaded machine a reply can be late, and the generic tests are
        not about lost replies (test_hil.py and test_link_faults.py are, with
        timeouts of their own)."""
        if self.is_proxy:
            set_integer([self.vr["bench_port"]], [self.bench_port])
            set_real([self.vr["timeout"]], [2.0])

    def slave(self, name="slave"):
        from fmpy.fmi2 import FMU2Slave
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.dir), modelIdentifier=self.model,
                        instanceName=name)
        fmu.instantiate()
        self.prepare(fmu.setInteger, fmu.setReal)
        return fmu


_packaged = {}
_benches = []


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Bench:
    """cosim bench in a separate process: the plant FMU standing in for a
    test bench. It exits by itself when idle for `idle` seconds. `netns`
    runs it in that network namespace (`ip netns exec`), listening on
    `host`:`port`; its standard error is collected in `lines`."""

    def __init__(self, plant_fmu, *args, idle=5, host="127.0.0.1", port=None, netns=None):
        self.port = port or free_port()
        prefix = ["ip", "netns", "exec", netns] if netns else []
        self.proc = subprocess.Popen([*prefix, str(COSIM), "bench", "--fmu", str(plant_fmu), "--listen", f"{host}:{self.port}",
                                      "--idle-exit", str(idle), *args], stderr=subprocess.PIPE, text=True)
        self.lines = []
        deadline = time.time() + 20
        while time.time() < deadline:  # wait until it listens
            line = self.proc.stderr.readline()
            self.lines.append(line)
            if "bench:" in line and f" on {host}:" in line:
                # Keep reading, so that its messages (a line per session)
                # never fill the pipe and stall it.
                self._reader = threading.Thread(target=self._drain, daemon=True)
                self._reader.start()
                return
            if not line and self.proc.poll() is not None:
                break
        self.proc.kill()
        raise AssertionError(f"the bench emulator did not start: {''.join(self.lines)}")

    def _drain(self):
        for line in self.proc.stderr:
            self.lines.append(line)

    def wait(self, timeout=10):
        """Its standard error once it has exited by itself (idle)."""
        self.proc.wait(timeout=timeout)
        self._reader.join(timeout=5)
        return "".join(self.lines)

    def stop(self):
        self.proc.kill()
        self.proc.wait(timeout=10)


def run_study(command, tmp_path_factory, timeout=300):
    """`cosim <command>` (build-fmus.sh built the binary) writing into a
    fresh folder: (output folder, stdout, wall time of the command [s])."""
    out = tmp_path_factory.mktemp(command)
    started = time.perf_counter()
    r = subprocess.run([str(COSIM), command, "--dist", str(DIST), "--out", str(out)], capture_output=True, text=True,
                       timeout=timeout)
    wall = time.perf_counter() - started
    assert r.returncode == 0, r.stderr
    return out, r.stdout, wall


def packaged(model, tmp_path_factory):
    if model not in _packaged:
        pkg = Packaged(model, tmp_path_factory)
        if pkg.is_proxy:
            # The plant it stands for answers in its own process for the
            # whole session.
            bench = Bench(DIST / f"{model.removesuffix('Proxy')}.fmu", idle=3600)
            _benches.append(bench)
            pkg.bench_port = bench.port
        _packaged[model] = pkg
    return _packaged[model]


def stop_benches():
    for b in _benches:
        b.stop()



def factory(pkg):
    """make(**kw) creates raw instances of `pkg` (kept in `made`)."""
    made = []

    def make(**kw):
        kw.setdefault("guid", pkg.guid)
        kw.setdefault("resource", pkg.resources)
        inst = Instance(pkg.lib, **kw)
        if inst.c:
            pkg.prepare(inst.set_integer, inst.set_real)
        made.append(inst)
        return inst

    return make, made


def set_by_name(fmu, pkg, values):
    """Sets {name: value} on an fmpy instance of `pkg`, each value with the
    setter of its variable's declared type (an Enumeration's is
    fmi2SetInteger)."""
    for name, value in values.items():
        v = pkg.variables[name]
        if v.type in ("Integer", "Enumeration"):
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setReal([v.valueReference], [float(value)])


SSV = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}


def ssv_values(root):
    """{name: value} of the parameters of a parsed .ssv file (Reals as
    floats, Integers as ints, Booleans as bools)."""
    values = {}
    for p in root.find("ssv:Parameters", SSV).findall("ssv:Parameter", SSV):
        real, integer, boolean = p.find("ssv:Real", SSV), p.find("ssv:Integer", SSV), p.find("ssv:Boolean", SSV)
        if real is not None:
            values[p.get("name")] = float(real.get("value"))
        elif integer is not None:
            values[p.get("name")] = int(integer.get("value"))
        else:
            values[p.get("name")] = boolean.get("value") in ("true", "1")
    return values
