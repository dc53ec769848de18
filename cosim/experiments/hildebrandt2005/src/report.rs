//! The study's numbers as tables (cosim::table), formatted once for the
//! terminal, the CSV files and report.html: angles in deg or mrad,
//! distances in mm, pressures in bar, frequencies in Hz.

use crate::campaign::Study;
use crate::paper;
use crate::stiffness::{self, Mean};
use crate::torque;
use crate::tracking::{self, TrackRun};
use cosim::format::fixed;
use cosim::table::Table;

const DEG: f64 = 180.0 / std::f64::consts::PI;

fn opt(v: Option<f64>, decimals: usize) -> String {
    v.map_or(cosim::table::NA.into(), |x| fixed(x, decimals))
}

pub fn bandwidth(study: &Study) -> Table {
    let mut t = Table::new(
        "torque-bandwidth",
        &format!(
            "Torque loop tau/tau_d, mode 1, demand amplitude {} N m: -3 dB bandwidth against the paper's {} Hz aim and the valve's {} Hz",
            torque::TAU_AMPLITUDE,
            paper::TORQUE_BANDWIDTH_AIM,
            paper::VALVE_BANDWIDTH
        ),
        &[
            ("joint", ""),
            ("condition", ""),
            ("bandwidth", "Hz"),
            ("of the 20 Hz aim", "%"),
            ("|tau/tau_d| at 20 Hz", "dB"),
            ("phase at 20 Hz", "deg"),
            ("|tau/tau_d| at 100 Hz", "dB"),
        ],
    );
    for s in &study.sweeps {
        let at = |f: f64| s.at(f);
        t.rows.push(vec![
            s.joint.to_string(),
            s.condition.label().into(),
            opt(s.bandwidth(), 1),
            opt(s.bandwidth().map(|b| 100.0 * b / paper::TORQUE_BANDWIDTH_AIM), 0),
            opt(at(20.0).map(|p| p.magnitude_db), 2),
            opt(at(20.0).map(|p| p.phase_deg), 1),
            opt(at(100.0).map(|p| p.magnitude_db), 2),
        ]);
    }
    t
}

pub fn frequency_response(study: &Study) -> Table {
    let mut t = Table::new(
        "torque-frequency-response",
        "Torque loop frequency response, every test frequency",
        &[("joint", ""), ("condition", ""), ("frequency", "Hz"), ("magnitude", "dB"), ("phase", "deg")],
    );
    for s in &study.sweeps {
        for p in &s.points {
            t.rows.push(vec![
                s.joint.to_string(),
                s.condition.key().into(),
                fixed(p.frequency, 1),
                fixed(p.magnitude_db, 3),
                fixed(p.phase_deg, 2),
            ]);
        }
    }
    t
}

fn track_cells(r: &TrackRun) -> Vec<String> {
    let e = r.tcp_errors();
    let (lo, hi) = r.p_d_range();
    vec![
        fixed(e.rms * 1e3, 4),
        fixed(e.max * 1e3, 4),
        fixed(r.joint_errors(1).rms * DEG, 4),
        fixed(r.joint_errors(2).rms * DEG, 4),
        fixed(r.joint_errors(2).max * DEG, 4),
        fixed(lo * 1e-5, 3),
        fixed(hi * 1e-5, 3),
    ]
}

const TRACK_HEADER: [(&str, &str); 10] = [
    ("experiment", ""),
    ("variant", ""),
    ("from", "s"),
    ("TCP RMS error", "mm"),
    ("TCP max error", "mm"),
    ("q1 RMS error", "deg"),
    ("q2 RMS error", "deg"),
    ("q2 max error", "deg"),
    ("min p_d", "bar"),
    ("max p_d", "bar"),
];

/// Tracking under the paper's two mean-pressure choices (mode 1, mode 2).
pub fn tracking(study: &Study) -> Table {
    let mut t = Table::new(
        "tracking",
        "Tracking: joint 2 over 10 deg, TCP circles of 5 cm at 0.25 and 0.5 Hz, a 7.1 cm line (errors from `from` on)",
        &TRACK_HEADER,
    );
    for experiment in std::iter::once(tracking::JOINT_EXPERIMENT).chain(tracking::TCP_EXPERIMENTS) {
        for variant in ["max_stiffness", "fixed_mean"] {
            if let Some(r) = study.track(experiment, variant) {
                let mut row = vec![experiment.to_owned(), variant.to_owned(), fixed(r.from(), 1)];
                row.extend(track_cells(r));
                t.rows.push(row);
            }
        }
    }
    t
}

