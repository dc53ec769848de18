"""The link between a proxy and its bench under network faults. Two network
namespaces joined by a veth pair stand for the two machines: the bench
(cosim bench, the plant FMU) in one, the proxy (HydraulicMuscleArmProxy,
driven open loop by a fixed valve command) and the fault relay (cosim relay,
a seeded user-space stand-in for a network emulator: this kernel has no
netem) in the other; every datagram between the proxy and the bench crosses
the relay and the veth pair. Each run is compared step by step with the
plant FMU in process driven by the same commands.

The proxy runs in a driver process inside its namespace: this file run as a
script (`python test_link_faults.py drive`, a JSON spec on standard input).
The namespaces need root; without it the tests are skipped."""
import json
import math
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import zipfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from packages import COSIM, DIST, Bench, platform_folder, library_suffix  # noqa: E402

PLANT = DIST / "HydraulicMuscleArm.fmu"
PROXY = DIST / "HydraulicMuscleArmProxy.fmu"
H = 1e-3
PROXY_IP, BENCH_IP = "10.77.0.1", "10.77.0.2"  # inside the namespaces only
BENCH_PORT, RELAY_PORT = 50400, 50500
IDLE = 0.5  # the bench and the relay stop by themselves after this long [s]
# The proxy's link parameters in the fault runs: a step waits at most 30 ms
# (three sends, 10 ms apart); max_lost high enough that 50 % loss does not
# end the run (the dead-bench case sets its own).
LINK = {"timeout": 0.03, "retries": 2, "max_lost": 25}
# No step waits longer than its timeout, but for the machine's scheduling
# (tens of milliseconds when it is loaded) [s].
SLACK = 0.1
# Duplication and reordering hold no step, but for such a stall longer than
# the timeout (seen once in a while on a loaded 2-core machine).
STALLS = 2


def commands(n):
    """The valve command of step k: 2 V at 2 Hz."""
    return [2.0 * math.sin(2 * math.pi * 2.0 * k * H) for k in range(n)]


# --- the driver: the proxy in its namespace ------------------------------------------------------------

