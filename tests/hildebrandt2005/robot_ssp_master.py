"""The robot's TCP loop as dist/PneumaticRobotArm.ssp declares it, run by
two masters other than cosim: fmpy (Gauss-Seidel in the .ssp's order, the
generic loop of ssp_wiring) and libcosim through libcosimpy (all instances
stepped in parallel, outputs passed on after the step). Values of an
experiment and a variant are read from the archive's parameter files."""
import numpy as np

from packages import DIST
from ssp_wiring import Wiring

SSP = DIST / "PneumaticRobotArm.ssp"
LOGGED = ["plant.x_tcp", "plant.y_tcp", "path.x_ref", "path.y_ref", "plant.q1", "plant.q2",
          "controller.p1_d", "controller.p2_d", "controller.p3_d", "controller.p4_d"]


def wiring():
    return Wiring(SSP)


def values(w, experiment, variant):
    """{component.variable: value}: each component's set and experiment file,
    then the variant's file (its names carry the component)."""
    out = {}
    for c, _ in w.components:
        name = next((f for f in sorted(w.files) if f.startswith(f"resources/{c}.") and f.endswith(f".{experiment}.ssv")), None)
        if name:
            out.update({f"{c}.{k}": v for k, v in w.parameters(name).items()})
    out.update(w.parameters(f"resources/{w.name}.variant.{variant}.ssv"))
    return out


def tcp_error(trace, t_from):
    """RMS and max of the TCP's distance from its reference from t_from on [m]."""
    err = np.hypot(trace["plant.x_tcp"] - trace["path.x_ref"], trace["plant.y_tcp"] - trace["path.y_ref"])
    late = trace["time"] >= t_from - 1e-9
    return float(np.sqrt(np.mean(err[late] ** 2))), float(err[late].max())


def fmpy_run(packages, experiment, variant, t_end, h=1e-3):
    """{label: array} of LOGGED and time, from the .ssp's order (Gauss-Seidel)."""
    from ssp_wiring import gauss_seidel
    w = wiring()
    return gauss_seidel(w, packages, values(w, experiment, variant), {}, t_end, LOGGED, h=h)


def libcosim_run(packages, experiment, variant, t_end, h=1e-3):
    """The same loop in libcosim: {label: array} of LOGGED and time."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    log_output_level(CosimLogLevel.ERROR)
    w = wiring()
    ex = CosimExecution.from_step_size(step_size=int(round(h * 1e9)))
    idx, vrs, kinds = {}, {}, {}
    for name, model in w.components:
        pkg = packages[model]
        idx[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(pkg.path), instance_name=name))
        vrs[name], kinds[name] = pkg.vr, pkg.variables
    for path, value in values(w, experiment, variant).items():
        c, n = path.split(".", 1)
        kind = kinds[c][n].type
        if kind == "Integer":
            ex.integer_initial_value(idx[c], vrs[c][n], int(value))
        elif kind == "Boolean":
            ex.boolean_initial_value(idx[c], vrs[c][n], bool(value))
        else:
            ex.real_initial_value(idx[c], vrs[c][n], float(value))
    for a, out, b, inp in w.connections:
        ex.connect_real_variables(idx[a], vrs[a][out], idx[b], vrs[b][inp])
    n = int(round(t_end / h))
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    for label in LOGGED:
        c, v = label.split(".", 1)
        obs.start_time_series(idx[c], vrs[c][v], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(round(t_end * 1e9)))
    trace = {}
    for label in LOGGED:
        c, v = label.split(".", 1)
        times, _, samples = obs.time_series_real_samples(idx[c], vrs[c][v], from_step=0, sample_count=n + 1)
        trace[label] = np.array(samples)
        trace["time"] = np.array(times) * 1e-9
    return trace
