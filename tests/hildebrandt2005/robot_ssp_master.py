"""The robot's TCP loop as dist/PneumaticRobotArm.ssp declares it, run by
two masters other than cosim: fmpy (Gauss-Seidel in the .ssp's order, the
generic loop of ssp_wiring) and libcosim through libcosimpy (all instances
stepped in parallel, outputs passed on after the step; the runner of
tests/common). Values of an experiment and a variant are read from the
archive's parameter files."""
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


def libcosim_run(experiment, variant, t_end):
    """The same loop in libcosim, through the project's runner (its loader
    applies the first parameter file of each component, which is the
    declaration's default experiment): {label: array} of LOGGED and time."""
    import libcosim_ssp
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.ERROR)
    assert experiment == "circle_05", "libcosim's loader applies the default experiment only"
    w = wiring()
    initial = {tuple(k.split(".", 1)): v for k, v in w.parameters(f"resources/{w.name}.variant.{variant}.ssv").items()}
    probes = [tuple(label.split(".", 1)) for label in LOGGED]
    t, cols = libcosim_ssp.run(SSP, t_end, initial, probes)
    return {"time": t, **dict(zip(LOGGED, cols))}
