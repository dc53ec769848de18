"""report.html of `cosim hildebrandt`, opened in the headless browser (the
shared fixture): it loads offline without console errors, every plot
renders with a non-zero size, its tables hold the numbers of the CSV
files, it names the FMUs and the parameter set it ran, and it states the
wall time that timing.csv records."""
import csv

import golden
import hysteresis_loop

import unit_csv
from report_page import images, open_offline, table

PLOTS = 7  # plots::FILES and the hysteresis loop
TABLES = ["torque-bandwidth", "tracking", "modelling", "stiffness", "torque-frequency-response"]


def test_the_report_shows_every_plot_and_the_csv_tables(robot_study, browser):
    out, stdout, _ = robot_study
    open_offline(browser, out / "report.html")
    shown = images(browser)
    assert len(shown) == PLOTS, shown
    for alt, complete, natural, w, h in shown:
        assert complete and natural > 0 and w > 100 and h > 100, (alt, natural, w, h)
    for name in TABLES:
        with open(out / f"{name.replace('-', '_')}.csv") as f:
            rows = list(csv.reader(f))
        assert len(rows) > 3 and table(browser, f"#{name}") == rows, name
    fmus = table(browser, "#fmus")
    assert {r[1] for r in fmus[1:]} == {"PneumaticRobotController", "PneumaticRobotArm", "TcpPath"}
    assert all(len(r[3]) == 38 and r[3].startswith("{") for r in fmus[1:])
    plant = {r[0]: r for r in table(browser, "#plant-parameters")[1:]}
    assert plant["p_s"][2] == "bar" and plant["p_s"][3] == "H-SPEC" and float(plant["p_s"][1]) == 6
    w = hysteresis_loop.check(out, stdout, "q1", "tau1", 1.0, "N m")
    print(f"\nrobot loop widths [N m]: {w}")


def test_the_report_states_the_time_and_the_stiffness_verdict(robot_study, browser):
    out, stdout, wall = robot_study
    timing = unit_csv.rows(out / "timing.csv")[0]
    assert 0 < float(timing["runs"]) <= float(timing["runs and files"]) <= float(timing["all"])
    open_offline(browser, out / "report.html")
    note = browser.find_element("css selector", "p.note").text
    assert "cosim" in note and f"in {timing['runs and files']} s of wall time" in note, note
    assert stdout.count("is the stiffest in all three measures") == 2 and "not the stiffest" not in stdout
    # A figure, not a check (timing belongs in the benchmarks); the aim is under 2 s.
    print(f"\ncosim hildebrandt: {timing['all']} s inside, {wall:.2f} s for the process")


def test_the_study_csvs_are_the_recorded_bytes(robot_study):
    """Every CSV result of `cosim hildebrandt` is byte for byte the recorded
    one (tests/golden/study-csv.sha256); timing.csv holds wall times."""
    golden.assert_same(robot_study[0], "hildebrandt")
