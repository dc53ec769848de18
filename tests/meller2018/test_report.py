"""report.html of the main job, opened in a real headless browser
(Debian's chromium through chromedriver): the page loads without console
errors and without fetching anything from outside the file, every plot
renders with a non-zero size, and its tables hold the numbers of the
metrics CSV files."""
import csv

import pytest

import golden
import hysteresis_loop

from report_page import images, open_offline, table


def test_the_report_loads_offline_with_every_plot_and_the_csv_numbers(rust_suite, browser):
    step, freq, stdout, out = rust_suite
    report = out / "report.html"
    open_offline(browser, report)
    shown_images = images(browser)
    assert len(shown_images) == 6, shown_images
    for alt, complete, natural, w, h in shown_images:
        assert complete and natural > 0 and w > 100 and h > 100, (alt, natural, w, h)
    # The step metrics table equals step_metrics.csv, cell for cell.
    with open(out / "step_metrics.csv") as f:
        rows = list(csv.reader(f))
    shown = table(browser, "#step-metrics")
    assert shown[0][1:] == [h.split(" [")[0] for h in rows[0][1:]]
    assert shown[1:] == rows[1:]
    # Table 2: ours beside the paper's.
    t2 = table(browser, "#table2")
    assert t2[0][:4] == ["metric", "PI", "paper", "difference"]
    assert t2[1][1] == step["pi"]["rise_0_100"] and t2[1][2] == "0.88"
    # Every frequency-response row, per controller.
    with open(out / "frequency_response.csv") as f:
        freq_rows = list(csv.reader(f))[1:]
    for key in ("pi", "piff", "pipff"):
        shown = [r[:5] for r in table(browser, f"#frequency-{key}")[1:]]
        assert shown == [r[1:] for r in freq_rows if r[0] == key]
    # The disturbance rejection beside the paper's ratings, as in disturbance.csv.
    with open(out / "disturbance.csv") as f:
        dist_rows = list(csv.reader(f))[1:]
    shown = table(browser, "#disturbance")
    assert [r[1:5] for r in shown[1:]] == [r[1:5] for r in dist_rows]
    assert [r[5] for r in shown[1:]] == ["fair", "fair", "good"]
    # The muscles' hysteresis loop: the printed widths are those of the CSV.
    w = hysteresis_loop.check(out, stdout, "theta", "p_m", 1e-5, "bar", min_ratio=2.0)  # tau_c makes a loop too
    print(f"\nMeller loop widths [bar]: {w}")
    # Parameters, gains and the FMUs with their GUIDs.
    fmus = table(browser, "#fmus")
    assert {r[1] for r in fmus[1:]} == {"MuscleArmController", "HydraulicMuscleArm"}
    assert all(len(r[3]) == 38 and r[3].startswith("{") for r in fmus[1:])
    plant = {r[0]: r for r in table(browser, "#plant-parameters")[1:]}
    # The set lists every physical parameter; the FMU's own ones keep their defaults.
    assert plant["p_s"][2] == "bar" and plant["p_s"][3] == "M-CAL"
    assert plant["enc_counts"][3] == "FMU default"
    assert plant["beta_e"][3] == "M-CAL" and float(plant["beta_e"][1]) > 0
    assert "cosim" in browser.find_element("css selector", "p.note").text


def test_the_study_csvs_are_the_recorded_bytes(rust_suite):
    """Every CSV of `cosim meller` is byte for byte the recorded one
    (tests/golden/study-csv.sha256): the master's speed-ups change nothing."""
    golden.assert_same(rust_suite[3], "meller")


def test_the_frequency_verdicts_follow_from_the_csv(rust_suite, browser):
    """Each of the paper's statements on the frequency responses is judged
    again here from frequency_response.csv, with the criteria the table
    prints; the table's verdicts must agree."""
    _, _, _, out = rust_suite
    open_offline(browser, out / "report.html")
    with open(out / "frequency_response.csv") as f:
        rows = list(csv.DictReader(f))
    by = {k: sorted(((float(r["frequency [Hz]"]), float(r["magnitude [dB]"]), -float(r["phase [deg]"]),
                      float(r["rms_error [deg]"])) for r in rows if r["controller"] == k)) for k in ("pi", "piff", "pipff")}

    def at(k, hz):
        return next(p for p in by[k] if abs(p[0] - hz) < 1e-9)

    pi, ff, pp = by["pi"], by["piff"], by["pipff"]
    crossing = next(a[0] + (b[0] - a[0]) * (-3 - a[1]) / (b[1] - a[1]) for a, b in zip(pi, pi[1:]) if a[1] > -3 >= b[1])
    mean = lambda ps: sum(abs(p[1]) for p in ps) / len(ps)
    expected = [
        0.25 <= crossing <= 0.5,
        abs(at("pi", 1.0)[1] + 11) <= 3,
        abs(at("pi", 0.25)[2] - 67) <= 15,
        any(p[3] > 4 for p in pi if p[0] <= 1),
        all(abs(p[1]) <= 3 for p in ff),
        all(p[2] < 20 for p in ff),
        2 * sum(p[3] < 1 for p in ff) > len(ff),
        all(abs(p[1]) <= 3 for p in pp),
        mean(pp) < mean(ff),
        2 * sum(p[3] < 1 for p in pp) > len(pp),
    ]
    shown = table(browser, "#frequency-verdicts")
    assert shown[0] == ["controller", "paper", "ours", "criterion", "verdict"]
    assert [r[4] for r in shown[1:]] == ["reproduced" if e else "not reproduced" for e in expected]
    assert [r[0] for r in shown[1:]] == ["PI"] * 4 + ["PI+FF"] * 3 + ["PI-P+FF"] * 3


def test_table2_shows_the_10_90_rise_and_how_far_the_first_swing_gets(rust_suite, browser):
    """The two rows the paper lacks: the 10-90 % rise time, equal to
    step_metrics.csv, and the first swing's peak recomputed from each run's
    trace; where it stays below 100 % while a 0-100 % rise time exists, the
    table says that rise was reached only on a later swing."""
    step, _, _, out = rust_suite
    open_offline(browser, out / "report.html")
    t2 = table(browser, "#table2")
    rise, swing = t2[-2], t2[-1]
    assert rise[0].startswith("rise time 10-90 %") and swing[0].startswith("first swing peak")
    for i, key in enumerate(("pi", "piff", "pipff")):
        assert rise[1 + 3 * i] == step[key]["rise_10_90"]
        with open(out / f"{key}_step.csv") as f:
            rows = list(csv.DictReader(f))
        t = [float(r["time [s]"]) for r in rows]
        y = [float(r["theta [rad]"]) for r in rows]
        lo, hi = y[0], -5 * 3.141592653589793 / 180
        frac = [(v - lo) / (hi - lo) for v in y]
        peak = next(100 * frac[k] for k in range(1, len(y) - 1)
                    if t[k] >= 5.0 and frac[k] > 0.5 and y[k] >= y[k - 1] and y[k] > y[k + 1])
        # The trace CSVs keep every 10th sample: the peak may fall between.
        assert float(swing[1 + 3 * i]) == pytest.approx(peak, abs=0.5), key
        later = float(swing[1 + 3 * i]) < 100 and step[key]["rise_0_100"] != ""
        assert swing[3 + 3 * i] == ("0-100 % only on a later swing" if later else "n/a"), key
        if later:
            assert t2[1][3 + 3 * i].endswith("not comparable: a later swing"), key
