"""Driving the PneumaticMusclePair FMU from Python: its shipped parameter
sets (.ssv), a start with parameters, and a plain fmpy loop with a held
input."""
import xml.etree.ElementTree as ET

import numpy as np

from packages import DIST, set_by_name, ssv_values

BAR = 1e5


def parameter_set(name):
    """{name: value} of a shipped parameter set (dist/PneumaticMusclePair.<name>.ssv)."""
    root = ET.parse(DIST / f"PneumaticMusclePair.{name}.ssv").getroot()
    return ssv_values(root)


def start(pkg, values=None, name="pair"):
    """An instance with `values` applied, initialized (at rest)."""
    fmu = pkg.slave(name)
    fmu.setupExperiment(startTime=0.0)
    set_by_name(fmu, pkg, values or {})
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def run(pkg, values, u_of_t, steps, outputs=("phi", "omega", "p1", "p2", "s"), every=1):
    """Steps of the given sizes with u = u_of_t(t) set at each communication
    point; returns (t, Y) with the outputs at the start and after every
    `every`-th step."""
    fmu = start(pkg, values)
    vr = [pkg.vr[o] for o in outputs]
    u = pkg.vr["u"]
    t, ts, ys = 0.0, [0.0], [fmu.getReal(vr)]
    for k, h in enumerate(steps):
        fmu.setReal([u], [u_of_t(t)])
        fmu.doStep(t, h)
        t += h
        if (k + 1) % every == 0:
            ts.append(t)
            ys.append(fmu.getReal(vr))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(ts), np.array(ys)
