//! SVG plots of the study (cosim::plot's style): the TCP paths against
//! their references, joint 2's run with its errors, the pressures and mean
//! pressures on a circle, the torque loop's Bode plot, the stiffness
//! against the mean pressure, and the modelling point's error traces.

use crate::Error;
use crate::campaign::Study;
use crate::stiffness::{Mean, Stiffness};
use crate::tracking::TrackRun;
use cosim::plot::{BLACK, PALETTE, RGBColor, Series, Style, canvas, err, panel, panel_styled};
use std::path::Path;

const DEG: f64 = 180.0 / std::f64::consts::PI;
/// One stiffness measure of a result.
type KOf = fn(&Stiffness) -> f64;

const GREY: RGBColor = RGBColor(150, 150, 150);

/// The files and captions, in the report's order.
pub const FILES: [(&str, &str); 6] = [
    ("xy_path.svg", "TCP paths against their references (mode 1)"),
    ("joint2.svg", "Joint 2 over 10 deg with joint 1 held: angles and errors"),
    ("pressures.svg", "Pressures, their references and the pairs' mean pressures on the 0.5 Hz circle (mode 1 and mode 2)"),
    ("torque_bode.svg", "The torque loop tau/tau_d: magnitude and phase per joint, clamped, free and without the valve's lag"),
    ("stiffness.svg", "Stiffness against the mean pressure at the disturbance, per measure and joint"),
    ("modelling.svg", "TCP error on the 0.5 Hz circle with a force proportional to the pressure in plant, controller or both"),
];

fn series(r: &TrackRun, x: &str, y: &str, sx: f64, sy: f64) -> Vec<(f64, f64)> {
    let (a, b) = (r.trace.column(x), r.trace.column(y));
    a.iter().zip(b).map(|(u, v)| (u * sx, v * sy)).collect()
}

fn timed(r: &TrackRun, y: &[f64], scale: f64) -> Vec<(f64, f64)> {
    r.trace.time.iter().zip(y).map(|(t, v)| (*t, v * scale)).collect()
}

fn xy(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 700))?;
    let mut s: Vec<Series> = Vec::new();
    for (k, e) in ["circle_025", "circle_05", "line"].iter().enumerate() {
        if let Some(r) = study.track(e, "max_stiffness") {
            if k != 1 {
                s.push((format!("{e}, reference"), BLACK, series(r, "x_ref", "y_ref", 1e3, 1e3)));
            }
            s.push((format!("{e}, TCP"), PALETTE[k], series(r, "x_tcp", "y_tcp", 1e3, 1e3)));
        }
    }
    panel(&root, "TCP paths (5 cm circles at 0.25 and 0.5 Hz, a line), mode 1", "x [mm]", "y [mm]", &s)?;
    root.present().map_err(err)
}

fn joint2(study: &Study, path: &Path) -> Result<(), Error> {
    let Some(r) = study.track("joint2", "max_stiffness") else {
        return Ok(());
    };
    let root = canvas(path, (900, 750))?;
    let (top, bottom) = root.split_vertically(400);
    let s: Vec<Series> = vec![
        ("q2_ref".into(), BLACK, timed(r, r.trace.column("q2_ref"), DEG)),
        ("q2".into(), PALETTE[0], timed(r, r.trace.column("q2"), DEG)),
        ("q1_ref".into(), GREY, timed(r, r.trace.column("q1_ref"), DEG)),
        ("q1".into(), PALETTE[1], timed(r, r.trace.column("q1"), DEG)),
    ];
    panel(&top, "Joint 2 over 10 deg in 0-6 s, joint 1 held (mode 1)", "t [s]", "q [deg]", &s)?;
    let mut e: Vec<Series> = Vec::new();
    for (k, v) in ["max_stiffness", "fixed_mean"].iter().enumerate() {
        if let Some(r) = study.track("joint2", v) {
            e.push((format!("q2_ref - q2, {v}"), PALETTE[2 * k], timed(r, &r.joint_error(2), DEG)));
            e.push((format!("q1_ref - q1, {v}"), PALETTE[2 * k + 1], timed(r, &r.joint_error(1), DEG)));
        }
    }
    panel(&bottom, "Tracking errors", "t [s]", "error [deg]", &e)?;
    root.present().map_err(err)
}

