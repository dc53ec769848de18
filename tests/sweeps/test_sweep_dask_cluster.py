"""The README's Dask section as a user copies it: its three commands (a
scheduler, two worker processes, the client) read from the README itself
and run on 127.0.0.1 as separate processes, with only the address, the
port, the output file and a small sweep put in. The table equals the local
cosim sweep byte for byte."""
import os
import re
import shlex
import signal
import socket
import subprocess
import time

from sweep_helpers import ROOT, SMALL, cosim


def readme_commands():
    """The scheduler, worker and client commands of the README's Dask block:
    [(environment, argv)] with the continuation lines joined."""
    text = (ROOT / "README.md").read_text()
    block = next(b for b in re.findall(r"```\n(.*?)```", text, re.S) if "dask scheduler" in b)
    lines = [line for line in block.replace("\\\n", " ").splitlines() if line.strip() and not line.startswith("#")]
    commands = []
    for line in lines:
        words = shlex.split(line)
        env = dict(w.split("=", 1) for w in words if re.fullmatch(r"[A-Z_]+=\S+", w))
        commands.append((env, [w for w in words if not re.fullmatch(r"[A-Z_]+=\S+", w)]))
    assert [c[1][1] for c in commands[:2]] == ["scheduler", "worker"] and "mckibben_sweep" in commands[2][1], commands
    return commands


def start(env, argv):
    full = {**os.environ, **{k: str(ROOT / v) if k == "PYTHONPATH" else v for k, v in env.items()}}
    return subprocess.Popen(argv, cwd=ROOT, env=full, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def free_tcp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_port(port, seconds=60):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                return
        except OSError:
            time.sleep(0.2)
    raise AssertionError(f"no scheduler on port {port} after {seconds} s")


def test_the_readme_cluster_commands_give_the_local_table(tmp_path):
    (s_env, scheduler), (w_env, worker), (c_env, client) = readme_commands()
    port = free_tcp_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = [w.replace("8786", str(port)) for w in scheduler] + ["--host", "127.0.0.1", "--no-dashboard"]
    worker = [w.replace("tcp://SCHEDULER:8786", address) for w in worker] + ["--no-dashboard"]
    # The client with its sweep replaced by a small one and the table in tmp_path.
    cut = client.index("--")
    client = [w.replace("tcp://SCHEDULER:8786", address).replace("sweep.csv", str(tmp_path / "sweep.csv")) for w in client[:cut]]
    args = [*SMALL, "--runs", "20", "--seed", "5"]
    client += ["--chunk", "6", "--", *args]
    processes = []
    try:
        processes.append(start(s_env, scheduler))
        wait_for_port(port)
        processes.append(start(w_env, worker))
        done = subprocess.run(client, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT / c_env["PYTHONPATH"])},
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr[-3000:]
    finally:
        for p in processes:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for p in processes:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
    local = cosim("sweep", *args, "--threads", "2", "--quiet").stdout
    assert (tmp_path / "sweep.csv").read_text() == local
    assert len(local.splitlines()) == 21
