//! The quasi-static loop of a plant: its inputs cycled slowly by sines of
//! one period, the loop that one output draws against another with the
//! muscles' friction (`hysteresis`) on or off, and the loop's width.
//!
//! The run lasts two periods; the loop is the second (the first carries
//! the start). Its width is the gap in y between the branch on which x
//! rises and the one on which it falls, at the middle of x's range.

use crate::format::{column, sig};
use crate::plot::{PALETTE, Series, canvas, err, panel};
use crate::setup::Setup;
use crate::system::Value;
use crate::{Error, Order};
use signals::Sine;
use std::sync::Arc;

/// One slow cycle of a plant.
pub struct Cycle<'a> {
    /// The component (a plant of the declaration).
    pub component: &'a str,
    /// Inputs (`instance.variable`) and the sine each follows, all of the
    /// same period.
    pub drives: Vec<(&'a str, Sine)>,
    pub period: f64,
    /// Parameters set on top of the component's set (SI).
    pub settings: Vec<(&'a str, Value)>,
    /// The loop's axes: each a sum of outputs (`instance.variable`) times
    /// factors (a pressure difference is two terms).
    pub x: Vec<(&'a str, f64)>,
    pub y: Vec<(&'a str, f64)>,
}

/// The loop of the second period.
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    pub points: Vec<(f64, f64)>,
    /// |y on the rising branch − y on the falling one| at the middle of x's
    /// range (NaN if x does not cross its middle both ways).
    pub width: f64,
}

/// Runs `cycle` on the component alone at the setup's step size, with the
/// friction switched by `hysteresis`.
pub fn quasi_static_loop(setup: &Setup, cycle: &Cycle<'_>, hysteresis: bool) -> Result<Loop, Error> {
    let mut sys = setup.alone(cycle.component)?;
    sys.set(&format!("{}.hysteresis", cycle.component), &Value::Boolean(hysteresis))?;
    for (path, v) in &cycle.settings {
        sys.set(path, v)?;
    }
    for (path, sine) in &cycle.drives {
        sys.drive(path, Arc::new(*sine), Order::Value)?;
    }
    for (axis, terms) in [("x", &cycle.x), ("y", &cycle.y)] {
        for (k, (path, _)) in terms.iter().enumerate() {
            sys.log(path, &format!("{axis}{k}"))?;
        }
    }
    let trace = sys.run(0.0, 2.0 * cycle.period, setup.step_size)?;
    let from = trace.time.partition_point(|&t| t < cycle.period - 1e-9);
    let sum = |axis: &str, terms: &[(&str, f64)], i: usize| -> f64 {
        terms.iter().enumerate().map(|(k, (_, c))| c * trace.column(&format!("{axis}{k}"))[i]).sum()
    };
    let points: Vec<(f64, f64)> = (from..trace.time.len()).map(|i| (sum("x", &cycle.x, i), sum("y", &cycle.y, i))).collect();
    Ok(Loop { width: width(&points), points })
}

/// The loops with the friction off and on, as a study writes them: a CSV
/// (`hysteresis [1]` 0 or 1, then x and y with their units) and an SVG
/// panel in display units (`scale` multiplies SI), the widths in the
/// legend.
pub struct Loops {
    pub off: Loop,
    pub on: Loop,
}

/// An axis of the loop: name, SI unit, display unit and its factor.
pub struct Axis<'a> {
    pub name: &'a str,
    pub unit: &'a str,
    pub display: &'a str,
    pub scale: f64,
}

impl Loops {
    /// Both loops of `cycle`.
    pub fn run(setup: &Setup, cycle: &Cycle<'_>) -> Result<Loops, Error> {
        Ok(Loops { off: quasi_static_loop(setup, cycle, false)?, on: quasi_static_loop(setup, cycle, true)? })
    }

    pub fn csv(&self, x: &Axis<'_>, y: &Axis<'_>) -> String {
        let mut s = format!("{},{},{}\n", column("hysteresis", "1"), column(x.name, x.unit), column(y.name, y.unit));
        for (flag, l) in [(0, &self.off), (1, &self.on)] {
            for (a, b) in &l.points {
                s.push_str(&format!("{flag},{},{}\n", sig(*a, 10), sig(*b, 10)));
            }
        }
        s
    }

    pub fn plot(&self, path: &std::path::Path, title: &str, x: &Axis<'_>, y: &Axis<'_>) -> Result<(), Error> {
        let shown = |l: &Loop| l.points.iter().map(|(a, b)| (a * x.scale, b * y.scale)).collect::<Vec<_>>();
        let width = |l: &Loop| format!("{} {}", sig(l.width * y.scale, 3), y.display);
        let series: Vec<Series> = vec![
            (format!("ideal muscle (width {})", width(&self.off)), PALETTE[1], shown(&self.off)),
            (format!("hysteresis on (width {})", width(&self.on)), PALETTE[0], shown(&self.on)),
        ];
        let root = canvas(path, (900, 450))?;
        panel(&root, title, &format!("{} [{}]", x.name, x.display), &format!("{} [{}]", y.name, y.display), &series)?;
        root.present().map_err(err)
    }
}

/// The gap in y between the rising and the falling branch at the middle of
/// x's range, by linear interpolation at the first crossing each way.
pub fn width(points: &[(f64, f64)]) -> f64 {
    let (lo, hi) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let mid = 0.5 * (lo + hi);
    let crossing = |rising: bool| {
        points.windows(2).find_map(|w| {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            let crosses = if rising { x0 < mid && x1 >= mid } else { x0 > mid && x1 <= mid };
            crosses.then(|| y0 + (y1 - y0) * (mid - x0) / (x1 - x0))
        })
    };
    match (crossing(true), crossing(false)) {
        (Some(up), Some(down)) => (up - down).abs(),
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::width;

    #[test]
    fn the_width_of_an_ellipse_is_its_gap_at_the_middle() {
        // x = cos s, y = sin s + 0.3 x: at x = 0 the branches are y = ±1.
        let points: Vec<(f64, f64)> =
            (0..=1000).map(|k| k as f64 * std::f64::consts::TAU / 1000.0).map(|s| (s.cos(), s.sin() + 0.3 * s.cos())).collect();
        assert!((width(&points) - 2.0).abs() < 1e-4, "{}", width(&points));
        // A line has no width; a curve that never comes back has none to measure.
        let line: Vec<(f64, f64)> = (0..=100).chain((0..100).rev()).map(|k| (k as f64, 2.0 * k as f64)).collect();
        assert!(width(&line).abs() < 1e-12);
        assert!(width(&[(0.0, 0.0), (1.0, 1.0)]).is_nan());
    }
}
