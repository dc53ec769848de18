"""The wiring of a shipped .ssp, read with ElementTree: components in
execution order, connections, parameter files. The Python masters of the
tests take their loops from here instead of repeating them, and a generic
Gauss-Seidel loop over fmpy's FMU2Slave runs any such system."""
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
REFERENCE = "reference"


class Wiring:
    def __init__(self, ssp_path):
        self.path = ssp_path
        with zipfile.ZipFile(ssp_path) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
            self.files = set(z.namelist())
        system = root.find("ssd:System", NS)
        self.name = system.get("name")
        self.components = []  # (name, modelIdentifier) in execution order
        self.bindings = {}
        for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
            source = c.get("source")
            self.components.append((c.get("name"), source.rsplit("/", 1)[-1].removesuffix(".fmu")))
            self.bindings[c.get("name")] = [b.get("source") for b in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS)]
        # (from component or None for the system, connector, to component, connector)
        self.connections = [(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
                            for k in system.find("ssd:Connections", NS).findall("ssd:Connection", NS)]

    def fmu_of(self, component):
        return dict(self.components)[component]

    def parameters(self, resource):
        """{name: value} of a parameter file in the archive (Real, Integer, Boolean, String)."""
        with zipfile.ZipFile(self.path) as z:
            root = ET.fromstring(z.read(resource))
        values = {}
        for p in root.find("ssv:Parameters", NS).findall("ssv:Parameter", NS):
            for kind, cast in (("Real", float), ("Integer", int), ("Boolean", lambda s: s == "true"), ("String", str)):
                e = p.find(f"ssv:{kind}", NS)
                if e is not None:
                    values[p.get("name")] = cast(e.get("value"))
        return values

    def signal_targets(self):
        """{reference output or system input: [component.input, ...]}: the inputs the reference signals drive."""
        out = {}
        for a, ac, b, bc in self.connections:
            if a in (None, REFERENCE):
                out.setdefault(ac, []).append(f"{b}.{bc}")
        return out


def gauss_seidel(wiring, packages, start_values, signals, t_end, log, h=1e-3, stop_time=True):
    """Runs the system's components (the reference left out: `signals` gives
    each reference output as a function of t) in the .ssp's order, each
    taking the latest outputs of its sources: a Gauss-Seidel master like
    cosim. `packages`: {modelIdentifier: Packaged}; `start_values`:
    {component.variable: value}; `log`: [component.variable or signal name].
    Returns {label: array}, sampled at t = 0 and after every step."""
    order = [(c, m) for c, m in wiring.components if c != REFERENCE]
    slaves = {c: packages[m].slave(c) for c, m in order}
    vrs = {c: packages[m].vr for c, m in order}
    kinds = {c: packages[m].variables for c, m in order}
    inputs = {c: [(a, ac, bc) for a, ac, b, bc in wiring.connections if b == c] for c, _ in order}
    outputs = {c: sorted({ac for a, ac, b, bc in wiring.connections if a == c}
                         | {p.split(".", 1)[1] for p in log if p.startswith(c + ".")}) for c, _ in order}
    values = {c: {} for c, _ in order}
    for c, s in slaves.items():
        s.setupExperiment(startTime=0.0, stopTime=t_end if stop_time else None)
    for path, value in start_values.items():
        c, name = path.split(".", 1)
        setter = {"Integer": slaves[c].setInteger, "Enumeration": slaves[c].setInteger, "Boolean": slaves[c].setBoolean}.get(kinds[c][name].type, slaves[c].setReal)
        setter([vrs[c][name]], [value])
    for s in slaves.values():
        s.enterInitializationMode()

    def read(c):
        got = slaves[c].getReal([vrs[c][n] for n in outputs[c]])
        values[c].update(zip(outputs[c], got))

    def feed(c, t):
        if inputs[c]:
            vals = [signals[ac](t) if a in (None, REFERENCE) else values[a][ac] for a, ac, _ in inputs[c]]
            slaves[c].setReal([vrs[c][bc] for _, _, bc in inputs[c]], vals)

    for c in slaves:
        read(c)
    for c in slaves:
        feed(c, 0.0)
    for c in slaves:
        slaves[c].exitInitializationMode()
        read(c)
    n = int(round(t_end / h))
    trace = {label: np.empty(n + 1) for label in ["time", *log]}

    def record(k, t):
        trace["time"][k] = t
        for label in log:
            if "." in label:
                c, name = label.split(".", 1)
                trace[label][k] = values[c][name]
            else:
                trace[label][k] = signals[label](t)

    record(0, 0.0)
    for k in range(n):
        t = k * h
        for c in slaves:
            feed(c, t)
            slaves[c].doStep(t, h)
            read(c)
        record(k + 1, (k + 1) * h)
    for s in slaves.values():
        s.freeInstance()
    return trace
