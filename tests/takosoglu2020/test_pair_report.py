"""report.html of `cosim takosoglu` in the headless browser: it loads
offline, shows its seven plots, every table equals its CSV file cell for
cell, and it names the FMUs it ran."""
import csv

import golden
import hysteresis_loop

from report_page import images, open_offline, table

TABLES = ["identification", "ziegler-nichols", "regulator-tuning", "blackbox", "indices", "step-response", "limit-cycles"]


def test_the_report_shows_every_plot_and_the_csv_tables(study, browser):
    out, stdout, wall = study
    open_offline(browser, out / "report.html")
    shown = images(browser)
    assert len(shown) == 7, shown
    for alt, complete, natural, w, h in shown:
        assert complete and natural > 0 and w > 100 and h > 100, (alt, natural, w, h)
    for name in TABLES:
        with open(out / f"{name.replace('-', '_')}.csv") as f:
            rows = list(csv.reader(f))
        # An index that does not apply is n/a on the page, empty in the CSV.
        page = table(browser, f"#{name}")
        assert [len(r) for r in page] == [len(r) for r in rows], name
        assert all(p == c or (c == "" and p == "n/a") for pr, cr in zip(page, rows) for p, c in zip(pr, cr)), name
        if name == "indices":
            assert any(p == "n/a" for r in page for p in r), "the regulators' u range is n/a"
    fmus = table(browser, "#fmus")
    assert {r[1] for r in fmus[1:]} == {"PneumaticPairController", "PneumaticMusclePair", "FirstOrderDeadTime"}
    assert all(r[5] == f"{r[1]}.fmu" for r in fmus[1:]), "the file's name, no path of the machine"
    assert all(len(r[3]) == 38 and r[3].startswith("{") for r in fmus[1:])
    plant = {r[0]: r for r in table(browser, "#plant-parameters")[1:]}
    assert plant["g_v"][3] == "P-CAL" and float(plant["g_v"][1]) > 0
    w = hysteresis_loop.check(out, stdout, "p1 - p2", "phi", 180 / 3.141592653589793, "deg")
    print(f"\ncosim takosoglu: {wall:.2f} s (a figure, not a check: timing belongs in the benchmarks); loop widths [deg] {w}")


def test_the_study_csvs_are_the_recorded_bytes(study):
    """Every CSV of `cosim takosoglu` is byte for byte the recorded one
    (tests/golden/study-csv.sha256)."""
    golden.assert_same(study[0], "takosoglu")