def drive(spec):
    from fmpy import read_model_description
    from fmi2_ctypes import Instance, Library
    folder = pathlib.Path(tempfile.mkdtemp(prefix="proxy-"))
    try:
        with zipfile.ZipFile(PROXY) as z:
            z.extractall(folder)
        md = read_model_description(str(PROXY))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        lib = Library(folder / "binaries" / platform_folder() / f"HydraulicMuscleArmProxy{library_suffix()}")
        # Debug logging off: warnings and failed steps must reach the logger anyway.
        inst = Instance(lib, md.guid.encode(), resource=(folder / "resources").as_uri().encode(), logging=False)
        assert inst.c
        ints = {"bench_ip_a": 10, "bench_ip_b": 77, "bench_ip_c": 0, "bench_ip_d": 1, "bench_port": RELAY_PORT,
                "retries": spec["retries"], "max_lost": spec["max_lost"]}
        assert inst.set_integer([vr[k] for k in ints], list(ints.values())) == 0
        assert inst.set_real([vr["timeout"]], [spec["timeout"]]) == 0
        print("ready", flush=True)
        sys.stdin.readline()
        started = time.perf_counter()
        assert inst.setup() == 0 and inst.lib.fmi2EnterInitializationMode(inst.c) == 0
        init = inst.lib.fmi2ExitInitializationMode(inst.c)
        rows, t = [], 0.0
        for k, u in enumerate(spec["u"] if init == 0 else []):
            if k == spec.get("pause_at"):
                print("pause", flush=True)
                sys.stdin.readline()
            inst.set_real([vr["u_v"]], [u])
            before = time.perf_counter()
            status = inst.step(t, H)
            wall = time.perf_counter() - before
            t += H
            _, y = inst.get_real(outputs)
            _, (lost, stale) = inst.get_integer([vr["lost_packets"], vr["stale_replies"]])
            rows.append([status, wall, lost, stale, *y])
            if status >= 2:
                break
        result = {"init": init, "rows": rows, "messages": inst.messages, "wall": time.perf_counter() - started}
        inst.free()
        print(json.dumps(result), flush=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__" and sys.argv[1:] == ["drive"]:
    drive(json.loads(sys.stdin.readline()))
    sys.exit(0)

# --- the tests ------------------------------------------------------------------------------------------

import numpy as np  # noqa: E402
import pytest  # noqa: E402

FIGURES = []  # one row per run, printed at the end of the module


def ip(*args, check=True):
    r = subprocess.run(["ip", *args], capture_output=True, text=True, timeout=20)
    if check and r.returncode != 0:
        raise AssertionError(f"ip {' '.join(args)}: {r.stderr.strip()}")
    return r


class Namespaces:
    """The names of the proxy's and the bench's namespaces."""

    def __init__(self, proxy, bench):
        self.proxy, self.bench = proxy, bench


@pytest.fixture(scope="module")
def link(request):
    """Two namespaces joined by a veth pair, named after this process so
    that parallel runs do not clash; deleted at the end (their veth ends go
    with them)."""
    if not sys.platform.startswith("linux") or shutil.which("ip") is None:
        pytest.skip("network namespaces need Linux and iproute2's `ip`")
    pid = os.getpid()
    ns = Namespaces(f"mkp{pid}", f"mkb{pid}")
    made = []

    def remove():
        for name in made:
            for p in ip("netns", "pids", name, check=False).stdout.split():
                try:
                    os.kill(int(p), signal.SIGKILL)
                except (ProcessLookupError, ValueError):
                    pass
            ip("netns", "del", name, check=False)
        ip("link", "del", f"vp{pid}", check=False)  # only if it never reached its namespace
        if FIGURES:
            print("\n" + table())

    request.addfinalizer(remove)
    r = ip("netns", "add", ns.proxy, check=False)
    if r.returncode != 0:
        pytest.skip(f"cannot create a network namespace (`ip netns add` says: {r.stderr.strip()}); the link tests need root")
    made.append(ns.proxy)
    ip("netns", "add", ns.bench)
    made.append(ns.bench)
    a, b = f"vp{pid}", f"vb{pid}"
    r = ip("link", "add", a, "type", "veth", "peer", "name", b, check=False)
    if r.returncode != 0:
        pytest.skip(f"cannot create a veth pair (`ip link add` says: {r.stderr.strip()})")
    ip("link", "set", a, "netns", ns.proxy)
    ip("link", "set", b, "netns", ns.bench)
    for name, dev, addr in [(ns.proxy, a, PROXY_IP), (ns.bench, b, BENCH_IP)]:
        ip("-n", name, "addr", "add", f"{addr}/24", "dev", dev)
        ip("-n", name, "link", "set", dev, "up")
        ip("-n", name, "link", "set", "lo", "up")
    return ns


@pytest.fixture(scope="module")
def reference():
    """The plant FMU in process, driven by the same commands: outputs after
    each step, and a factory for a plant started afresh at step k."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(str(PLANT))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    folder = extract(str(PLANT))

    def run(u):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier="HydraulicMuscleArm", instanceName="ref")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        y, t = [], 0.0
        for x in u:
            fmu.setReal([vr["u_v"]], [x])
            fmu.doStep(t, H)
            t += H
            y.append(fmu.getReal(outputs))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(y)

    yield run(commands(1000)), run
    shutil.rmtree(folder, ignore_errors=True)


class Relay:
    """cosim relay in the proxy's namespace, in front of the bench."""

    def __init__(self, netns, *args, seed=1):
        self.proc = subprocess.Popen(["ip", "netns", "exec", netns, str(COSIM), "relay", "--listen", f"{PROXY_IP}:{RELAY_PORT}",
                                      "--to", f"{BENCH_IP}:{BENCH_PORT}", "--seed", str(seed), "--idle-exit", str(IDLE), *args],
                                     stderr=subprocess.PIPE, text=True)
        self.lines = [self.proc.stderr.readline()]
        assert "relay: on" in self.lines[0], self.lines[0] + self.proc.stderr.read()
        self._reader = threading.Thread(target=lambda: self.lines.extend(self.proc.stderr), daemon=True)
        self._reader.start()

    def counts(self, timeout=20):
        """{"to server": {...}, "to client": {...}} once it stopped by itself."""
        self.proc.wait(timeout=timeout)
        self._reader.join(timeout=5)
        text = "".join(self.lines)
        found = {d: {k: int(v) for k, v in re.findall(r"(\w+) (\d+)", rest)}
                 for d, rest in re.findall(r"relay: (to server|to client): (.*)", text)}
        assert set(found) == {"to server", "to client"}, text
        return found


def bench_counts(text):
    m = re.search(r"after (\d+) requests: (\d+) steps, (\d+) resent, (\d+) stale ignored; (\d+) sessions opened, (\d+) adopted, "
                  r"(\d+) refused; (\d+) catch-ups over ([\d.]+) s", text)
    assert m, text
    keys = ["requests", "steps", "resent", "stale", "sessions", "adopted", "refused", "caught_up"]
    c = {k: int(v) for k, v in zip(keys, m.groups()[:8])}
    c["caught_up_steps"] = round(float(m[9]) / H)
    return c


class Run:
    """One run of the driver against a bench behind the relay."""

    def __init__(self, ns, n, relay=(), bench=(), seed=1, pause_at=None, on_pause=None, **proxy):
        spec = {**LINK, **proxy, "u": commands(n), "pause_at": pause_at}
        self.proxy = spec
        driver = subprocess.Popen(["ip", "netns", "exec", ns.proxy, sys.executable, __file__, "drive"], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        watchdog = threading.Timer(60, driver.kill)  # every wait is bounded; this only guards the test itself
        watchdog.start()
        benches = []
        try:
            driver.stdin.write(json.dumps(spec) + "\n")
            driver.stdin.flush()
            assert driver.stdout.readline().strip() == "ready", driver.stderr.read()
            benches.append(Bench(PLANT, *bench, idle=IDLE, host=BENCH_IP, port=BENCH_PORT, netns=ns.bench))
            self.relay = Relay(ns.proxy, *relay, seed=seed)
            driver.stdin.write("go\n")
            driver.stdin.flush()
            if pause_at is not None:
                assert driver.stdout.readline().strip() == "pause", driver.stderr.read()
                benches.append(on_pause(benches[-1]))
                driver.stdin.write("go\n")
                driver.stdin.flush()
            line = driver.stdout.readline()
            assert line, driver.stderr.read()
            self.result = json.loads(line)
            driver.wait(timeout=20)
            self.driver_err = driver.stderr.read()
            self.relay_counts = self.relay.counts()
            self.bench_logs = [wait_or_kill(b) for b in benches]
        finally:
            watchdog.cancel()
            driver.kill()
            for b in benches:
                b.proc.kill()
        rows = self.result["rows"]
        self.status = [int(r[0]) for r in rows]
        self.step_wall = np.array([r[1] for r in rows])
        self.lost = rows[-1][2] if rows else 0
        self.stale = rows[-1][3] if rows else 0
        self.y = np.array([r[4:] for r in rows])
        self.messages = [tuple(m) for m in self.result["messages"]]

    def held(self):
        return self.status.count(1)


def wait_or_kill(bench):
    """A bench's log once it stopped by itself when idle; one the test
    stopped (SIGSTOP) is killed."""
    if getattr(bench, "stopped", False):
        bench.proc.send_signal(signal.SIGCONT)
        bench.stop()
    return bench.wait(timeout=20)


def exact(a, b):
    """Bit for bit up to rounding in the last digits: the same plant binary, the same commands."""
    return np.allclose(a, b, rtol=1e-12, atol=1e-12)


def check_run(run, ref, fault, unread=3):
    """What every fault run must show; its row of figures."""
    n = len(run.proxy["u"])
    assert run.result["init"] == 0, run.messages
    assert len(run.status) == n and set(run.status) <= {0, 1}, (run.status, run.messages)
    held = run.held()
    assert run.lost == held
    # Each held step logged its warning, with debug logging off.
    warnings = [m for (st, cat, m) in run.messages if st == 1]
    assert len(warnings) == held and all("holding the last values" in m for m in warnings), warnings[:3]
    ok = np.array(run.status) == 0
    held_at = np.flatnonzero(~ok)
    # A held step shows the last values.
    assert np.all(run.y[held_at[held_at > 0]] == run.y[held_at[held_at > 0] - 1])
    # Where steps were lost on the way to the bench, it caught up; each such
    # step is one the proxy held.
    r, b = run.relay_counts, bench_counts(run.bench_logs[0])
    assert b["steps"] + b["caught_up_steps"] == n + 1, b  # every step once, the opener included
    assert b["caught_up_steps"] <= held, (b, held)
    # No stale, duplicated or reordered reply was used: every OK step is the
    # plant's step, exactly, as long as the bench stepped as the plant in
    # process did (no catch-up); after a catch-up, until the first held step.
    first = held_at[0] if held else n
    upto = n if b["caught_up"] == 0 else first
    mask = ok[:upto]
    assert exact(run.y[:upto][mask], ref[:upto][mask]), np.max(np.abs(run.y[:upto][mask] - ref[:upto][mask]), axis=0)
    # The relay and the bench agree, and every reply that went on is the one
    # used, or counted as stale (but for a few still on the way at the end).
    assert b["requests"] == r["to server"]["sent"], (b, r)
    assert r["to client"]["received"] == b["steps"] + b["resent"], (b, r)
    used = 1 + int(ok.sum())
    assert 0 <= r["to client"]["sent"] - used - run.stale <= unread, (r, used, run.stale)
    theta = np.abs(run.y[ok, 0] - ref[:n][ok, 0])
    assert theta.size == 0 or theta.max() < 0.01  # rad: a catch-up integrates with the later command
    retransmissions = r["to server"]["received"] - 1 - n
    faults = "/".join(str(r["to server"][k] + r["to client"][k]) for k in ("lost", "duplicated", "reordered"))
    FIGURES.append([fault, n, faults, b["caught_up_steps"], held, retransmissions, run.stale,
                    float(theta.max()) if theta.size else 0.0, float(np.max(run.step_wall)), run.result["wall"]])
    return b, r


def table():
    lines = ["| fault | steps | datagrams lost/duplicated/reordered | steps lost | steps held | retransmissions | "
             "stale replies discarded | worst theta error [rad] | longest step [ms] | run [s] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for f, n, faults, lost, held, rt, stale, err, longest, wall in FIGURES:
        lines.append(f"| {f} | {n} | {faults} | {lost} | {held} | {rt} | {stale} | {err:.2g} | {longest * 1e3:.1f} "
                     f"| {wall:.1f} |")
    return "\n".join(lines)


@pytest.mark.parametrize("loss, n, seed", [(0.01, 1000, 1), (0.1, 1000, 2), (0.5, 500, 3)])
def test_loss(link, reference, loss, n, seed):
    ref, _ = reference
    run = Run(link, n, relay=["--loss", str(loss)], seed=seed)
    b, r = check_run(run, ref, f"loss {loss:.0%}")
    lost = r["to server"]["lost"] + r["to client"]["lost"]
    assert r["to server"]["duplicated"] == r["to client"]["duplicated"] == 0
    # One lost datagram never loses a step: each lost datagram (a request, or
    # the reply to one) is followed by a retransmission, except the third of
    # a step, which is then held. (A reply later than a third of the timeout,
    # on a loaded machine, makes a retransmission too, and its second reply
    # is stale.)
    retransmissions = r["to server"]["received"] - 1 - n
    assert 0 <= retransmissions + run.held() - lost - run.stale <= 1, (retransmissions, run.held(), lost, run.stale)
    if loss <= 0.1:
        assert run.held() <= 0.02 * n
    assert np.max(run.step_wall) < LINK["timeout"] + SLACK


def test_duplication(link, reference):
    ref, _ = reference
    run = Run(link, 1000, relay=["--duplicate", "0.2"], seed=4)
    b, r = check_run(run, ref, "duplicate 20 %")
    dup = r["to server"]["duplicated"] + r["to client"]["duplicated"]
    assert dup > 100
    # Duplicated requests are answered from the bench's cache, never stepped twice.
    assert b["resent"] >= r["to server"]["duplicated"] and b["steps"] == 1001
    assert run.held() <= STALLS and run.stale >= dup - 3


def test_reordering(link, reference):
    ref, _ = reference
    run = Run(link, 1000, relay=["--reorder", "0.1"], seed=5)
    b, r = check_run(run, ref, "reorder 10 %")
    reordered = r["to server"]["reordered"] + r["to client"]["reordered"]
    assert reordered > 50
    # A held-back datagram comes after the retransmission that released it:
    # the bench answers the second request from its cache, the proxy
    # discards the second reply (one retransmission may release two held-back
    # datagrams, a request and then its reply).
    assert run.held() <= STALLS
    assert b["resent"] - 3 <= run.stale <= b["resent"] and run.stale >= reordered / 2 - 3, (run.stale, b, r)


def test_jitter(link, reference):
    ref, _ = reference
    run = Run(link, 500, relay=["--jitter", "0..20"], seed=6)
    check_run(run, ref, "jitter 0-20 ms", unread=8)
    assert np.max(run.step_wall) < LINK["timeout"] + SLACK


@pytest.mark.parametrize("resume", [False, True])
def test_a_bench_restarted_mid_run(link, reference, resume):
    ref, fresh = reference

    def restart(bench):
        bench.stop()  # killed; a new process on the same port
        return Bench(PLANT, *(["--resume"] if resume else []), idle=IDLE, host=BENCH_IP, port=BENCH_PORT, netns=link.bench)

    n, k = 600, 300
    run = Run(link, n, pause_at=k, on_pause=restart, seed=7)
    assert run.status[:k] == [0] * k and exact(run.y[:k], ref[:k])
    new_bench = bench_counts(run.bench_logs[1])
    if not resume:
        # The new bench does not know the session: the step fails at once,
        # saying why and naming the bench's address.
        assert run.status[k:] == [3], run.status[k:]
        error = [m for (st, cat, m) in run.messages if st == 3][-1]
        assert "does not know this proxy's session" in error and "restarted?" in error, error
        assert f"{PROXY_IP}:{RELAY_PORT}" in error and "--resume" in error, error
        assert new_bench["refused"] >= 1 and new_bench["steps"] == 0
        return
    # With --resume the new bench adopts the session and goes on from its own
    # state: its plant starts again at step k.
    assert run.status == [0] * n
    assert new_bench["adopted"] == 1 and new_bench["sessions"] == 0 and new_bench["steps"] == n - k
    assert exact(run.y[k:], fresh(commands(n)[k:]))
    jump = float(np.max(np.abs(run.y[k:, 0] - ref[k:n, 0])))
    FIGURES.append(["bench restarted with --resume at step 300", n, "-", 0, 0, 0, 0, jump, float(np.max(run.step_wall)),
                    run.result["wall"]])


def test_a_bench_that_never_answers_discards_after_max_lost(link, reference):
    ref, _ = reference

    def hang(bench):
        bench.proc.send_signal(signal.SIGSTOP)  # alive, its port open, silent
        bench.stopped = True
        return bench

    n, k, max_lost, timeout = 200, 100, 5, 0.02
    run = Run(link, n, pause_at=k, on_pause=hang, max_lost=max_lost, timeout=timeout, seed=8)
    assert run.status[:k] == [0] * k and exact(run.y[:k], ref[:k])
    # Held four times, then fmi2Discard: exactly max_lost lost steps in a row,
    # each waiting no longer than its timeout.
    assert run.status[k:] == [1] * (max_lost - 1) + [2]
    assert np.all(run.step_wall[k:] < timeout + SLACK) and sum(run.step_wall[k:]) < 1.0
    assert np.all(run.y[k:] == run.y[k - 1])  # the last values held
    warnings = [m for (st, cat, m) in run.messages if st == 1]
    assert len(warnings) == max_lost - 1 and all("holding the last values" in m for m in warnings), warnings
    discard = [m for (st, cat, m) in run.messages if st == 2]
    assert len(discard) == 1 and f"max_lost = {max_lost}" in discard[0] and f"timeout {timeout} s" in discard[0], discard
    assert run.lost == max_lost
    FIGURES.append([f"bench silent from step {k} (max_lost {max_lost}, timeout {timeout * 1e3:.0f} ms)", len(run.status), "-",
                    "-", max_lost, "-", 0, 0.0, float(np.max(run.step_wall)), float(sum(run.step_wall[k:]))])
    r = run.relay_counts
    assert r["to server"]["received"] >= 1 + k + max_lost * (LINK["retries"] + 1)
