"""The closed loop of the two FMUs with fmpy as the master, and the metrics
of MODEL_SPEC.md §3.3 computed with numpy: an implementation independent of
the Rust master (cosim), used to check it and the paper's shape.

Order per communication step, as in cosim: set the controller's inputs
(reference at t, the plant's theta_enc and p_m at t), step the controller,
pass u_v to the plant, step the plant."""
import math

import numpy as np

DEG = math.pi / 180
FREQUENCIES = [k / 8 for k in range(1, 9)]


def eq9(t):
    s = max(min((t - 5.0) / 0.04, 50.0), -50.0)
    return (5 * math.tanh(s) - 10) * DEG, 5 / 0.04 / math.cosh(s) ** 2 * DEG


def sine(f):
    return lambda t: (-10 * DEG + 5 * DEG * math.sin(2 * math.pi * f * t),
                      5 * DEG * 2 * math.pi * f * math.cos(2 * math.pi * f * t))


def closed_loop(controller, plant, mode, reference, t_end, plant_values=None, h=1e-3):
    """Returns arrays t, theta, theta_ref, u_v, p_m sampled after every step (and at t = 0)."""
    c, p = controller.slave("c"), plant.slave("p")
    cv, pv = controller.vr, plant.vr
    p.setupExperiment(startTime=0.0, stopTime=t_end)
    for name, value in (plant_values or {}).items():
        (p.setInteger if isinstance(value, int) else p.setReal)([pv[name]], [value])
    if "theta_start" in pv:  # a bench proxy has no plant parameters: the bench has them
        p.setReal([pv["theta_start"]], [reference(0.0)[0]])
    p.enterInitializationMode()
    c.setupExperiment(startTime=0.0, stopTime=t_end)
    c.setInteger([cv["mode"]], [mode])
    c.enterInitializationMode()
    pout = [pv["theta_enc"], pv["p_m"], pv["theta"]]
    cin = [cv["theta_ref"], cv["theta_ref_der"], cv["theta"], cv["p_m"]]
    enc, pm, th = p.getReal(pout)
    c.setReal(cin, [*reference(0.0), enc, pm])
    c.exitInitializationMode()
    p.exitInitializationMode()
    n = int(round(t_end / h))
    T, Y, R, U, P = (np.empty(n + 1) for _ in range(5))
    T[0], Y[0], R[0], U[0], P[0] = 0.0, th, reference(0.0)[0], c.getReal([cv["u_v"]])[0], pm
    uv, pu = [cv["u_v"]], [pv["u_v"]]
    for k in range(n):
        t = k * h
        c.setReal(cin, [*reference(t), enc, pm])
        c.doStep(t, h)
        u = c.getReal(uv)[0]
        p.setReal(pu, [u])
        p.doStep(t, h)
        enc, pm, th = p.getReal(pout)
        T[k + 1], Y[k + 1], R[k + 1], U[k + 1], P[k + 1] = (k + 1) * h, th, reference((k + 1) * h)[0], u, pm
    c.freeInstance()
    p.freeInstance()
    return T, Y, R, U, P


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
