//! The suite's numbers, formatted once: the same strings go to the
//! terminal, the metrics CSV files and the HTML report. Times come from a
//! 1 ms trace and are written to the millisecond; see `cosim::format`.

use crate::paper;
use crate::suite::{RunResult, Test, WINDOW};
use cosim::Setup;
use cosim::format::{column, fixed, sig};
use cosim::metrics::FrequencyPoint;
use std::fmt::Write;

/// The label of a controller (its variant) and its row in the paper's tables.
pub fn controller(setup: &Setup, key: &str) -> (String, usize) {
    let i = setup.spec.variants.iter().position(|v| v.key == key).unwrap_or(0);
    (setup.spec.variants.get(i).map_or(key.to_owned(), |v| v.label.clone()), i)
}

fn time(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| fixed(x, 3))
}

/// The step metrics: (name, unit) of each column after `controller`.
pub const STEP_COLUMNS: [(&str, &str); 6] =
    [("rise_0_100", "s"), ("rise_10_90", "s"), ("delay", "s"), ("settling_5pct", "s"), ("overshoot", "%"), ("max_u", "V")];

/// One step run's metrics, written.
pub fn step_cells(r: &RunResult) -> [String; 6] {
    let m = r.step_metrics();
    [time(m.rise), time(m.rise_10_90), time(m.delay), time(m.settling), fixed(m.overshoot, 2), fixed(r.max_u(), 3)]
}

/// The frequency-response columns after `controller`.
pub const FREQUENCY_COLUMNS: [(&str, &str); 5] =
    [("frequency", "Hz"), ("magnitude", "dB"), ("phase", "deg"), ("rms_error", "deg"), ("max_u", "V")];

pub fn frequency_cells(r: &RunResult, p: &FrequencyPoint) -> [String; 5] {
    [sig(p.frequency, 6), fixed(p.magnitude_db, 2), fixed(p.phase_deg, 1), fixed(p.rms_error.to_degrees(), 3), fixed(r.max_u(), 3)]
}

/// The range of p_m/p_s over the analysis window, in %.
pub fn pressure_range(setup: &Setup, r: &RunResult) -> (f64, f64) {
    let p_s = setup.set("plant").and_then(|(_, v)| v.iter().find(|(n, _)| n == "p_s")).and_then(|(_, v)| v.as_f64());
    let p_s = p_s.or_else(|| setup.fmu("plant").ok()?.md.variable("p_s")?.numeric_start()).unwrap_or(f64::NAN);
    let w = cosim::metrics::analysis_window(&r.trace.time, r.duration, WINDOW);
    let pm = &r.trace.column("p_m")[w..];
    let (lo, hi) = pm.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    (lo / p_s * 100.0, hi / p_s * 100.0)
}

/// `step_metrics.csv`.
pub fn step_csv(results: &[RunResult]) -> String {
    let mut s = String::from("controller");
    for (n, u) in STEP_COLUMNS {
        let _ = write!(s, ",{}", column(n, u));
    }
    s.push('\n');
    for r in results.iter().filter(|r| r.test == Test::Step) {
        let _ = writeln!(s, "{},{}", r.controller, step_cells(r).join(","));
    }
    s
}

/// `frequency_response.csv`.
pub fn frequency_csv(results: &[RunResult]) -> String {
    let mut s = String::from("controller");
    for (n, u) in FREQUENCY_COLUMNS {
        let _ = write!(s, ",{}", column(n, u));
    }
    s.push('\n');
    for r in results {
        if let Some(p) = r.frequency_point() {
            let _ = writeln!(s, "{},{}", r.controller, frequency_cells(r, &p).join(","));
        }
    }
    s
}

/// The rows of Table 2 of the paper, in the order of [`paper::TABLE2`]'s
/// columns: (label, index into `step_cells`).
pub const TABLE2_ROWS: [(&str, usize); 4] =
    [("rise time 0-100 % [s]", 0), ("delay time 50 % [s]", 2), ("settling time 5 % [s]", 3), ("max overshoot [%]", 4)];

pub fn step_table(setup: &Setup, results: &[RunResult]) -> String {
    let mut s = String::new();
    let steps: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Step).collect();
    if steps.is_empty() {
        return s;
    }
    let cells: Vec<[String; 6]> = steps.iter().map(|r| step_cells(r)).collect();
    let _ = writeln!(s, "Step response (Eq. 9, -15 -> -5 deg, times from t0 = 5 s; paper: Table 2 of Meller 2018)");
    let _ = write!(s, "{:<28}", "");
    for r in &steps {
        let _ = write!(s, "{:>10} {:>7}", controller(setup, &r.controller).0, "paper");
    }
    let _ = writeln!(s);
    for (k, (label, col)) in TABLE2_ROWS.iter().enumerate() {
        let _ = write!(s, "{label:<28}");
        for (r, c) in steps.iter().zip(&cells) {
            let v = if c[*col].is_empty() { "n/a" } else { c[*col].as_str() };
            let _ = write!(s, "{:>10} {:>7.2}", v, paper::TABLE2[controller(setup, &r.controller).1][k]);
        }
        let _ = writeln!(s);
    }
    for (label, col) in [("rise time 10-90 % [s]", 1), ("max |u_v| after t0 [V]", 5)] {
        let _ = write!(s, "{label:<28}");
        for c in &cells {
            let _ = write!(s, "{:>10} {:>7}", c[col], "");
        }
        let _ = writeln!(s);
    }
    s
}

pub fn frequency_table(setup: &Setup, results: &[RunResult]) -> String {
    let mut s = String::new();
    for v in &setup.spec.variants {
        let rows: Vec<(&RunResult, FrequencyPoint)> =
            results.iter().filter(|r| r.controller == v.key).filter_map(|r| r.frequency_point().map(|p| (r, p))).collect();
        if rows.is_empty() {
            continue;
        }
        let (label, index) = controller(setup, &v.key);
        let _ = writeln!(s, "\nFrequency response, {label} (10 deg peak-to-peak around -10 deg, last 16 s of 40 s)");
        let _ = writeln!(s, "  paper: {}", paper::OBSERVATIONS[index]);
        let _ = writeln!(
            s,
            "  {:>8} {:>9} {:>11} {:>9} {:>10} {:>15}",
            "f [Hz]", "mag [dB]", "phase [deg]", "RMS [deg]", "max|u| [V]", "p_m/p_s [%]"
        );
        for (r, p) in rows {
            let c = frequency_cells(r, &p);
            let (lo, hi) = pressure_range(setup, r);
            let _ = writeln!(s, "  {:>8} {:>9} {:>11} {:>9} {:>10} {:>7.0} - {:<5.0}", c[0], c[1], c[2], c[3], c[4], lo, hi);
        }
    }
    s
}
