"""Reading a project report (report.html) in the browser fixture: it loads
without console errors, fetches nothing from outside the file, and
explains every parameter set it names; its tables as lists of cell texts;
its images with their sizes."""
import re
import xml.etree.ElementTree as ET

from packages import DIST


def set_descriptions():
    """{set name: description} from the shipped .ssv files of the sets."""
    out = {}
    for path in DIST.glob("*.ssv"):
        out[path.stem.split(".", 1)[1]] = ET.parse(path).getroot().get("description")
    return out


def open_offline(driver, report):
    """Loads `report` (a path) and checks it loads cleanly and offline."""
    driver.get(report.as_uri())
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors
    fetched = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert all(u.startswith(("data:", "file:")) for u in fetched), fetched
    explained = driver.execute_script("return [...document.querySelectorAll('ul.sets li')].map(l => l.textContent)")
    text = driver.execute_script(
        "const c = document.body.cloneNode(true); c.querySelectorAll('ul.sets').forEach(u => u.remove());"
        " return c.textContent")
    for name, description in set_descriptions().items():
        if re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text):
            # A report gives the .ssv's whole description, an FMU's page its
            # gloss (the description's first part).
            full = f"{name}: {description}"
            assert any(full.startswith(e) and len(e) > len(name) + 20 for e in explained), \
                f"{report} names {name} but does not explain it: {explained}"


def table(driver, selector):
    return driver.execute_script(
        f"return [...document.querySelectorAll('{selector} tr')].map(r => [...r.cells].map(c => c.textContent))")


def images(driver):
    """[(alt, complete, natural width, shown width, shown height)] of every image."""
    return driver.execute_script(
        "return [...document.images].map(i => [i.alt, i.complete, i.naturalWidth, i.getBoundingClientRect().width,"
        " i.getBoundingClientRect().height])")
