"""Reading a project report (report.html) in the browser fixture: it loads
without console errors, fetches nothing from outside the file, explains
every parameter set it names, and every plot in it shows its text at 12 px
or more and a visible sample, unlike any other, for each legend entry; its
tables as lists of cell texts; its images with their sizes."""
import base64
import re
import xml.etree.ElementTree as ET

from packages import DIST


def set_descriptions():
    """{set name: description} from the shipped .ssv files of the sets."""
    out = {}
    for path in DIST.glob("*.ssv"):
        out[path.stem.split(".", 1)[1]] = ET.parse(path).getroot().get("description")
    return out


SVG = "{http://www.w3.org/2000/svg}"
# The grey frame cosim's plots draw around each legend (cosim::plot::LEGEND_FRAME).
LEGEND_FRAME = "#C9C9C9"
INVISIBLE = {None, "none", "#FFFFFF", "white"}


def _points(e):
    """The (x, y) points of an SVG element as cosim's plots write them."""
    tag = e.tag.removeprefix(SVG)
    if tag == "polyline":
        return [tuple(float(v) for v in p.split(",")) for p in e.get("points").split()]
    if tag == "circle":
        return [(float(e.get("cx")), float(e.get("cy")))]
    if tag in ("rect", "text"):
        x, y = float(e.get("x")), float(e.get("y"))
        return [(x, y), (x + float(e.get("width", 0)), y + float(e.get("height", 0)))]
    if tag == "line":
        return [(float(e.get("x1")), float(e.get("y1"))), (float(e.get("x2")), float(e.get("y2")))]
    return []


def _centre_y(e):
    ys = [y for _, y in _points(e)]
    return (min(ys) + max(ys)) / 2


def legends(svg_text):
    """Every legend of a plot: [[(label, sample signature, visible)]]. A
    legend is what lies inside a grey frame; each label's sample is what is
    drawn left of it on its row, described relative to the row so that two
    entries drawn alike have equal signatures."""
    root = ET.fromstring(svg_text)
    elements = list(root.iter())
    frames = [e for e in elements if e.tag == SVG + "rect" and e.get("stroke") == LEGEND_FRAME]
    found = []
    for f in frames:
        fx, fy, fw, fh = (float(f.get(k)) for k in ("x", "y", "width", "height"))
        inside = [e for e in elements if e is not f and e.tag != SVG + "svg" and _points(e)
                  and all(fx <= x <= fx + fw and fy <= y <= fy + fh for x, y in _points(e))]
        texts = [e for e in inside if e.tag == SVG + "text"]
        entries = []
        for t in texts:
            ty = float(t.get("y"))
            # A sample is centred on its label's middle (8 px below the
            # text's top); rows are 20 px apart.
            row = [e for e in inside if e.tag != SVG + "text" and abs(_centre_y(e) - (ty + 8)) < 10]
            signature = tuple(sorted(
                (e.tag.removeprefix(SVG), e.get("stroke"), e.get("fill"), e.get("stroke-width"),
                 tuple((round(x - fx), round(y - ty)) for x, y in _points(e)))
                for e in row))
            visible = any((e.get("stroke") not in INVISIBLE or e.get("fill") not in INVISIBLE)
                          and e.get("opacity", "1") != "0" for e in row)
            entries.append(((t.text or "").strip(), signature, visible))
        found.append(entries)
    return found


def check_plot(svg_text, scale, name):
    """Fails unless every text of the plot shows at 12 px or more at `scale`
    (shown width / the SVG's width), and every legend entry has a visible
    sample that no other entry of its legend shares."""
    root = ET.fromstring(svg_text)
    small = sorted({float(t.get("font-size")) * scale for t in root.iter(SVG + "text") if t.get("font-size")})
    assert not small or small[0] >= 12, f"{name}: text at {small[0]:.1f} px"
    for entries in legends(svg_text):
        assert entries, f"{name}: a legend frame without entries"
        for label, signature, visible in entries:
            assert label and signature and visible, f"{name}: legend entry `{label}` has no visible sample"
        seen = {}
        for label, signature, _ in entries:
            assert signature not in seen, f"{name}: legend entries `{seen.get(signature)}` and `{label}` look alike"
            seen[signature] = label


def check_plots(driver, report):
    """check_plot on every SVG image of the loaded page, at its shown size."""
    shown = driver.execute_script(
        "return [...document.images].filter(i => i.src.startsWith('data:image/svg+xml;base64,'))"
        ".map(i => [i.alt, i.src, i.getBoundingClientRect().width])")
    for alt, src, width in shown:
        svg = base64.b64decode(src.split(",", 1)[1]).decode()
        natural = float(ET.fromstring(svg).get("width"))
        check_plot(svg, width / natural, f"{report.name}: {alt}")
    return len(shown)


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
    # The papers are named, never called "the seed" (the project's own word
    # among its sources; a random seed is another word).
    lower = text.lower()
    for phrase in ("the seed's", "of the seed", "the seed argues", "seed paper", "the seeds", "in the seed"):
        assert phrase not in lower, f"{report} calls a paper a seed: `{phrase}`"
    check_plots(driver, report)


def table(driver, selector):
    return driver.execute_script(
        f"return [...document.querySelectorAll('{selector} tr')].map(r => [...r.cells].map(c => c.textContent))")


def images(driver):
    """[(alt, complete, natural width, shown width, shown height)] of every image."""
    return driver.execute_script(
        "return [...document.images].map(i => [i.alt, i.complete, i.naturalWidth, i.getBoundingClientRect().width,"
        " i.getBoundingClientRect().height])")
