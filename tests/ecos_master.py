"""The closed loop of the three FMUs in Ecos (ecospy). Ecos needs Debian's
libtbb12, which build-scripts/setup-test-env.sh installs."""
import math

import numpy as np
from ecospy.EcosSimulation import EcosSimulation
from ecospy.EcosSimulationStructure import EcosSimulationStructure

from libcosim_master import reference_values

DEG = math.pi / 180


def closed_loop(reference, controller, plant, mode, test, t_end, h=1e-3):
    with EcosSimulationStructure() as ss:
        for name, pkg in (("reference", reference), ("controller", controller), ("plant", plant)):
            ss.add_model(name, str(pkg.path))
        for a, b in (("reference::theta_ref", "controller::theta_ref"), ("reference::theta_ref_der", "controller::theta_ref_der"),
                     ("plant::theta_enc", "controller::theta"), ("plant::p_m", "controller::p_m"),
                     ("controller::u_v", "plant::u_v")):
            ss.make_real_connection(a, b)
        ref = reference_values(test)
        params = {f"reference::{k}": (int(v) if k == "shape" else float(v)) for k, v in ref.items()}
        params["plant::theta_start"] = float(ref["offset"] if test == "step" else -10 * DEG)
        params["controller::mode"] = int(mode)
        ss.add_parameter_set("experiment", params)
        with EcosSimulation(structure=ss, step_size=h) as sim:
            sim.init(parameter_set="experiment")
            n = int(round(t_end / h))
            T, Y, R, U = (np.empty(n + 1) for _ in range(4))
            T[0], Y[0], R[0], U[0] = 0.0, sim.get_real("plant::theta"), sim.get_real("reference::theta_ref"), sim.get_real("controller::u_v")
            for k in range(n):
                T[k + 1] = sim.step()
                Y[k + 1] = sim.get_real("plant::theta")
                R[k + 1] = sim.get_real("reference::theta_ref")
                U[k + 1] = sim.get_real("controller::u_v")
            sim.terminate()
    return T, Y, R, U
