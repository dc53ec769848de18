"""The project's CSV files name their columns `name [unit]` (see
cosim/core/src/format.rs). `rows` reads one into dicts keyed by the bare
name, after checking that every numeric column carries its unit."""
import csv
import io
import re

HEADER = re.compile(r"^(?P<name>.+) \[(?P<unit>[^\]]+)\]$")
TEXT_COLUMNS = {"controller", "joint", "condition", "experiment", "variant", "mean pressure"}


def rows(source):
    """Rows of a CSV file (a path) or text, keyed by the bare column names."""
    text = source if isinstance(source, str) and "\n" in source else open(source).read()
    reader = csv.reader(io.StringIO(text))
    header = next(reader)
    names = []
    for h in header:
        m = HEADER.match(h)
        assert m or h in TEXT_COLUMNS, f"column `{h}` has no unit"
        names.append(m["name"] if m else h)
    return [dict(zip(names, r)) for r in reader]


def units(source):
    text = source if isinstance(source, str) and "\n" in source else open(source).read()
    header = next(csv.reader(io.StringIO(text)))
    return {HEADER.match(h)["name"]: HEADER.match(h)["unit"] for h in header if HEADER.match(h)}
