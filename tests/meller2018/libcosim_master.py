"""The closed loop of the three FMUs (controller, plant and the
ReferenceSignals component, wired as dist/MuscleArmClosedLoop.ssp says) in
libcosim (DNV Open Simulation Platform) through libcosimpy. libcosim steps
all instances in parallel and then passes the outputs on (a Jacobi scheme):
the plant applies the controller's command one communication step later
than in cosim's controller-first order."""
import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmpy_master import WIRING
from packages import INTEGER_DIST

log_output_level(CosimLogLevel.ERROR)


def experiment_values(test):
    """{component.variable: value} of the declared experiment `step`, or of
    `sine` at frequency `test`, read from the .ssp's parameter files."""
    name = "step" if test == "step" else "sine"
    values = {f"reference.{k}": v for k, v in WIRING.parameters(f"resources/reference.{name}.ssv").items()}
    values.update({f"plant.{k}": v for k, v in WIRING.parameters(f"resources/plant.M-CAL.{name}.ssv").items()})
    if test != "step":
        values["reference.frequency1"] = float(test)
    return values


def closed_loop(reference, controller, plant, mode, test, t_end, h=1e-3):
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    packages = {"ReferenceSignals": reference, "MuscleArmController": controller, "HydraulicMuscleArm": plant}
    idx, vrs, kinds = {}, {}, {}
    for name, model in WIRING.components:
        pkg = packages[model]
        idx[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(INTEGER_DIST / pkg.path.name), instance_name=name))
        vrs[name], kinds[name] = pkg.vr, pkg.variables
    values = experiment_values(test)
    values["controller.mode"] = mode
    for path, value in values.items():
        c, n = path.split(".", 1)
        if kinds[c][n].type in ("Integer", "Enumeration"):
            ex.integer_initial_value(idx[c], vrs[c][n], int(value))
        else:
            ex.real_initial_value(idx[c], vrs[c][n], float(value))
    for a, out, b, inp in WIRING.connections:
        ex.connect_real_variables(idx[a], vrs[a][out], idx[b], vrs[b][inp])
    n = int(round(t_end / h))
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    probes = {"theta": ("plant", "theta"), "theta_ref": ("reference", "y1"), "u_v": ("controller", "u_v")}
    for c, v in probes.values():
        obs.start_time_series(idx[c], vrs[c][v], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(t_end * 1e9)))
    out = {}
    for key, (c, v) in probes.items():
        times, _, samples = obs.time_series_real_samples(idx[c], vrs[c][v], from_step=0, sample_count=n + 1)
        out[key] = np.array(samples)
        out["t"] = np.array(times) * 1e-9
    return out["t"], out["theta"], out["theta_ref"], out["u_v"]
