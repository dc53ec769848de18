"""Each FMU's documentation/index.html, as a user opens it in a browser
window of 1000 px: nothing sticks out of the text column (no horizontal
scrolling, every table inside the column), the generated tables show at most
six significant digits, and the page states the platform it ships."""
import re
import zipfile

import pytest

from packages import ALL_FMUS, DIST
from report_page import open_offline

# A number as the tables write it: digits with an optional point and exponent.
NUMBER = re.compile(r"(?<![\w.])-?(\d+(?:\.\d+)?)(?:e-?\d+)?(?![\w.])")


def significant(digits):
    return len(digits.replace(".", "").lstrip("0").rstrip("0") if "." in digits else digits.lstrip("0").rstrip("0")) or 1


@pytest.mark.parametrize("model", ALL_FMUS)
def test_the_documentation_fits_a_1000_px_window_with_short_numbers(model, browser, tmp_path):
    with zipfile.ZipFile(DIST / f"{model}.fmu") as z:
        page = tmp_path / "index.html"
        page.write_bytes(z.read("documentation/index.html"))
    browser.set_window_size(1000, 900)
    try:
        open_offline(browser, page)
        width = browser.execute_script("return [document.documentElement.scrollWidth, document.documentElement.clientWidth]")
        assert width[0] <= width[1], f"{model}: the page is {width[0]} px wide in a {width[1]} px window"
        outside = browser.execute_script(
            "const b = document.body.getBoundingClientRect();"
            "return [...document.querySelectorAll('table, pre, img')]"
            ".filter(e => e.getBoundingClientRect().right > b.right + 1).map(e => e.outerHTML.slice(0, 80))")
        assert not outside, f"{model}: wider than the text column: {outside}"
        # The generated tables: inputs and outputs (start, range), parameters
        # (default, default in SI, range).
        cells = browser.execute_script(
            "const t = document.querySelectorAll('table'), cells = (k, a, b) => [...t[k].rows].slice(1)"
            ".flatMap(r => [...r.cells].slice(a, b).map(c => c.textContent));"
            "return cells(0, 5, 7).concat(cells(1, 2, 5))")
        long = [(c, m.group(0)) for c in cells for m in NUMBER.finditer(c) if significant(m.group(1)) > 6]
        assert not long, f"{model}: numbers with more than six significant digits: {long[:5]}"
        assert "binaries/linux64" in browser.page_source
    finally:
        browser.set_window_size(1200, 900)
