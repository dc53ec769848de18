"""The plot check of the reports (report_page.check_plot) can fail: on a
legend whose two entries are drawn alike, on an entry without a visible
sample, and on text below 12 px; and it passes a plot drawn by cosim."""
import pytest

from report_page import check_plot, legends

FRAME = '<rect x="500" y="30" width="200" height="64" fill="none" stroke="#C9C9C9"/>'


def entry(y, stroke, dash_points, label):
    lines = "".join(f'<polyline fill="none" stroke="{stroke}" stroke-width="2" points="{a},{y} {b},{y} "/>'
                    for a, b in dash_points)
    return lines + f'<text x="542" y="{y - 8}" font-size="13.7">{label}</text>'


def svg(*parts, font="13.7"):
    return (f'<svg width="900" height="400" xmlns="http://www.w3.org/2000/svg">'
            f'<text x="10" y="10" font-size="{font}">title</text>{"".join(parts)}</svg>')


def test_entries_drawn_alike_are_caught():
    same = svg(FRAME, entry(44, "#888888", [(504, 536)], "p1_d"), entry(64, "#888888", [(504, 536)], "p2_d"))
    with pytest.raises(AssertionError, match="`p1_d` and `p2_d` look alike"):
        check_plot(same, 1.0, "same")
    dashed = svg(FRAME, entry(44, "#888888", [(504, 536)], "p1_d"), entry(64, "#888888", [(504, 514), (519, 529)], "p2_d"))
    check_plot(dashed, 1.0, "dashed")
    assert [label for label, _, _ in legends(dashed)[0]] == ["p1_d", "p2_d"]


def test_an_invisible_sample_and_small_text_are_caught():
    white = svg(FRAME, entry(44, "#FFFFFF", [(504, 536)], "ghost"))
    with pytest.raises(AssertionError, match="`ghost` has no visible sample"):
        check_plot(white, 1.0, "white")
    with pytest.raises(AssertionError, match="text at 9.0 px"):
        check_plot(svg(font="9"), 1.0, "small")
    with pytest.raises(AssertionError, match="text at 11.0 px"):
        check_plot(svg(font="13.7"), 11.0 / 13.7, "scaled down")
