"""cosim meller robustness with a few plants (the 1000-plant campaign is
not for CI): the plants follow the stated distributions, every controller
sees the same plants, and the statistics of summary.csv and report.html
equal an independent computation with numpy from sweep.csv."""
import csv
import math
import re

import numpy as np
import pytest
from fmpy import read_model_description

from report_page import check_plot
from sweep_helpers import ROOT, cosim

RUNS = 10
# Thresholds low enough that some of the ten plants fail, so that the
# counts are tested on something.
FAIL_RMS, FAIL_OVERSHOOT = 1.5, 30.0


def test_the_campaign_s_statistics_are_numpy_s(tmp_path):
    out = tmp_path / "rb"
    done = cosim("meller", "robustness", "--runs", RUNS, "--seed", 3, "--threads", 2, "--out", out,
                 "--fail-rms", FAIL_RMS, "--fail-overshoot", FAIL_OVERSHOOT)
    with open(out / "sweep.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == RUNS and all(r["error [1]"] == "" for r in table)
    md = read_model_description(str(ROOT / "dist" / "HydraulicMuscleArm.fmu"))
    nominal = {v.name: float(v.start) for v in md.modelVariables if v.name in ("beta_e", "c_v")}
    for r in table:
        assert 0 <= float(r["plant.m_load [kg]"]) < 9.07
        assert 0.5 <= float(r["plant.beta_e [Pa]"]) / nominal["beta_e"] < 1.5
        assert 6.5e5 <= float(r["plant.p_s [Pa]"]) < 8.5e5
        assert 0.8 <= float(r["plant.c_v [m3/(s.V.Pa0.5)]"]) / nominal["c_v"] < 1.2
    with open(out / "summary.csv", newline="") as f:
        summary = list(csv.DictReader(f))
    html = (out / "report.html").read_text()
    metrics = {"settling": ("s", 1.0), "overshoot": ("%", 1.0), "magnitude_1Hz": ("dB", 1.0), "rms_1Hz": ("deg", 180 / math.pi)}
    p95 = {}
    for row in summary:
        c, m = row["controller [1]"], row["metric [1]"]
        unit, k = metrics[m]
        x = np.array([float(r[next(h for h in r if h.startswith(f"{c}.{m} "))] or "nan") for r in table])
        x = np.where(np.isnan(x), 15.0, x) if m == "settling" else x
        x = np.abs(x) * k if m == "magnitude_1Hz" else x * k
        # numpy's default percentile is the linear interpolation the Rust code states.
        for name, q in (("p5", 5), ("median", 50), ("p95", 95), ("q1", 25), ("q3", 75)):
            assert math.isclose(float(row[f"{name} [unit]"]), np.percentile(x, q), rel_tol=1e-8, abs_tol=1e-12), (c, m, name)
        assert math.isclose(float(row["mean [unit]"]), x.mean(), rel_tol=1e-8)
        assert math.isclose(float(row["sd [unit]"]), x.std(ddof=1), rel_tol=1e-8)
        assert math.isclose(float(row["spread p5-p95 [unit]"]), np.percentile(x, 95) - np.percentile(x, 5), rel_tol=1e-8, abs_tol=1e-12)
        assert int(row["n [1]"]) == RUNS and row["unit [1]"] == unit
        p95[(c, m)] = np.percentile(x, 95)
    # The verdict names, per metric, the controller with the lowest 95th percentile.
    labels = {"pi": "PI", "piff": "PI+FF", "pipff": "PI-P+FF"}
    titles = {"settling": "settling time 5 %", "overshoot": "overshoot", "magnitude_1Hz": "|magnitude| at 1 Hz", "rms_1Hz": "RMS error at 1 Hz"}
    for m, title in titles.items():
        best = min(labels, key=lambda c: p95[(c, m)])
        assert re.search(re.escape(f"{title}: {labels[best]} (") , done.stdout), (m, best)
    assert html.count("<img") == 2 and 'id="robustness"' in html
    for svg in out.glob("*.svg"):  # shown unscaled: no plot is wider than the page
        check_plot(svg.read_text(), 1.0, svg.name)
    check_the_tail(out, table, done.stdout, labels)


def check_the_tail(out, table, stdout, labels):
    """Failures past the thresholds, the worst five and the magnitude split,
    recomputed from sweep.csv with numpy."""
    col = lambda c, m: np.array([float(r[next(h for h in r if h.startswith(f"{c}.{m} "))] or "nan") for r in table])
    with open(out / "worst.csv", newline="") as f:
        worst = list(csv.DictReader(f))
    points = np.array([int(r["point [1]"]) for r in table])
    total = 0
    for c, label in labels.items():
        rms, over, mag = np.degrees(col(c, "rms_1Hz")), col(c, "overshoot"), col(c, "magnitude_1Hz")
        fails = int(np.sum((rms > FAIL_RMS) | (over > FAIL_OVERSHOOT) | np.isnan(rms)))
        total += fails
        assert re.search(rf"\n  {re.escape(label)} +{fails} of {RUNS} ", stdout), (label, fails, stdout[-3000:])
        assert f"attenuated on {int(np.sum(mag < 0))} plants" in stdout.split(f"\n  {label} ", 1)[1].split("\n", 1)[0]
        order = points[np.argsort(-rms, kind="stable")][:5]
        mine = [r for r in worst if r["controller [1]"] == label]
        assert [int(r["point [1]"]) for r in mine] == list(order), (label, mine, order)
        assert [float(r["rms_1Hz [deg]"]) for r in mine] == pytest.approx(sorted(rms, reverse=True)[:5], rel=1e-3)
    assert total > 0, "the thresholds should make some plants fail"
