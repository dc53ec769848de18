"""Hardware in the loop: the controller FMU with the HydraulicMuscleArmProxy
FMU, whose steps a bench emulator (cosim bench, the plant FMU in its own
process) answers over UDP on loopback; lost replies and their
retransmission; a dead bench; the controller alone in real time. The link
under network faults is tests/common/test_link_faults.py."""
import math
import socket
import subprocess
import time

import numpy as np
import pytest

from packages import COSIM, DIST, Bench, free_port
from fmpy_master import closed_loop, eq9, step_metrics

PLANT_FMU = DIST / "HydraulicMuscleArm.fmu"

class PointedProxy:
    """The proxy package with the bench's port applied to every instance."""

    def __init__(self, pkg, port, **params):
        self.pkg, self.port, self.params = pkg, port, params
        self.vr, self.md, self.path, self.variables = pkg.vr, pkg.md, pkg.path, pkg.variables

    def slave(self, name):
        fmu = self.pkg.slave(name)
        fmu.setInteger([self.vr["bench_port"]], [self.port])
        for k, v in self.params.items():
            (fmu.setInteger if isinstance(v, int) else fmu.setReal)([self.vr[k]], [v])
        return fmu


def test_closed_loop_over_udp_equals_in_process(controller, plant, proxy):
    # In process.
    T0, Y0, R0, U0, _ = closed_loop(controller, plant, 3, eq9, 20.0)
    # The same, with the plant in the bench process (lockstep: no transport delay).
    bench = Bench(PLANT_FMU, "--param", "theta_start=-15deg")
    try:
        T1, Y1, R1, U1, _ = closed_loop(controller, PointedProxy(proxy, bench.port), 3, eq9, 20.0)
    finally:
        bench.stop()
    assert np.max(np.abs(Y1 - Y0)) < 1e-12
    assert step_metrics(T1, Y1) == pytest.approx(step_metrics(T0, Y0), rel=1e-9)


def drop_run(proxy, timeout, **params):
    """1000 steps against a bench that drops every 100th reply datagram:
    (lost_packets, stale_replies, steps whose theta did not change).

    The timeout is far above any scheduling stall of a loaded machine (tens
    of milliseconds; a 20 ms timeout once lost a step in CI), so only the
    dropped datagrams decide the counts. It costs time only where a reply is
    dropped: the whole timeout without retransmission, a third of it with
    the default two."""
    bench = Bench(PLANT_FMU, "--drop-every", "100")
    try:
        fmu = PointedProxy(proxy, bench.port, timeout=timeout, **params).slave("p")
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        vr = proxy.vr
        held = 0
        prev = fmu.getReal([vr["theta"]])[0]
        for k in range(1000):
            fmu.setReal([vr["u_v"]], [0.5 * math.sin(2 * math.pi * k * 1e-3)])
            fmu.doStep(k * 1e-3, 1e-3)
            th = fmu.getReal([vr["theta"]])[0]
            held += th == prev
            prev = th
        lost, stale = fmu.getInteger([vr["lost_packets"], vr["stale_replies"]])
        fmu.freeInstance()
    finally:
        bench.stop()
    return lost, stale, held


def test_lost_replies_are_held_counted_and_logged(controller, proxy):
    # Without retransmission: the first request (initialization) is reply 1;
    # every 100th reply is dropped, and its step is lost.
    lost, stale, held = drop_run(proxy, 0.25, retries=0)
    assert lost == 10 and stale == 0
    assert held >= lost
    # With the default two retransmissions the bench sends the dropped reply
    # again, a third of the timeout later: no step is lost.
    lost, stale, held = drop_run(proxy, 0.6)
    assert lost == 0


def test_a_dead_bench_gives_an_error_after_max_lost_and_never_hangs(proxy, new_raw):
    port = free_port()  # nobody listens there
    inst = new_raw(proxy)
    vr = proxy.vr
    assert inst.set_integer([vr["bench_port"], vr["max_lost"]], [port, 3]) == 0
    assert inst.set_real([vr["timeout"]], [0.05]) == 0
    assert inst.setup() == 0
    assert inst.lib.fmi2EnterInitializationMode(inst.c) == 0
    start = time.time()
    assert inst.lib.fmi2ExitInitializationMode(inst.c) == 3  # the bench does not answer
    assert "did not answer within 0.05 s" in inst.errors()[0]
    assert time.time() - start < 5


def test_a_bench_that_stops_answering(proxy, new_raw):
    bench = Bench(PLANT_FMU)
    inst = new_raw(proxy)  # debug logging off: warnings and the discard are logged anyway
    vr = proxy.vr
    assert inst.set_integer([vr["bench_port"], vr["max_lost"]], [bench.port, 3]) == 0
    assert inst.set_real([vr["timeout"]], [0.05]) == 0
    inst.init()
    assert inst.step(0.0, 1e-3) == 0
    bench.stop()
    start = time.time()
    statuses = [inst.step(k * 1e-3, 1e-3) for k in (1, 2, 3)]
    assert statuses == [1, 1, 2]  # warning, warning, discard
    assert time.time() - start < 5
    warnings = [m for (st, cat, m) in inst.messages if st == 1]
    assert len(warnings) == 2 and all("holding the last values" in m for m in warnings), warnings
    discards = [m for (st, cat, m) in inst.messages if st == 2]
    assert len(discards) == 1 and "did not answer 3 times in a row" in discards[0], discards
    assert "max_lost = 3" in discards[0] and "timeout 0.05 s" in discards[0], discards


def test_controller_alone_in_real_time(tmp_path):
    r = subprocess.run([str(COSIM), "run", "--fmu", f"c={DIST / 'MuscleArmController.fmu'}",
                        "--param", "c.mode=3", "--sine", "c.theta_ref=-0.17,0.087,1", "--log", "c.u_v",
                        "--stop", "2", "--realtime", "--out", str(tmp_path / "rt.csv")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "real time: 2000 steps" in r.stderr and "doStep of c: median" in r.stderr and "overruns" in r.stderr
    rows = (tmp_path / "rt.csv").read_text().splitlines()
    assert len(rows) == 2002
