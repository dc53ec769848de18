"""The closed loop of the three FMUs (MellerReference -> MuscleArmController
-> HydraulicMuscleArm) in libcosim (DNV Open Simulation Platform) through
libcosimpy. libcosim steps all instances in parallel and then passes the
outputs on (a Jacobi scheme): the plant applies the controller's command
one communication step later than in cosim's controller-first order."""
import math

import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

DEG = math.pi / 180
log_output_level(CosimLogLevel.ERROR)


def reference_values(test):
    """MellerReference parameters for 'step' or a sine frequency."""
    if test == "step":
        return {"shape": 1, "offset": -15 * DEG, "amplitude": 10 * DEG, "t0": 5.0, "tau": 0.04}
    return {"shape": 2, "offset": -10 * DEG, "amplitude": 5 * DEG, "frequency": float(test)}


def closed_loop(reference, controller, plant, mode, test, t_end, h=1e-3):
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    idx = {}
    for name, pkg in (("reference", reference), ("controller", controller), ("plant", plant)):
        idx[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(pkg.path), instance_name=name))
    rv, cv, pv = reference.vr, controller.vr, plant.vr
    ref = reference_values(test)
    for name, value in ref.items():
        if name == "shape":
            ex.integer_initial_value(idx["reference"], rv[name], int(value))
        else:
            ex.real_initial_value(idx["reference"], rv[name], value)
    start = ref["offset"] if test == "step" else -10 * DEG
    ex.real_initial_value(idx["plant"], pv["theta_start"], start)
    ex.integer_initial_value(idx["controller"], cv["mode"], mode)
    links = [("reference", "theta_ref", "controller", "theta_ref"),
             ("reference", "theta_ref_der", "controller", "theta_ref_der"),
             ("plant", "theta_enc", "controller", "theta"),
             ("plant", "p_m", "controller", "p_m"),
             ("controller", "u_v", "plant", "u_v")]
    vrs = {"reference": rv, "controller": cv, "plant": pv}
    for a, out, b, inp in links:
        ex.connect_real_variables(idx[a], vrs[a][out], idx[b], vrs[b][inp])
    n = int(round(t_end / h))
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    probes = {"theta": ("plant", pv["theta"]), "theta_ref": ("reference", rv["theta_ref"]),
              "u_v": ("controller", cv["u_v"])}
    for slave, vr in probes.values():
        obs.start_time_series(idx[slave], vr, CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(t_end * 1e9)))
    out = {}
    for key, (slave, vr) in probes.items():
        times, _, values = obs.time_series_real_samples(idx[slave], vr, from_step=0, sample_count=n + 1)
        out[key] = np.array(values)
        out["t"] = np.array(times) * 1e-9
    return out["t"], out["theta"], out["theta_ref"], out["u_v"]
