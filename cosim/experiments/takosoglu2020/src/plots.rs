//! SVG plots of the study (cosim::plot's style): the valve characteristic
//! (like Fig. 5), the open-loop step with its tangent (like Fig. 7), the
//! ramp's angle and error (like Fig. 8), the step responses side by side,
//! the black-box loop, and the limit cycles with their detuning.

use crate::Error;
use crate::campaign::{SETS, Study};
use crate::loops::LoopRun;
use cosim::plot::{BLACK, PALETTE, RGBColor, Series, canvas, err, panel};
use std::path::Path;

const DEG: f64 = 180.0 / std::f64::consts::PI;
const GREY: RGBColor = RGBColor(150, 150, 150);

fn label(study: &Study, variant: &str) -> String {
    study.spec().variant(variant).map_or(variant.to_owned(), |v| v.label.clone())
}

fn colour(variant: &str) -> RGBColor {
    match variant {
        "p" => PALETTE[0],
        "pi" => PALETTE[1],
        "pid" => PALETTE[2],
        "regulators" => PALETTE[4],
        "pid_error" => PALETTE[3],
        _ => PALETTE[5],
    }
}

fn column(r: &LoopRun, name: &str, scale: f64, offset: f64) -> Vec<(f64, f64)> {
    r.trace.time.iter().zip(r.trace.column(name)).map(|(t, v)| (*t, (v - offset) * scale)).collect()
}

pub fn characteristic(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 450))?;
    let mut s: Vec<Series> = Vec::new();
    for (k, (set, pts)) in study.characteristic.iter().enumerate() {
        s.push((format!("p1, {set}"), PALETTE[2 * k], pts.iter().map(|p| (p.0, p.1 * 1e-5)).collect()));
        s.push((format!("p2, {set}"), PALETTE[2 * k + 1], pts.iter().map(|p| (p.0, p.2 * 1e-5)).collect()));
    }
    let top = study.characteristic.iter().flat_map(|(_, p)| p.iter().map(|x| x.1.max(x.2) * 1e-5)).fold(0.0, f64::max);
    for u in [4.8, 5.2] {
        s.push((format!("{u} V"), GREY, vec![(u, 0.0), (u, top)]));
    }
    panel(&root, "MPYE blocked-port pressures (like Fig. 5): the useful band 4.8-5.2 V", "u [V]", "p, gauge [bar]", &s)?;
    root.present().map_err(err)
}

pub fn identification(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 800))?;
    let areas = root.split_evenly((2, 1));
    for ((set, i), area) in SETS.iter().zip(&study.identification).zip(&areas) {
        let r = &i.record;
        let tg = &i.tangent;
        let m = tg.model;
        let t_start = i.step.time + m.t0;
        let t_end = t_start + m.t;
        let lsq = i.least_squares.model;
        let y0 = tg.y0;
        let s: Vec<Series> = vec![
            ("phi_m, recorded".into(), BLACK, r.t.iter().zip(&r.y).map(|(t, y)| (*t, y * DEG)).collect()),
            ("tangent at the inflection".into(), PALETTE[0], vec![(t_start, tg.y0 * DEG), (t_end, tg.y_final * DEG)]),
            (
                "initial and final values".into(),
                GREY,
                vec![(r.t[0], tg.y0 * DEG), (t_start, tg.y0 * DEG), (t_end, tg.y_final * DEG), (r.t[r.t.len() - 1], tg.y_final * DEG)],
            ),
            (
                "least-squares FOPDT".into(),
                PALETTE[1],
                r.t.iter().map(|&t| (t, (y0 + lsq.step_response(i.step.size, t - i.step.time)) * DEG)).collect(),
            ),
        ];
        let title = format!(
            "{set}: valve step {} -> {} V (like Fig. 7): T0 = {:.3} s, T = {:.3} s",
            crate::campaign::STEP_FROM,
            crate::campaign::STEP_TO,
            m.t0,
            m.t
        );
        panel(area, &title, "t [s]", "phi_m [deg]", &s)?;
    }
    root.present().map_err(err)
}

