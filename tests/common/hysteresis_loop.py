"""The muscles' hysteresis loop each study writes (hysteresis_loop.csv: the
second period of a slow cycle of the plant alone, friction off and on):
its width at mid-stroke recomputed with numpy, against the width the study
prints, and the friction's loop far wider than the ideal muscle's."""
import re

import numpy as np

import unit_csv


def width(x, y):
    """|y rising − y falling| at the middle of x's range, by linear
    interpolation at the first crossing each way."""
    mid = 0.5 * (x.min() + x.max())
    def first(rising):
        k = np.nonzero((x[:-1] < mid) & (x[1:] >= mid) if rising else (x[:-1] > mid) & (x[1:] <= mid))[0][0]
        return y[k] + (y[k + 1] - y[k]) * (mid - x[k]) / (x[k + 1] - x[k])
    return abs(first(True) - first(False))


def check(out, stdout, x_name, y_name, y_scale, printed_unit, min_ratio=3.0):
    """`min_ratio`: how many times wider the loop with the friction must be
    (the ideal muscle's loop is not zero where the joint has a Coulomb
    friction of its own, as Meller's arm has)."""
    rows = unit_csv.rows(out / "hysteresis_loop.csv")
    widths = {}
    for flag in ("0", "1"):
        x = np.array([float(r[x_name]) for r in rows if r["hysteresis"] == flag])
        y = np.array([float(r[y_name]) for r in rows if r["hysteresis"] == flag])
        assert len(x) > 1000, (flag, len(x))
        widths[flag] = width(x, y) * y_scale
    m = re.search(rf"Hysteresis loop .*?: (\S+) {re.escape(printed_unit)} with the muscles' friction, (\S+) {re.escape(printed_unit)} without",
                  stdout)
    assert m, stdout[-2000:]
    on, off = float(m[1]), float(m[2])
    assert abs(on - widths["1"]) <= 0.005 * widths["1"] and abs(off - widths["0"]) <= 0.005 * widths["0"], (on, off, widths)
    assert widths["1"] > min_ratio * widths["0"], widths
    return widths
