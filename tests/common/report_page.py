"""Reading a project report (report.html) in the browser fixture: it loads
without console errors and fetches nothing from outside the file; its
tables as lists of cell texts; its images with their sizes."""


def open_offline(driver, report):
    """Loads `report` (a path) and checks it loads cleanly and offline."""
    driver.get(report.as_uri())
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors
    fetched = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert all(u.startswith(("data:", "file:")) for u in fetched), fetched


def table(driver, selector):
    return driver.execute_script(
        f"return [...document.querySelectorAll('{selector} tr')].map(r => [...r.cells].map(c => c.textContent))")


def images(driver):
    """[(alt, complete, natural width, shown width, shown height)] of every image."""
    return driver.execute_script(
        "return [...document.images].map(i => [i.alt, i.complete, i.naturalWidth, i.getBoundingClientRect().width,"
        " i.getBoundingClientRect().height])")