/// Angle (and error or command) of runs of one experiment.
fn runs_plot(study: &Study, runs: &[&LoopRun], title: &str, lower: &str, path: &Path) -> Result<(), Error> {
    if runs.is_empty() {
        return Ok(());
    }
    let root = canvas(path, (900, 750))?;
    let (top, bottom) = root.split_vertically(420);
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, column(runs[0], "phi_ref", DEG, 0.0))];
    s.extend(runs.iter().map(|r| (label(study, &r.variant), colour(&r.variant), column(r, "phi_m", DEG, 0.0))));
    panel(&top, title, "t [s]", "phi_m [deg]", &s)?;
    let low: Vec<Series> = runs
        .iter()
        .map(|r| {
            let data = if lower == "error" {
                r.trace.time.iter().zip(r.error()).map(|(t, e)| (*t, e * DEG)).collect()
            } else {
                column(r, "u", 1.0, 0.0)
            };
            (label(study, &r.variant), colour(&r.variant), data)
        })
        .collect();
    let (name, unit) = if lower == "error" { ("Tracking error", "phi_ref - phi_m [deg]") } else { ("Valve command", "u [V]") };
    panel(&bottom, &format!("{name}, P-CAL"), "t [s]", unit, &low)?;
    root.present().map_err(err)
}

pub fn ramp(study: &Study, path: &Path) -> Result<(), Error> {
    let runs: Vec<&LoopRun> = ["p", "pi", "pid", "regulators"].iter().filter_map(|v| study.physical_run(v, "ramp")).collect();
    runs_plot(study, &runs, "Ramp 0 -> 20 deg in 10 s, then held (like Fig. 8), P-CAL", "error", path)
}

pub fn step(study: &Study, path: &Path) -> Result<(), Error> {
    let runs: Vec<&LoopRun> = ["p", "pi", "pid", "regulators"].iter().filter_map(|v| study.physical_run(v, "step")).collect();
    runs_plot(study, &runs, "Set-point step of 10 deg: P, PI, PID and two regulators, P-CAL", "u", path)
}

pub fn blackbox(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 700))?;
    let (top, bottom) = root.split_vertically(400);
    let Some(first) = study.blackbox.first() else { return Ok(()) };
    let mut s: Vec<Series> = vec![("reference".into(), BLACK, column(first, "phi_ref", 1.0, 0.0))];
    s.extend(study.blackbox.iter().map(|r| (label_bb(&r.variant), colour(&r.variant), column(r, "phi_m", 1.0, 0.0))));
    panel(&top, "The black-box loop: Z-N PID on the paper's FOPDT, unit step", "t [s]", "y [1]", &s)?;
    let u: Vec<Series> = study.blackbox.iter().map(|r| (label_bb(&r.variant), colour(&r.variant), column(r, "u", 1.0, 5.0))).collect();
    panel(&bottom, "Controller output about the operating point", "t [s]", "u - 5 V [V]", &u)?;
    root.present().map_err(err)
}

fn label_bb(variant: &str) -> String {
    if variant == "pid_error" { "derivative on the error".into() } else { "derivative on the measurement".into() }
}

pub fn limit_cycles(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 800))?;
    let areas = root.split_evenly((2, 1));
    for (set, area) in SETS.iter().zip(&areas) {
        let mut s: Vec<Series> = Vec::new();
        for (st, variant, d) in study.detuning.iter().filter(|(s, v, _)| s == set && v == "pid") {
            let _ = st;
            s.push(("reference".into(), BLACK, column(&d.first, "phi_ref", DEG, 0.0)));
            s.push((format!("{} at the Z-N gains", label(study, variant)), PALETTE[0], column(&d.first, "phi_m", DEG, 0.0)));
            if let Some(f) = d.factor.filter(|f| *f < 1.0) {
                s.push((format!("kp x {f:.3}"), PALETTE[2], column(&d.run, "phi_m", DEG, 0.0)));
            }
        }
        panel(area, &format!("{set}: PID at the Ziegler-Nichols gains of its own identification"), "t [s]", "phi_m [deg]", &s)?;
    }
    root.present().map_err(err)
}
