//! SVG plots in one style for every system (plotters, SVG backend only):
//! panels of line series with a title that names the parameter set, axis
//! labels with units, the legend beside the plot (it never hides data),
//! and optionally a logarithmic x axis with markers and ticks at the data
//! points (Bode plots at measured frequencies).
//!
//! Nothing hides: the k-th series of a panel is drawn with its own
//! [`Look`] (a dash pattern and width, and a marker shape), whatever
//! colour the caller gave it, so two curves that coincide stay visible (a
//! dashed one over a solid one) and no two legend entries look alike. The
//! axes hold every point with room to spare, and the text is at least
//! 12 px on a canvas of at most 1000 px (the reports show it unscaled).

use crate::Error;
use plotters::coord::Shift;
use plotters::coord::combinators::{BindKeyPoints, IntoLogRange};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;

pub use plotters::prelude::{BLACK, RGBColor, SVGBackend};

/// Colours of the series, in order.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 90, 200),
    RGBColor(20, 150, 60),
    RGBColor(160, 90, 0),
    RGBColor(130, 40, 170),
    RGBColor(0, 150, 160),
];

/// A labelled line: (label, colour, points).
pub type Series = (String, RGBColor, Vec<(f64, f64)>);

/// A drawing area of an SVG file.
pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// A plotters error as this crate's.
pub fn err<E: std::fmt::Display>(e: E) -> Error {
    Error::Plot(e.to_string())
}

/// A white SVG canvas of `size` pixels.
pub fn canvas(path: &std::path::Path, size: (u32, u32)) -> Result<Area<'_>, Error> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    Ok(root)
}

/// How a panel draws its axes and points.
#[derive(Clone, Copy, Debug, Default)]
pub struct Style {
    /// Logarithmic x axis (all x must be positive).
    pub log_x: bool,
    /// A marker at every data point (measured points rather than a trace).
    pub markers: bool,
    /// Markers only, no line, for the first `points_only` series (data
    /// beside the lines of a model).
    pub points_only: usize,
}

/// A series' marker shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    None,
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
    Plus,
}

/// A series' line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Line {
    /// Markers only (measured points beside a model's lines).
    None,
    Solid,
    /// Dashes and gaps of these lengths in pixels.
    Dashed(u32, u32),
}

/// How a series is drawn: its line and its marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Look {
    pub line: Line,
    pub marker: Marker,
}

const LINES: [Line; 4] = [Line::Solid, Line::Dashed(10, 5), Line::Dashed(3, 3), Line::Dashed(18, 5)];
/// Each later line is thinner, so a line drawn over an earlier one that it
/// coincides with leaves that one's edges and gaps in sight.
const WIDTHS: [u32; 4] = [3, 2, 2, 1];
const SHAPES: [Marker; 6] = [Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond, Marker::Cross, Marker::Plus];

/// The look of the `k`-th series of a panel drawn in `style`: unique for
/// the first twelve series. The lines (counted from the first series with
/// a line) cycle solid and three dash patterns; with markers at every
/// point (Bode data) each of the first six series has its own shape, and a
/// plain trace gets sparse markers from its fifth series on. The
/// points-only series come first, one shape each, without a line.
pub fn look(k: usize, style: Style) -> Look {
    if k < style.points_only {
        return Look { line: Line::None, marker: SHAPES[k % SHAPES.len()] };
    }
    let j = k - style.points_only;
    let line = LINES[j % LINES.len()];
    let round = j / LINES.len();
    let marker = if style.markers {
        // A shape of its own for each of the first six series (so that
        // coinciding points stay apart), and with four lines every
        // (line, shape) pair of the first twelve differs.
        SHAPES[j % SHAPES.len()]
    } else if round == 0 {
        Marker::None
    } else {
        SHAPES[(round - 1) % SHAPES.len()]
    };
    Look { line, marker }
}

/// The stroke width of the `k`-th series' line.
fn width(k: usize, style: Style) -> u32 {
    WIDTHS[k.saturating_sub(style.points_only) % WIDTHS.len()]
}

// Font sizes as plotters takes them: its SVG backend writes 1/1.24 of
// them as pixels, so ticks come out at 12.9 px, labels at 13.7 px.
const TICK_FONT: u32 = 16;
const LABEL_FONT: u32 = 17;
const TITLE_FONT: u32 = 19;