fn pressures(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 1000))?;
    let areas = root.split_evenly((3, 1));
    for (area, v) in areas.iter().zip(["max_stiffness", "fixed_mean"]) {
        let Some(r) = study.track("circle_05", v) else {
            continue;
        };
        // The references first, in grey, so that the pressures are drawn over them.
        let mut s: Vec<Series> = Vec::new();
        for i in 1..=4 {
            s.push((format!("p{i}_d"), GREY, timed(r, r.trace.column(&format!("p{i}_d")), 1e-5)));
        }
        for i in 1..=4 {
            s.push((format!("p{i}"), PALETTE[i - 1], timed(r, r.trace.column(&format!("p{i}")), 1e-5)));
        }
        panel(area, &format!("Muscle pressures and references, 0.5 Hz circle, {v}"), "t [s]", "p, gauge [bar]", &s)?;
    }
    let mut m: Vec<Series> = Vec::new();
    for (k, v) in ["max_stiffness", "fixed_mean"].iter().enumerate() {
        if let Some(r) = study.track("circle_05", v) {
            for j in 1..=2 {
                m.push((format!("p_mean{j}, {v}"), PALETTE[2 * k + j - 1], timed(r, r.trace.column(&format!("p_mean{j}")), 1e-5)));
            }
        }
    }
    panel(&areas[2], "Mean pressure references of the pairs", "t [s]", "p_m [bar]", &m)?;
    root.present().map_err(err)
}

fn bode(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 800))?;
    let (top, bottom) = root.split_vertically(400);
    let style = Style { log_x: true, markers: true, points_only: 0 };
    let mut mag: Vec<Series> = Vec::new();
    let mut phase: Vec<Series> = Vec::new();
    for (k, s) in study.sweeps.iter().enumerate() {
        let name = format!("joint {}, {}", s.joint, s.condition.label());
        let c = PALETTE[k % PALETTE.len()];
        mag.push((name.clone(), c, s.points.iter().map(|p| (p.frequency, p.magnitude_db)).collect()));
        phase.push((name, c, s.points.iter().map(|p| (p.frequency, p.phase_deg)).collect()));
    }
    mag.push(("-3 dB".into(), GREY, vec![(1.0, -3.0), (100.0, -3.0)]));
    panel_styled(&top, "Torque loop tau/tau_d (mode 1): magnitude", "f [Hz]", "|tau/tau_d| [dB]", &mag, style)?;
    panel_styled(&bottom, "Torque loop tau/tau_d: phase", "f [Hz]", "phase [deg]", &phase, style)?;
    root.present().map_err(err)
}

fn stiffness(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 800))?;
    let areas = root.split_evenly((2, 1));
    for (area, joint) in areas.iter().zip([1, 2]) {
        let of: Vec<_> = study.stiffness.iter().filter(|s| s.joint == joint).collect();
        let mut s: Vec<Series> = Vec::new();
        let measures: [(&str, KOf); 3] = [
            ("static (loop opened)", Stiffness::k_static),
            ("under a 20 ms pulse", Stiffness::k_pulse),
            ("early (50 ms)", Stiffness::k_early),
        ];
        for (k, (name, k_of)) in measures.iter().enumerate() {
            let mut fixed: Vec<(f64, f64)> =
                of.iter().filter(|x| x.mean != Mean::MaxStiffness).map(|x| (x.p_mean * 1e-5, k_of(x))).collect();
            fixed.sort_by(|a, b| a.0.total_cmp(&b.0));
            s.push((format!("{name}, mode 2"), PALETTE[k], fixed));
            if let Some(x) = of.iter().find(|x| x.mean == Mean::MaxStiffness) {
                s.push((format!("{name}, mode 1"), PALETTE[k + 3], vec![(x.p_mean * 1e-5, k_of(x))]));
            }
        }
        let style = Style { log_x: false, markers: true, points_only: 0 };
        panel_styled(
            area,
            &format!("Joint {joint}: stiffness tau_ext/deflection against the mean pressure"),
            "p_m at the disturbance [bar]",
            "K [N m/rad]",
            &s,
            style,
        )?;
    }
    root.present().map_err(err)
}

fn modelling(study: &Study, path: &Path) -> Result<(), Error> {
    let root = canvas(path, (900, 450))?;
    let mut s: Vec<Series> = Vec::new();
    for (k, v) in ["max_stiffness", "plant_proportional", "controller_proportional", "both_proportional"].iter().enumerate() {
        if let Some(r) = study.track("circle_05", v) {
            s.push((v.to_string(), PALETTE[k], timed(r, &r.tcp_error(), 1e3)));
        }
    }
    panel(&root, "TCP error on the 0.5 Hz circle: the paper's force law or F = p A", "t [s]", "|TCP - reference| [mm]", &s)?;
    root.present().map_err(err)
}

/// Every plot into `out`.
pub fn all(study: &Study, out: &Path) -> Result<(), Error> {
    xy(study, &out.join(FILES[0].0))?;
    joint2(study, &out.join(FILES[1].0))?;
    pressures(study, &out.join(FILES[2].0))?;
    bode(study, &out.join(FILES[3].0))?;
    stiffness(study, &out.join(FILES[4].0))?;
    modelling(study, &out.join(FILES[5].0))?;
    Ok(())
}
