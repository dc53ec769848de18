"""Driving the plant FMU from Python: parameter sets from the shipped .ssv
files and a plain fmpy loop with a held input."""
import math
import xml.etree.ElementTree as ET
import zipfile

from packages import DIST, set_by_name, ssv_values


def parameter_set(name, from_fmu=None):
    """{name: value} of a shipped parameter set, from dist/ or from the FMU's resources/."""
    if from_fmu:
        with zipfile.ZipFile(from_fmu) as z:
            root = ET.fromstring(z.read(f"resources/{name}.ssv"))
    else:
        root = ET.parse(DIST / f"HydraulicMuscleArm.{name}.ssv").getroot()
    return ssv_values(root)


def start(plant, values=None, name="plant", tolerance=None):
    fmu = plant.slave(name)
    fmu.setupExperiment(startTime=0.0, tolerance=tolerance)
    set_by_name(fmu, plant, values or {})
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def profile(t):
    """The prescribed valve command of the accuracy tests: sines, two steps
    and a short saturating pulse, held over 10 ms intervals."""
    return (0.3 * math.sin(2 * math.pi * 0.5 * t) + 0.2 * math.sin(2 * math.pi * 1.3 * t)
            + (0.4 if 2 <= t < 3 else 0.0) - (0.4 if 5 <= t < 6 else 0.0) + (2.0 if 8 <= t < 8.05 else 0.0))


HOLD = 0.01


def held(t, hold=HOLD):
    return profile(math.floor(t / hold + 1e-9) * hold)