/// One panel with several line series, linear axes.
pub fn panel(area: &Area<'_>, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<(), Error> {
    panel_styled(area, title, x_label, y_label, series, Style::default())
}

/// The range of the points, with room above and below.
fn bounds(series: &[Series], log_x: bool, markers: bool) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in series.iter().flat_map(|s| s.2.iter()) {
        if !x.is_finite() || !y.is_finite() || (log_x && x <= 0.0) {
            continue;
        }
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (if log_x { 0.1 } else { 0.0 }, 1.0, 0.0, 1.0);
    }
    if x0 >= x1 {
        x1 = if log_x { x0 * 10.0 } else { x0 + 1.0 };
    }
    if log_x {
        // A little room left and right of the first and last markers.
        (x0, x1) = (x0 / 1.15, x1 * 1.15);
    } else if markers {
        // Room for the markers at the first and last points.
        let pad = (x1 - x0) * 0.04;
        (x0, x1) = (x0 - pad, x1 + pad);
    }
    let pad = ((y1 - y0) * 0.06).max(1e-9 * y1.abs().max(1.0));
    ((x0, x1), (y0 - pad, y1 + pad))
}

/// Ticks of a logarithmic axis: the data's own x values when they are few
/// (measured frequencies), else 1-2-5 in each decade.
fn log_ticks(series: &[Series], x0: f64, x1: f64) -> Vec<f64> {
    let mut xs: Vec<f64> = series.iter().flat_map(|s| s.2.iter().map(|p| p.0)).filter(|x| x.is_finite() && *x > 0.0).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs());
    if !xs.is_empty() && xs.len() <= 12 {
        return xs;
    }
    let mut ticks = Vec::new();
    let mut decade = 10f64.powf(x0.log10().floor());
    while decade <= x1 {
        for m in [1.0, 2.0, 5.0] {
            let t = m * decade;
            if t >= x0 && t <= x1 {
                ticks.push(t);
            }
        }
        decade *= 10.0;
    }
    ticks
}

/// The grey of the legend's frame: a test finds each legend by it.
pub const LEGEND_FRAME: RGBColor = RGBColor(201, 201, 201);

/// The line `line` through `points` (in `area`'s coordinates): the plot's
/// series and the legend's samples are drawn by this one function, so a
/// sample shows exactly the dashes of its series.
fn draw_line<DB, CT>(area: &DrawingArea<DB, CT>, points: &[CT::From], line: Line, style: ShapeStyle) -> Result<(), Error>
where
    DB: DrawingBackend,
    CT: plotters::coord::CoordTranslate,
    CT::From: Clone,
{
    match line {
        Line::None => Ok(()),
        Line::Solid => area.draw(&PathElement::new(points.to_vec(), style)).map_err(err),
        Line::Dashed(dash, gap) => {
            area.draw(&plotters::element::DashedPathElement::new(points.iter().cloned(), dash, gap, style)).map_err(err)
        }
    }
}

/// The marker of `look` at `p` (in `area`'s coordinates), its size in
/// pixels whatever the axes.
fn draw_marker<DB, CT>(area: &DrawingArea<DB, CT>, p: CT::From, look: Look, c: RGBColor) -> Result<(), Error>
where
    DB: DrawingBackend,
    CT: plotters::coord::CoordTranslate,
    CT::From: Clone,
{
    // A filled circle inside open outlines of different sizes and strokes:
    // where markers of different series fall on one point, each stays
    // visible.
    let at = EmptyElement::at(p.clone());
    let outline = c.stroke_width(2);
    match look.marker {
        Marker::None => Ok(()),
        Marker::Circle => area.draw(&(at + Circle::new((0, 0), 4, c.filled()))).map_err(err),
        Marker::Square => area.draw(&(at + Rectangle::new([(-6, -6), (6, 6)], outline))).map_err(err),
        Marker::Triangle => area.draw(&(at + PathElement::new(vec![(0, -10), (-9, 6), (9, 6), (0, -10)], outline))).map_err(err),
        Marker::Diamond => area.draw(&(at + PathElement::new(vec![(0, -9), (9, 0), (0, 9), (-9, 0), (0, -9)], outline))).map_err(err),
        Marker::Cross => {
            area.draw(&(EmptyElement::at(p.clone()) + PathElement::new(vec![(-7, -7), (7, 7)], outline))).map_err(err)?;
            area.draw(&(at + PathElement::new(vec![(-7, 7), (7, -7)], outline))).map_err(err)
        }
        Marker::Plus => {
            area.draw(&(EmptyElement::at(p.clone()) + PathElement::new(vec![(0, -12), (0, 12)], outline))).map_err(err)?;
            area.draw(&(at + PathElement::new(vec![(-12, 0), (12, 0)], outline))).map_err(err)
        }
    }
}