/// The modelling point: the TCP error of each proportional-force variant
/// against the paper's model in plant and controller.
pub fn modelling(study: &Study) -> Table {
    let mut t = Table::new(
        "modelling",
        "The modelling point: a force proportional to the pressure (F = p A) in the plant, in the controller's model, or in both, against the paper's law in both (mode 1)",
        &[
            ("experiment", ""),
            ("variant", ""),
            ("TCP RMS error", "mm"),
            ("TCP max error", "mm"),
            ("RMS against the paper's law", "1"),
            ("max against the paper's law", "1"),
        ],
    );
    for experiment in std::iter::once(tracking::JOINT_EXPERIMENT).chain(tracking::TCP_EXPERIMENTS) {
        let Some(base) = study.track(experiment, "max_stiffness") else {
            continue;
        };
        let b = base.tcp_errors();
        for variant in ["max_stiffness", "plant_proportional", "controller_proportional", "both_proportional"] {
            if let Some(r) = study.track(experiment, variant) {
                let e = r.tcp_errors();
                t.rows.push(vec![
                    experiment.into(),
                    variant.into(),
                    fixed(e.rms * 1e3, 4),
                    fixed(e.max * 1e3, 4),
                    fixed(e.rms / b.rms, 3),
                    fixed(e.max / b.max, 3),
                ]);
            }
        }
    }
    t
}

pub fn stiffness(study: &Study) -> Table {
    let mut t = Table::new(
        "stiffness",
        &format!(
            "Stiffness at the neutral pose under {} N m of external torque: early ({} ms after a step), peak under a {} ms pulse, static with the references frozen at the step (b_j = {} N m s/rad); K = tau/deflection. The settled deflection with the loop closed is set by K_P",
            stiffness::TAU,
            stiffness::EARLY * 1e3,
            stiffness::PULSE * 1e3,
            stiffness::B_FROZEN
        ),
        &[
            ("joint", ""),
            ("mean pressure", ""),
            ("p_m at the step", "bar"),
            ("early deflection", "mrad"),
            ("K early", "N.m/rad"),
            ("pulse peak", "mrad"),
            ("K pulse", "N.m/rad"),
            ("static deflection", "mrad"),
            ("K static", "N.m/rad"),
            ("settled deflection", "mrad"),
            ("M(q)^-1 tau/K_P", "mrad"),
        ],
    );
    for s in &study.stiffness {
        t.rows.push(vec![
            s.joint.to_string(),
            s.mean.label(),
            fixed(s.p_mean * 1e-5, 3),
            fixed(s.early * 1e3, 4),
            fixed(s.k_early(), 1),
            fixed(s.pulse_peak * 1e3, 4),
            fixed(s.k_pulse(), 1),
            fixed(s.frozen * 1e3, 4),
            fixed(s.k_static(), 1),
            fixed(s.settled * 1e3, 4),
            fixed(stiffness::settled_prediction(s.joint, study.k_p, s.settled_q) * 1e3, 4),
        ]);
    }
    t
}

/// The stiffness verdict in one sentence per joint.
pub fn stiffness_verdict(study: &Study) -> String {
    [1, 2]
        .iter()
        .map(|&j| {
            let m1 = study.stiffness.iter().find(|s| s.joint == j && s.mean == Mean::MaxStiffness);
            let holds = study.max_stiffness_is_stiffest(j);
            match m1 {
                Some(m) => format!(
                    "Joint {j}: the maximum-stiffness mean pressure ({} bar at the step) is {} in all three measures (K = {} / {} / {} N m/rad early / pulse / static).",
                    fixed(m.p_mean * 1e-5, 2),
                    if holds { "the stiffest" } else { "not the stiffest" },
                    fixed(m.k_early(), 0),
                    fixed(m.k_pulse(), 0),
                    fixed(m.k_static(), 0)
                ),
                None => format!("Joint {j}: not run."),
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Each tracking run's trace, every 10th sample.
pub fn run_file(r: &TrackRun) -> String {
    format!("{}_{}.csv", r.experiment, r.variant)
}
