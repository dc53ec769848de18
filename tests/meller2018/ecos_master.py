"""The closed loop of the three FMUs in Ecos (ecospy), wired as
dist/MuscleArmClosedLoop.ssp says. Ecos needs Debian's libtbb12, which
build-scripts/setup-test-env.sh installs."""
import numpy as np
from ecospy.EcosSimulation import EcosSimulation
from ecospy.EcosSimulationStructure import EcosSimulationStructure

from fmpy_master import WIRING
from packages import INTEGER_DIST
from libcosim_master import experiment_values


def closed_loop(reference, controller, plant, mode, test, t_end, h=1e-3):
    packages = {"ReferenceSignals": reference, "MuscleArmController": controller, "HydraulicMuscleArm": plant}
    kinds = {name: packages[model].variables for name, model in WIRING.components}
    with EcosSimulationStructure() as ss:
        for name, model in WIRING.components:
            ss.add_model(name, str(INTEGER_DIST / packages[model].path.name))
        for a, out, b, inp in WIRING.connections:
            ss.make_real_connection(f"{a}::{out}", f"{b}::{inp}")
        values = experiment_values(test)
        values["controller.mode"] = mode
        params = {}
        for path, v in values.items():
            c, n = path.split(".", 1)
            params[f"{c}::{n}"] = int(v) if kinds[c][n].type in ("Integer", "Enumeration") else float(v)
        ss.add_parameter_set("experiment", params)
        with EcosSimulation(structure=ss, step_size=h) as sim:
            sim.init(parameter_set="experiment")
            n = int(round(t_end / h))
            T, Y, R, U = (np.empty(n + 1) for _ in range(4))
            T[0], Y[0], R[0], U[0] = 0.0, sim.get_real("plant::theta"), sim.get_real("reference::y1"), sim.get_real("controller::u_v")
            for k in range(n):
                T[k + 1] = sim.step()
                Y[k + 1] = sim.get_real("plant::theta")
                R[k + 1] = sim.get_real("reference::y1")
                U[k + 1] = sim.get_real("controller::u_v")
            sim.terminate()
    return T, Y, R, U