/// The legend, beside the plot so that it hides no data: a frame, then per
/// series a 32 px sample of its line (its dashes drawn as the plot draws
/// them) and marker, and its label.
fn legend(area: &Area<'_>, series: &[Series], style: Style) -> Result<(), Error> {
    if series.is_empty() {
        return Ok(());
    }
    let (w, _) = area.dim_in_pixel();
    let bottom = 34 + 20 * series.len() as i32;
    area.draw(&Rectangle::new([(2, 30), (w as i32 - 2, bottom)], LEGEND_FRAME.stroke_width(1))).map_err(err)?;
    for (k, (label, c, _)) in series.iter().enumerate() {
        let y = 44 + 20 * k as i32;
        let look = look(k, style);
        draw_line(area, &[(6, y), (38, y)], look.line, c.stroke_width(width(k, style)))?;
        draw_marker(area, (22, y), look, *c)?;
        area.draw(&Text::new(label.clone(), (44, y - 8), ("sans-serif", LABEL_FONT).into_font().color(&BLACK))).map_err(err)?;
    }
    Ok(())
}

/// Pixels beside the plot for the legend: room for the longest label, the
/// same for every panel with labels of up to 12 characters (so that the
/// panels of a figure line up).
fn legend_width(series: &[Series]) -> u32 {
    let longest = series.iter().map(|s| s.0.chars().count()).max().unwrap_or(0) as u32;
    (56 + 9 * longest).clamp(160, 320)
}

/// One panel with several line series in `style`; the legend stands on
/// the right of the plot.
pub fn panel_styled(area: &Area<'_>, title: &str, x_label: &str, y_label: &str, series: &[Series], style: Style) -> Result<(), Error> {
    let ((x0, x1), (y0, y1)) = bounds(series, style.log_x, style.markers || style.points_only > 0);
    let width = area.dim_in_pixel().0;
    let (plot, side) = area.split_horizontally(width.saturating_sub(legend_width(series)));
    let mut builder = ChartBuilder::on(&plot);
    builder.caption(title, ("sans-serif", TITLE_FONT)).margin(8).x_label_area_size(44).y_label_area_size(70);
    if style.log_x {
        let axis = (x0..x1).log_scale().with_key_points(log_ticks(series, x0, x1));
        let chart = builder.build_cartesian_2d(axis, y0..y1).map_err(err)?;
        draw(chart, x_label, y_label, series, style)?;
    } else {
        let chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(err)?;
        draw(chart, x_label, y_label, series, style)?;
    }
    legend(&side, series, style)
}

fn draw<'a, 'b, X>(
    mut chart: ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, plotters::coord::types::RangedCoordf64>>,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    style: Style,
) -> Result<(), Error>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    'b: 'a,
{
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&|x| crate::format::sig(*x, 4))
        .y_label_formatter(&|y| crate::format::sig(*y, 4))
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", LABEL_FONT))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .draw()
        .map_err(err)?;
    for (k, (_, c, data)) in series.iter().enumerate() {
        let c = *c;
        let look = look(k, style);
        let finite: Vec<(f64, f64)> =
            data.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite() && (!style.log_x || p.0 > 0.0)).collect();
        draw_line(chart.plotting_area(), &finite, look.line, c.stroke_width(width(k, style)))?;
        // Markers at every point of measured data; on a trace, about a
        // dozen along it.
        let every = if style.markers || k < style.points_only { 1 } else { (finite.len() / 12).max(1) };
        for &p in finite.iter().skip(every / 2).step_by(every) {
            draw_marker(chart.plotting_area(), p, look, c)?;
        }
    }
    Ok(())
}

