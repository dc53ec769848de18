"""report.html of `cosim hildebrandt`, opened in a real headless browser
(Debian's chromium through chromedriver): it loads without console errors
and fetches nothing from outside the file, every plot renders with a
non-zero size, its tables hold the numbers of the CSV files, and the
command stays within its 2 s of wall time."""
import csv

import pytest

import unit_csv

PLOTS = 6


@pytest.fixture(scope="module")
def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    options = Options()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1200,900"):
        options.add_argument(a)
    options.binary_location = "/usr/bin/chromium"
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    yield driver
    driver.quit()


def table(driver, selector):
    return driver.execute_script(
        f"return [...document.querySelectorAll('{selector} tr')].map(r => [...r.cells].map(c => c.textContent))")


def csv_rows(path):
    with open(path) as f:
        return list(csv.reader(f))


def test_the_report_loads_offline_with_every_plot_and_the_csv_numbers(robot_study, browser):
    out, stdout, _ = robot_study
    browser.get((out / "report.html").as_uri())
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors
    fetched = browser.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert all(u.startswith(("data:", "file:")) for u in fetched), fetched
    images = browser.execute_script(
        "return [...document.images].map(i => [i.alt, i.complete, i.naturalWidth, i.getBoundingClientRect().width,"
        " i.getBoundingClientRect().height])")
    assert len(images) == PLOTS, images
    for alt, complete, natural, w, h in images:
        assert complete and natural > 0 and w > 100 and h > 100, (alt, natural, w, h)
    # Each results table equals its CSV file, cell for cell, header names without units.
    for stem, selector in (("tracking", "#tracking"), ("stiffness", "#stiffness"), ("modelling", "#modelling"),
                           ("torque_bandwidth", "#torque-bandwidth")):
        rows = csv_rows(out / f"{stem}.csv")
        shown = table(browser, selector)
        assert [h.split(" [")[0] for h in shown[0]] == [h.split(" [")[0] for h in rows[0]], stem
        assert shown[1:] == rows[1:], stem
        assert len(rows) > 3
    fmus = table(browser, "#fmus")
    assert {r[1] for r in fmus[1:]} == {"PneumaticRobotController", "PneumaticRobotArm", "TcpPath"}
    assert all(len(r[3]) == 38 and r[3].startswith("{") for r in fmus[1:])
    plant = {r[0]: r for r in table(browser, "#plant-parameters")[1:]}
    assert plant["p_s"][2] == "bar" and plant["p_s"][3] == "H-SPEC"
    assert "cosim" in browser.find_element("css selector", "p.note").text


def test_the_command_takes_less_than_2_s_and_says_so(robot_study):
    out, stdout, wall = robot_study
    timing = unit_csv.rows(out / "timing.csv")[0]
    print(f"cosim hildebrandt: {timing['all']} s inside, {wall:.2f} s for the process")
    assert 0 < float(timing["runs"]) <= float(timing["all"]) < 2.0
    assert wall < 2.5  # the process: loading the FMUs and writing on top
    assert stdout.count("is the stiffest in all three measures") == 2 and "not the stiffest" not in stdout
