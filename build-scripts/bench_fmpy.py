"""How much of a 10 s open-loop plant run in fmpy is the plant itself?
Times the same fmpy loop (set u_v, doStep 1 ms, get theta and p_m) over the
plant and over the controller FMU, whose doStep costs tens of nanoseconds,
so that the difference is what the plant's integration adds.
Run: .venv/bin/python build-scripts/bench_fmpy.py"""
import math
import pathlib
import statistics
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

DIST = pathlib.Path(__file__).resolve().parent.parent / "dist"


def loop(model, input_name, outputs, params=None):
    path = DIST / f"{model}.fmu"
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=model, instanceName="b")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for name, value in (params or {}).items():
        (fmu.setInteger if isinstance(value, int) else fmu.setReal)([vr[name]], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    u, out = [vr[input_name]], [vr[n] for n in outputs]
    start = time.perf_counter()
    for k in range(10000):
        t = k * 1e-3
        fmu.setReal(u, [0.4 * math.sin(2 * math.pi * t)])
        fmu.doStep(t, 1e-3)
        fmu.getReal(out)
    elapsed = time.perf_counter() - start
    fmu.freeInstance()
    return elapsed


def median(f, n=5):
    return statistics.median(f() for _ in range(n))


plant = median(lambda: loop("HydraulicMuscleArm", "u_v", ["theta", "p_m"]))
stiff = median(lambda: loop("HydraulicMuscleArm", "u_v", ["theta", "p_m"],
                            {"beta_e": 1e9, "b_v": 0.5, "q_sat": 15.1 / 6e4, "tau_c": 0.0, "solver": 2}))
baseline = median(lambda: loop("MuscleArmController", "theta", ["u_v", "p_ref"]))
print(f"10 s at 1 ms in fmpy (median of 5): plant M-CAL {plant * 1e3:.1f} ms, plant M-STIFF {stiff * 1e3:.1f} ms, "
      f"same loop over the controller FMU {baseline * 1e3:.1f} ms")
print(f"share of the plant's integration: M-CAL {(plant - baseline) / plant:.0%}, M-STIFF {(stiff - baseline) / stiff:.0%}")