/// One box of a box plot: its label, colour and sample summary.
pub type BoxSeries = (String, RGBColor, crate::stats::Summary);

/// A box plot: per sample a box from the first to the third quartile, a
/// line at the median, whiskers from the 5th to the 95th percentile and
/// dots at the minimum and maximum; the labels under the boxes.
pub fn box_panel(area: &Area<'_>, title: &str, y_label: &str, boxes: &[BoxSeries]) -> Result<(), Error> {
    let finite = |x: f64| x.is_finite();
    let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, _, s) in boxes {
        for v in [s.min, s.max] {
            if finite(v) {
                y0 = y0.min(v);
                y1 = y1.max(v);
            }
        }
    }
    if !y0.is_finite() {
        (y0, y1) = (0.0, 1.0);
    }
    let pad = ((y1 - y0) * 0.06).max(1e-9 * y1.abs().max(1.0));
    let n = boxes.len().max(1);
    let labels: Vec<String> = boxes.iter().map(|b| b.0.clone()).collect();
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", TITLE_FONT))
        .margin(8)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .y_desc(y_label)
        .x_label_formatter(&|_| String::new())
        .y_label_formatter(&|y| crate::format::sig(*y, 4))
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", LABEL_FONT))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .disable_x_mesh()
        .draw()
        .map_err(err)?;
    for (k, (_, c, s)) in boxes.iter().enumerate() {
        if !finite(s.median) {
            continue;
        }
        let x = k as f64;
        let w = 0.3;
        let style = c.stroke_width(2);
        chart.draw_series([Rectangle::new([(x - w, s.q1), (x + w, s.q3)], c.mix(0.25).filled())]).map_err(err)?;
        chart.draw_series([Rectangle::new([(x - w, s.q1), (x + w, s.q3)], style)]).map_err(err)?;
        chart.draw_series([PathElement::new(vec![(x - w, s.median), (x + w, s.median)], BLACK.stroke_width(3))]).map_err(err)?;
        for (a, b) in [(s.q3, s.p95), (s.q1, s.p5)] {
            chart.draw_series([PathElement::new(vec![(x, a), (x, b)], style)]).map_err(err)?;
            chart.draw_series([PathElement::new(vec![(x - w / 2.0, b), (x + w / 2.0, b)], style)]).map_err(err)?;
        }
        chart.draw_series([s.min, s.max].into_iter().filter(|v| v.is_finite()).map(|v| Circle::new((x, v), 3, c.filled()))).map_err(err)?;
    }
    // The labels under the boxes, in the area's pixels.
    let base = area.get_base_pixel();
    for (k, label) in labels.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(k as f64, y0 - pad));
        let x = px - base.0 - 4 * label.chars().count() as i32;
        area.draw(&Text::new(label.clone(), (x, py - base.1 + 8), ("sans-serif", LABEL_FONT).into_font().color(&BLACK))).map_err(err)?;
    }
    Ok(())
}

