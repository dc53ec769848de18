"""The closed loop of the two FMUs with fmpy as the master, and the metrics
of the Meller experiments computed with numpy: an implementation
independent of the Rust master (cosim), used to check it and the paper's
shape. The wiring (components in order, connections) is read from the
shipped dist/MuscleArmClosedLoop.ssp; the reference signals are computed
here (eq9, sine), independently of the Rust code."""
import math

import numpy as np

from packages import DIST
from ssp_wiring import Wiring, gauss_seidel

DEG = math.pi / 180
FREQUENCIES = [k / 8 for k in range(1, 9)]
SSP = DIST / "MuscleArmClosedLoop.ssp"
WIRING = Wiring(SSP)


def eq9(t):
    s = max(min((t - 5.0) / 0.04, 50.0), -50.0)
    return (5 * math.tanh(s) - 10) * DEG, 5 / 0.04 / math.cosh(s) ** 2 * DEG


def sine(f):
    return lambda t: (-10 * DEG + 5 * DEG * math.sin(2 * math.pi * f * t),
                      5 * DEG * 2 * math.pi * f * math.cos(2 * math.pi * f * t))


def closed_loop(controller, plant, mode, reference, t_end, plant_values=None, h=1e-3, load=None):
    """Returns arrays t, theta, theta_ref, u_v, p_m sampled after every step
    (and at t = 0). `plant` may be a bench proxy standing in for the plant.
    `load(t)` is the load torque on the plant's input tau_load (0 by
    default: the reference's second channel)."""
    packages = {"MuscleArmController": controller, "HydraulicMuscleArm": plant}
    start = {f"plant.{k}": v for k, v in (plant_values or {}).items()}
    if "theta_start" in plant.vr:  # a bench proxy has no plant parameters: the bench has them
        start["plant.theta_start"] = reference(0.0)[0]
    start["controller.mode"] = mode
    signals = {"y1": lambda t: reference(t)[0], "y1_der": lambda t: reference(t)[1], "y2": load or (lambda t: 0.0)}
    tr = gauss_seidel(WIRING, packages, start, signals, t_end,
                      ["plant.theta", "y1", "controller.u_v", "plant.p_m"], h=h)
    return tr["time"], tr["plant.theta"], tr["y1"], tr["controller.u_v"], tr["plant.p_m"]


def step_metrics(T, Y, t0=5.0):
    """rise (0->100 %), delay (50 %), settling (5 %), overshoot [%] (spec 3.3)."""
    y = (Y - (-15 * DEG)) / (10 * DEG)
    m = T >= t0
    t, y = T[m], y[m]
    first = lambda level: (t[np.argmax(y >= level)] - t0) if np.any(y >= level) else math.nan
    outside = np.nonzero(np.abs(y - 1) > 0.05)[0]
    if len(outside) == 0:
        settling = 0.0
    elif outside[-1] + 1 < len(t):
        settling = t[outside[-1] + 1] - t0
    else:
        settling = math.nan
    return first(1.0), first(0.5), settling, (y.max() - 1) * 100


def bode_point(T, Y, R, f, t_end=40.0):
    """magnitude [dB], phase [deg] in (-270, 90], RMS error [deg] over the last 16 s."""
    m = T > t_end - 16.0 + 1e-9
    w = 2 * math.pi * f
    A = np.column_stack([np.ones(m.sum()), np.sin(w * T[m]), np.cos(w * T[m])])
    cy = np.linalg.lstsq(A, Y[m], rcond=None)[0]
    cr = np.linalg.lstsq(A, R[m], rcond=None)[0]
    mag = 20 * math.log10(math.hypot(cy[1], cy[2]) / math.hypot(cr[1], cr[2]))
    phase = math.degrees(math.atan2(cy[2], cy[1]) - math.atan2(cr[2], cr[1]))
    while phase > 90:
        phase -= 360
    while phase <= -270:
        phase += 360
    rms = math.degrees(math.sqrt(np.mean((R[m] - Y[m]) ** 2)))
    return mag, phase, rms


def max_abs(T, X, t_from):
    return float(np.max(np.abs(X[T >= t_from])))
