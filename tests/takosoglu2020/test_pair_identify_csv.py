"""`cosim takosoglu identify --csv`: a step response recorded elsewhere (here
by the FirstOrderDeadTime FMU in fmpy, with k, T, T0 known) goes in as a
CSV with units, and both fits give back the model that made it."""
import math
import re
import subprocess

import pytest

from packages import COSIM

TRUE = {"k": -2.2, "T": 0.64, "T0": 0.11}  # rad/V, s, s: near the paper's pair
DEG = math.pi / 180
LINE = re.compile(r"^\s+(?P<method>tangent at the inflection point|least squares)\s+k\s+(?P<k>\S+) deg/V\s+T\s+(?P<T>\S+) s\s+T0\s+(?P<T0>\S+) s")


def record(fopdt, path, angle_unit):
    fmu = fopdt.slave("fopdt")
    fmu.setupExperiment(startTime=0.0)
    vr = fopdt.vr
    fmu.setReal([vr[k] for k in ("k", "T", "T0", "u0", "y0")], [TRUE["k"], TRUE["T"], TRUE["T0"], 5.0, 0.3])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    h, scale = 1e-3, (1.0 if angle_unit == "rad" else 1 / DEG)
    lines = [f"time [s],u [V],phi [{angle_unit}]"]
    for k in range(11001):
        t = k * h
        u = 4.9 if t >= 1.0 - 1e-12 else 5.0
        fmu.setReal([vr["u"]], [u])
        lines.append(f"{t:.3f},{u},{fmu.getReal([vr['y']])[0] * scale!r}")
        fmu.doStep(t, h)
    fmu.freeInstance()
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("angle_unit", ["rad", "deg"])
def test_both_fits_recover_the_first_order_dead_time_fmu(fopdt, tmp_path, angle_unit):
    csv = tmp_path / "step.csv"
    record(fopdt, csv, angle_unit)
    r = subprocess.run([str(COSIM), "takosoglu", "identify", "--csv", str(csv)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    fits = {m["method"]: m for m in map(LINE.match, r.stdout.splitlines()) if m}
    assert set(fits) == {"tangent at the inflection point", "least squares"}, r.stdout
    for method, rel in (("tangent at the inflection point", 0.02), ("least squares", 1e-3)):
        m = fits[method]
        assert float(m["k"]) == pytest.approx(TRUE["k"] / DEG, rel=rel), (method, m["k"])
        assert float(m["T"]) == pytest.approx(TRUE["T"], rel=rel), (method, m["T"])
        assert float(m["T0"]) == pytest.approx(TRUE["T0"], rel=rel), (method, m["T0"])


def test_a_csv_without_units_is_refused_with_the_column_named(tmp_path):
    csv = tmp_path / "bad.csv"
    csv.write_text("time [s],u [V],phi [mm]\n0,5,0\n0.001,4.9,0\n")
    r = subprocess.run([str(COSIM), "takosoglu", "identify", "--csv", str(csv)], capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    assert "phi" in r.stderr and "mm" in r.stderr, r.stderr


def fits_of(stdout):
    return {m["method"]: (m["k"], m["T"], m["T0"]) for m in map(LINE.match, stdout.splitlines()) if m}


def test_a_bench_behind_the_proxy_identifies_like_the_plant_itself():
    """Hardware in the loop: the identification through the proxy FMU, the
    plant answering in a bench process over UDP, prints what the plant FMU
    gives in-process (its defaults are the P-CAL set)."""
    from packages import DIST, Bench
    direct = subprocess.run([str(COSIM), "takosoglu", "identify", "--dist", str(DIST), "--set", "P-CAL"],
                            capture_output=True, text=True, timeout=60)
    assert direct.returncode == 0, direct.stderr
    bench = Bench(DIST / "PneumaticMusclePair.fmu")
    try:
        hil = subprocess.run([str(COSIM), "takosoglu", "identify", "--fmu", str(DIST / "PneumaticMusclePairProxy.fmu"),
                              "--param", f"bench_port={bench.port}"], capture_output=True, text=True, timeout=120)
    finally:
        bench.stop()
    assert hil.returncode == 0, hil.stderr
    assert fits_of(hil.stdout) == fits_of(direct.stdout)
    assert len(fits_of(hil.stdout)) == 2


def test_a_least_squares_fit_on_its_bound_is_named():
    """P-NOM has almost no dead time: its least-squares T0 stops on the
    bound 0, which the command says on one warning line; P-CAL's does not."""
    from packages import DIST
    nom = subprocess.run([str(COSIM), "takosoglu", "identify", "--dist", str(DIST), "--set", "P-NOM"],
                         capture_output=True, text=True, timeout=60)
    assert nom.returncode == 0, nom.stderr
    warnings = [l for l in nom.stderr.splitlines() if l.startswith("cosim: warning: ")]
    assert len(warnings) == 1 and "the least-squares FOPDT ended on the bound of T0 = 0 s" in warnings[0], nom.stderr
    cal = subprocess.run([str(COSIM), "takosoglu", "identify", "--dist", str(DIST), "--set", "P-CAL"],
                         capture_output=True, text=True, timeout=60)
    assert cal.returncode == 0 and "warning" not in cal.stderr, cal.stderr