/// A histogram of each sample in `bins` equal bins over their common
/// range, as outlined steps (several samples overlay without hiding each
/// other); y is the fraction of each sample's finite values per bin.
pub fn histogram_panel(
    area: &Area<'_>,
    title: &str,
    x_label: &str,
    samples: &[(String, RGBColor, Vec<f64>)],
    bins: usize,
) -> Result<(), Error> {
    let all = samples.iter().flat_map(|s| s.2.iter().copied()).filter(|x| x.is_finite());
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else if lo.is_finite() {
        (lo - 0.5, lo + 0.5)
    } else {
        (0.0, 1.0)
    };
    let bins = bins.max(1);
    let width = (hi - lo) / bins as f64;
    let series: Vec<Series> = samples
        .iter()
        .map(|(label, c, xs)| {
            let finite: Vec<f64> = xs.iter().copied().filter(|x| x.is_finite()).collect();
            let mut counts = vec![0usize; bins];
            for x in &finite {
                counts[(((x - lo) / width) as usize).min(bins - 1)] += 1;
            }
            let total = finite.len().max(1) as f64;
            let mut pts = vec![(lo, 0.0)];
            for (k, n) in counts.iter().enumerate() {
                let f = *n as f64 / total;
                pts.push((lo + k as f64 * width, f));
                pts.push((lo + (k + 1) as f64 * width, f));
            }
            pts.push((hi, 0.0));
            (label.clone(), *c, pts)
        })
        .collect();
    panel(area, title, x_label, "fraction of runs [1]", &series)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_twelve_series_of_a_panel_never_look_alike() {
        for style in [
            Style::default(),
            Style { markers: true, ..Style::default() },
            Style { points_only: 2, ..Style::default() },
            Style { log_x: true, markers: true, points_only: 1 },
        ] {
            let looks: Vec<Look> = (0..12).map(|k| look(k, style)).collect();
            for (i, a) in looks.iter().enumerate() {
                assert!(looks[..i].iter().all(|b| b != a), "{style:?}: series {i} looks like an earlier one: {a:?}");
            }
            // The first line is solid; the second, drawn over it, is not.
            let lines: Vec<Line> = looks.iter().map(|l| l.line).filter(|l| *l != Line::None).collect();
            assert!(lines[0] == Line::Solid && matches!(lines[1], Line::Dashed(..)), "{style:?}");
        }
    }

    #[test]
    fn markers_at_the_ends_stay_inside_the_axes() {
        let s: Series = ("m".into(), BLACK, vec![(0.0, 1.0), (10.0, 2.0)]);
        let ((x0, x1), (y0, y1)) = bounds(std::slice::from_ref(&s), false, true);
        assert!(x0 < 0.0 && x1 > 10.0 && y0 < 1.0 && y1 > 2.0);
        // A trace without markers keeps its x range (time axes start at 0).
        assert_eq!(bounds(&[s], false, false).0, (0.0, 10.0));
    }

    #[test]
    fn a_log_axis_has_its_ticks_at_the_measured_points() {
        let s: Series = ("m".into(), BLACK, vec![(0.125, 0.0), (0.25, 0.0), (1.0, 0.0)]);
        assert_eq!(log_ticks(&[s], 0.1, 1.2), vec![0.125, 0.25, 1.0]);
        let many: Series = ("m".into(), BLACK, (1..=100).map(|k| (k as f64, 0.0)).collect());
        assert_eq!(log_ticks(&[many], 1.0, 100.0), vec![1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]);
    }

    #[test]
    fn a_log_axis_panel_draws_with_markers() {
        let dir = std::env::temp_dir().join(format!("cosim-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("bode.svg");
        {
            let root = canvas(&path, (400, 300)).unwrap();
            let s: Series = ("m".into(), PALETTE[0], vec![(0.125, 1.0), (0.25, -2.0), (1.0, -12.0)]);
            panel_styled(&root, "Magnitude", "f [Hz]", "|G| [dB]", &[s], Style { log_x: true, markers: true, points_only: 0 }).unwrap();
            root.present().unwrap();
        }
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.matches("<circle").count() >= 3, "markers at the three points");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn box_plots_and_histograms_draw() {
        let dir = std::env::temp_dir().join(format!("cosim-box-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("box.svg");
        {
            let root = canvas(&path, (500, 600)).unwrap();
            let (top, bottom) = root.split_vertically(300);
            let a: Vec<f64> = (0..100).map(f64::from).collect();
            let b: Vec<f64> = (0..100).map(|k| f64::from(k) * 0.5 + 10.0).collect();
            let boxes = [
                ("A".to_string(), PALETTE[0], crate::stats::Summary::of(&a)),
                ("B".to_string(), PALETTE[1], crate::stats::Summary::of(&b)),
            ];
            box_panel(&top, "boxes", "y [s]", &boxes).unwrap();
            histogram_panel(&bottom, "histogram", "y [s]", &[("A".into(), PALETTE[0], a), ("B".into(), PALETTE[1], b)], 10).unwrap();
            root.present().unwrap();
        }
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.matches("<rect").count() >= 4, "two boxes, outlined and filled");
        assert!(svg.contains(">\nA\n</text>") && svg.contains(">\nB\n</text>"), "labels under the boxes");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
