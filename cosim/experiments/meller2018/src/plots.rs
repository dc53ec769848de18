//! SVG plots of the suite (plotters, SVG backend only): the step responses
//! and valve voltages (like Fig. 12), the Bode and RMS plots (like Fig. 11,
//! logarithmic frequency axis with markers at the measured frequencies),
//! and the 1/4 Hz and 1 Hz tracking with its error (like Figs. 8-10).
//! Every title names the parameter set.

use crate::Error;
use crate::suite::{RunResult, Test};
use cosim::Setup;
use cosim::plot::{BLACK, PALETTE, RGBColor, Series, Style, canvas, err, panel, panel_styled};
use std::path::Path;

fn color(setup: &Setup, controller: &str) -> RGBColor {
    PALETTE[setup.spec.variants.iter().position(|v| v.key == controller).unwrap_or(0) % PALETTE.len()]
}

fn label(setup: &Setup, controller: &str) -> String {
    setup.spec.variant(controller).map_or(controller.to_owned(), |v| v.label.clone())
}

/// The plant's parameter set, for the titles.
fn set_name(setup: &Setup) -> String {
    setup.set("plant").map_or("defaults".to_owned(), |(n, _)| n.clone())
}

fn window(r: &RunResult, col: &str, from: f64, to: f64, scale: f64) -> Vec<(f64, f64)> {
    let t = &r.trace.time;
    let y = r.trace.column(col);
    t.iter().zip(y).filter(|(x, _)| **x >= from && **x <= to).map(|(x, v)| (*x, v * scale)).collect()
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The step plot's window: from 0.5 s before the step to past the slowest
/// controller's settling time (at least 4 s after the step).
pub fn step_window(steps: &[&RunResult]) -> (f64, f64) {
    let t0 = steps.first().map_or(5.0, |r| r.step_t0());
    let settled = steps.iter().filter_map(|r| r.step_metrics().settling).fold(4.0f64, f64::max);
    let end = steps.first().map_or(f64::INFINITY, |r| r.duration);
    (t0 - 0.5, (t0 + settled * 1.15 + 0.5).min(end))
}

pub fn step(setup: &Setup, results: &[RunResult], path: &Path) -> Result<(), Error> {
    let steps: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Step).collect();
    if steps.is_empty() {
        return Ok(());
    }
    let (from, to) = step_window(&steps);
    let root = canvas(path, (900, 700))?;
    let (top, bottom) = root.split_vertically(400);
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, window(steps[0], "theta_ref", from, to, DEG))];
    s.extend(steps.iter().map(|r| (label(setup, &r.controller), color(setup, &r.controller), window(r, "theta", from, to, DEG))));
    panel(&top, &format!("Step response (Eq. 9), {}", set_name(setup)), "t [s]", "theta [deg]", &s)?;
    let u: Vec<Series> =
        steps.iter().map(|r| (label(setup, &r.controller), color(setup, &r.controller), window(r, "u_v", from, to, 1.0))).collect();
    panel(&bottom, &format!("Valve command, {}", set_name(setup)), "t [s]", "u_v [V]", &u)?;
    root.present().map_err(err)
}

pub fn bode(setup: &Setup, results: &[RunResult], path: &Path) -> Result<(), Error> {
    let mut mag = Vec::new();
    let mut phase = Vec::new();
    let mut rms = Vec::new();
    for v in &setup.spec.variants {
        let pts: Vec<_> = results.iter().filter(|r| r.controller == v.key).filter_map(|r| r.frequency_point()).collect();
        if pts.is_empty() {
            continue;
        }
        let c = color(setup, &v.key);
        mag.push((v.label.clone(), c, pts.iter().map(|p| (p.frequency, p.magnitude_db)).collect()));
        phase.push((v.label.clone(), c, pts.iter().map(|p| (p.frequency, p.phase_deg)).collect()));
        rms.push((v.label.clone(), c, pts.iter().map(|p| (p.frequency, p.rms_error.to_degrees())).collect()));
    }
    if mag.is_empty() {
        return Ok(());
    }
    let root = canvas(path, (900, 950))?;
    let areas = root.split_evenly((3, 1));
    let style = Style { log_x: true, markers: true, ..Style::default() };
    let set = set_name(setup);
    panel_styled(&areas[0], &format!("Magnitude, {set}"), "f [Hz]", "|theta/theta_ref| [dB]", &mag, style)?;
    panel_styled(&areas[1], &format!("Phase, {set}"), "f [Hz]", "phase [deg]", &phase, style)?;
    panel_styled(&areas[2], &format!("RMS tracking error, {set}"), "f [Hz]", "RMS error [deg]", &rms, style)?;
    root.present().map_err(err)
}

pub fn tracking(setup: &Setup, results: &[RunResult], frequency: f64, path: &Path) -> Result<(), Error> {
    let runs: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Sine(frequency)).collect();
    if runs.is_empty() {
        return Ok(());
    }
    let (from, to) = (32.0, 40.0);
    let root = canvas(path, (900, 700))?;
    let (top, bottom) = root.split_vertically(400);
    let set = set_name(setup);
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, window(runs[0], "theta_ref", from, to, DEG))];
    s.extend(runs.iter().map(|r| (label(setup, &r.controller), color(setup, &r.controller), window(r, "theta", from, to, DEG))));
    panel(&top, &format!("Tracking at {frequency} Hz, {set}"), "t [s]", "theta [deg]", &s)?;
    let e: Vec<Series> = runs
        .iter()
        .map(|r| {
            let refs = window(r, "theta_ref", from, to, DEG);
            let th = window(r, "theta", from, to, DEG);
            (label(setup, &r.controller), color(setup, &r.controller), refs.iter().zip(&th).map(|(a, b)| (a.0, a.1 - b.1)).collect())
        })
        .collect();
    panel(&bottom, &format!("Tracking error, {set}"), "t [s]", "theta_ref - theta [deg]", &e)?;
    root.present().map_err(err)
}

/// The load step: the true angle's deviation from the held reference, and
/// the valve commands, from just before the step on.
pub fn disturbance(setup: &Setup, results: &[RunResult], path: &Path) -> Result<(), Error> {
    let runs: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Disturbance).collect();
    let Some(t0) = runs.first().and_then(|r| r.load_t0) else {
        return Ok(());
    };
    let (from, to) = (t0 - 0.5, runs[0].duration);
    let root = canvas(path, (900, 700))?;
    let (top, bottom) = root.split_vertically(400);
    let deviation = |r: &RunResult| -> Vec<(f64, f64)> {
        let (th, re) = (window(r, "theta", from, to, DEG), window(r, "theta_ref", from, to, DEG));
        th.iter().zip(&re).map(|(a, b)| (a.0, a.1 - b.1)).collect()
    };
    let s: Vec<Series> = runs.iter().map(|r| (label(setup, &r.controller), color(setup, &r.controller), deviation(r))).collect();
    panel(
        &top,
        &format!("Load step of -2 N m at {t0} s while holding -10 deg, {}", set_name(setup)),
        "t [s]",
        "theta - theta_ref [deg]",
        &s,
    )?;
    let u: Vec<Series> =
        runs.iter().map(|r| (label(setup, &r.controller), color(setup, &r.controller), window(r, "u_v", from, to, 1.0))).collect();
    panel(&bottom, &format!("Valve command, {}", set_name(setup)), "t [s]", "u_v [V]", &u)?;
    root.present().map_err(err)
}
