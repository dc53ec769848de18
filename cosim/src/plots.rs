//! SVG plots of the suite (plotters, SVG backend only): the step responses
//! and valve voltages (like Fig. 12), the Bode and RMS plots (like Fig. 11),
//! and the 1/4 Hz and 1 Hz tracking with its error (like Figs. 8-10).

use crate::experiments::{Controller, RunResult, Test};
use plotters::prelude::*;
use std::path::Path;

const COLORS: [RGBColor; 3] = [RGBColor(200, 30, 30), RGBColor(30, 90, 200), RGBColor(20, 150, 60)];

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn color(c: Controller) -> RGBColor {
    COLORS[c.index()]
}

type Series = (String, RGBColor, Vec<(f64, f64)>);

/// One panel with several line series.
fn panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), String> {
    let pts = series.iter().flat_map(|s| s.2.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !(x0 < x1) {
        x1 = x0 + 1.0;
    }
    let pad = ((y1 - y0) * 0.05).max(1e-6);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).draw().map_err(err)?;
    for (label, c, data) in series {
        let c = *c;
        chart
            .draw_series(LineSeries::new(data.iter().cloned(), c.stroke_width(2)))
            .map_err(err)?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(err)?;
    Ok(())
}

fn window(r: &RunResult, col: &str, from: f64, to: f64, scale: f64) -> Vec<(f64, f64)> {
    let t = &r.trace.time;
    let y = r.trace.column(col);
    t.iter().zip(y).filter(|(x, _)| **x >= from && **x <= to).map(|(x, v)| (*x, v * scale)).collect()
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

pub fn step(results: &[RunResult], path: &Path) -> Result<(), String> {
    let steps: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Step).collect();
    if steps.is_empty() {
        return Ok(());
    }
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (top, bottom) = root.split_vertically(400);
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, window(steps[0], "theta_ref", 4.5, 9.0, DEG))];
    s.extend(steps.iter().map(|r| (r.controller.label().to_string(), color(r.controller), window(r, "theta", 4.5, 9.0, DEG))));
    panel(&top, "Step response (Eq. 9)", "t [s]", "theta [deg]", &s)?;
    let u: Vec<Series> =
        steps.iter().map(|r| (r.controller.label().to_string(), color(r.controller), window(r, "u_v", 4.5, 9.0, 1.0))).collect();
    panel(&bottom, "Valve command", "t [s]", "u_v [V]", &u)?;
    root.present().map_err(err)
}

pub fn bode(results: &[RunResult], path: &Path) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((3, 1));
    let mut mag = Vec::new();
    let mut phase = Vec::new();
    let mut rms = Vec::new();
    for c in Controller::ALL {
        let pts: Vec<_> = results.iter().filter(|r| r.controller == c).filter_map(|r| r.frequency_point()).collect();
        if pts.is_empty() {
            continue;
        }
        mag.push((c.label().to_string(), color(c), pts.iter().map(|p| (p.frequency, p.magnitude_db)).collect()));
        phase.push((c.label().to_string(), color(c), pts.iter().map(|p| (p.frequency, p.phase_deg)).collect()));
        rms.push((c.label().to_string(), color(c), pts.iter().map(|p| (p.frequency, p.rms_error_deg)).collect()));
    }
    if mag.is_empty() {
        return Ok(());
    }
    panel(&areas[0], "Magnitude", "f [Hz]", "|theta/theta_ref| [dB]", &mag)?;
    panel(&areas[1], "Phase", "f [Hz]", "phase [deg]", &phase)?;
    panel(&areas[2], "RMS tracking error", "f [Hz]", "RMS error [deg]", &rms)?;
    root.present().map_err(err)
}

pub fn tracking(results: &[RunResult], frequency: f64, path: &Path) -> Result<(), String> {
    let runs: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Sine(frequency)).collect();
    if runs.is_empty() {
        return Ok(());
    }
    let (from, to) = (32.0, 40.0);
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (top, bottom) = root.split_vertically(400);
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, window(runs[0], "theta_ref", from, to, DEG))];
    s.extend(runs.iter().map(|r| (r.controller.label().to_string(), color(r.controller), window(r, "theta", from, to, DEG))));
    panel(&top, &format!("Tracking at {frequency} Hz"), "t [s]", "theta [deg]", &s)?;
    let e: Vec<Series> = runs
        .iter()
        .map(|r| {
            let refs = window(r, "theta_ref", from, to, DEG);
            let th = window(r, "theta", from, to, DEG);
            (r.controller.label().to_string(), color(r.controller), refs.iter().zip(&th).map(|(a, b)| (a.0, a.1 - b.1)).collect())
        })
        .collect();
    panel(&bottom, "Tracking error", "t [s]", "theta_ref - theta [deg]", &e)?;
    root.present().map_err(err)
}
