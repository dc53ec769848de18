"""Driving the robot's FMUs from Python with fmpy: instances with
parameters, a plant run with held inputs, and the closed loop (path
generator, controller, plant in Gauss-Seidel order at 1 ms)."""
import numpy as np

from packages import set_by_name

PLANT_OUT = ["q1", "q2", "dq1", "dq2", "q1_enc", "q2_enc", "p1", "p2", "p3", "p4", "F1", "F2", "F3", "F4",
             "x_tcp", "y_tcp", "tau1", "tau2"]
CONTROLLER_OUT = ["u1", "u2", "u3", "u4", "tau1_d", "tau2_d", "p1_d", "p2_d", "p3_d", "p4_d", "p_mean1", "p_mean2",
                  "dq1_est", "dq2_est"]
PATH_OUT = ["q1_ref", "q2_ref", "dq1_ref", "dq2_ref", "ddq1_ref", "ddq2_ref", "x_ref", "y_ref"]


def start(pkg, values=None, name="fmu"):
    """An initialized fmpy instance of `pkg` with `values` set by name."""
    fmu = pkg.slave(name)
    fmu.setupExperiment(startTime=0.0)
    set_by_name(fmu, pkg, values or {})
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def run_plant(pkg, values, inputs, t_end, h, hold=None):
    """Steps the plant with communication step h to t_end. `inputs(t)` gives
    {name: value}, set at every `hold` (default h). Returns (t, {output: array}),
    sampled at every hold point and at the end."""
    fmu = start(pkg, values, "plant")
    vr = pkg.vr
    hold = hold or h
    per = int(round(hold / h))
    n = int(round(t_end / h))
    out_vr = [vr[x] for x in PLANT_OUT]
    names = None
    times, rows = [], []
    for k in range(n + 1):
        t = k * h
        if k % per == 0 or k == n:
            times.append(t)
            rows.append(fmu.getReal(out_vr))
        if k == n:
            break
        if k % per == 0:
            u = inputs(t)
            if names is None:
                names = list(u)
                in_vr = [vr[x] for x in names]
            fmu.setReal(in_vr, [u[x] for x in names])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    fmu.terminate()
    fmu.freeInstance()
    rows = np.array(rows)
    return np.array(times), {name: rows[:, i] for i, name in enumerate(PLANT_OUT)}


def closed_loop(robot, controller, path, t_end, plant_values=None, controller_values=None, path_values=None,
                tau_ext=None, h=1e-3):
    """Path generator, controller and plant at communication step h,
    Gauss-Seidel in the order controller, plant, path (so that the
    controller samples the reference and the measurement of t_k). The
    controller measures the encoders. Returns (t, {name: array}) of every
    output of the three FMUs at every step's start."""
    p = start(robot, plant_values, "plant")
    c = start(controller, controller_values, "controller")
    g = start(path, path_values, "path")
    pv, cv, gv = robot.vr, controller.vr, path.vr
    meas_vr = [pv[x] for x in PLANT_OUT]
    ref_vr = [gv[x] for x in PATH_OUT]
    c_in = [cv[x] for x in ["q1_ref", "q2_ref", "dq1_ref", "dq2_ref", "ddq1_ref", "ddq2_ref", "q1", "q2",
                            "p1", "p2", "p3", "p4"]]
    c_out = [cv[x] for x in CONTROLLER_OUT]
    u_vr = [pv[x] for x in ["u1", "u2", "u3", "u4"]]
    tau_vr = [pv["tau_ext1"], pv["tau_ext2"]]
    n = int(round(t_end / h))
    rows = []
    for k in range(n):
        t = k * h
        y = dict(zip(PLANT_OUT, p.getReal(meas_vr)))
        r = g.getReal(ref_vr)
        c.setReal(c_in, list(r[:6]) + [y["q1_enc"], y["q2_enc"], y["p1"], y["p2"], y["p3"], y["p4"]])
        c.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        u = c.getReal(c_out)
        p.setReal(u_vr, u[:4])
        if tau_ext is not None:
            p.setReal(tau_vr, list(tau_ext(t)))
        p.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        g.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append([t] + [y[x] for x in PLANT_OUT] + list(u) + list(r))
    for f in (p, c, g):
        f.terminate()
        f.freeInstance()
    rows = np.array(rows)
    names = ["t"] + PLANT_OUT + CONTROLLER_OUT + PATH_OUT
    return rows[:, 0], {name: rows[:, i] for i, name in enumerate(names)}
