"""Simulated minutes at 1 kHz with fmpy as the master: no error, no drift,
no growth in memory. The test command runs 12 minutes (the state after 6
minutes against the end); the soak of a whole hour is its own command:
MCKIBBEN_SOAK_MINUTES=60 .venv/bin/python -m pytest tests/meller2018/test_reliability.py"""
import math
import os
import resource

from fmpy_master import DEG


def test_minutes_at_1khz_in_fmpy(controller, plant):
    c, p = controller.slave("c"), plant.slave("p")
    cv, pv = controller.vr, plant.vr
    f = 0.25
    ref = lambda t: (-10 * DEG + 5 * DEG * math.sin(2 * math.pi * f * t), 5 * DEG * 2 * math.pi * f * math.cos(2 * math.pi * f * t))
    p.setupExperiment(startTime=0.0)  # no stop time, as some masters do
    p.setReal([pv["theta_start"]], [-10 * DEG])
    p.enterInitializationMode()
    c.setupExperiment(startTime=0.0)
    c.setInteger([cv["mode"]], [3])
    c.enterInitializationMode()
    pout, cin, uv, pu = [pv["theta_enc"], pv["p_m"], pv["theta"]], [cv[n] for n in ("theta_ref", "theta_ref_der", "theta", "p_m")], [cv["u_v"]], [pv["u_v"]]
    enc, pm, th = p.getReal(pout)
    c.setReal(cin, [*ref(0.0), enc, pm])
    c.exitInitializationMode()
    p.exitInitializationMode()
    minutes = int(os.environ.get("MCKIBBEN_SOAK_MINUTES", "12"))
    assert minutes >= 7, "the soak compares the state after 6 minutes with its last 16 s"
    h, n = 1e-3, minutes * 60_000
    early, late = {}, {}
    rss_6min = None
    for k in range(n):
        t = k * h
        c.setReal(cin, [*ref(t), enc, pm])
        c.doStep(t, h)
        p.setReal(pu, c.getReal(uv))
        p.doStep(t, h)
        enc, pm, th = p.getReal(pout)
        if 344_000 <= k + 1 <= 360_000 and (k + 1) % 1000 == 0:
            early[(k + 1) % 4000] = th
        if k + 1 >= n - 16_000 and (k + 1) % 1000 == 0:
            late[(k + 1) % 4000] = th
        if k + 1 == 360_000:
            rss_6min = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    rss_end = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    last_time = p.getRealStatus(2)  # fmi2LastSuccessfulTime
    c.terminate()
    p.terminate()
    c.freeInstance()
    p.freeInstance()
    # Periodic steady state: the last 16 s of the hour equal those after 6 minutes.
    assert set(early) == set(late)
    for phase in early:
        assert abs(late[phase] - early[phase]) < 1e-6, phase
    # Peak resident memory did not grow over the remaining minutes (KiB).
    assert rss_end - rss_6min < 4096, (rss_6min, rss_end)
    # The plant's own clock agrees with the master's after n steps.
    assert abs(last_time - n * h) < 1e-6
