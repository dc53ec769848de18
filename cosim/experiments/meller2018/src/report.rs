//! The suite's numbers, formatted once: the same strings go to the
//! terminal, the metrics CSV files and the HTML report. Times come from a
//! 1 ms trace and are written to the millisecond; see `cosim::format`.

use crate::paper;
use crate::suite::{RECOVERY_BAND, RunResult, Test, WINDOW};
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

/// The disturbance columns after `controller`.
pub const DISTURBANCE_COLUMNS: [(&str, &str); 4] = [("peak_deviation", "deg"), ("iae", "deg.s"), ("recovery", "s"), ("max_u", "V")];

/// One disturbance run's rejection, written (empty for other runs).
pub fn disturbance_cells(r: &RunResult) -> Option<[String; 4]> {
    let d = r.rejection()?;
    Some([fixed(d.peak.to_degrees(), 3), fixed(d.iae.to_degrees(), 3), time(d.recovery), fixed(r.max_u_from(r.load_t0?), 3)])
}

/// `disturbance.csv`.
pub fn disturbance_csv(results: &[RunResult]) -> String {
    metrics_csv(&DISTURBANCE_COLUMNS, results.iter().filter_map(|r| Some((r, disturbance_cells(r)?.to_vec()))))
}

/// A metrics CSV: `controller`, then `columns` (name, unit); one row per
/// run with its cells.
fn metrics_csv<'a>(columns: &[(&str, &str)], rows: impl Iterator<Item = (&'a RunResult, Vec<String>)>) -> String {
    let mut s = String::from("controller");
    for (n, u) in columns {
        let _ = write!(s, ",{}", column(n, u));
    }
    s.push('\n');
    for (r, cells) in rows {
        let _ = writeln!(s, "{},{}", r.controller, cells.join(","));
    }
    s
}

/// Whether Table 2's disturbance row (PI and PI+FF fair, PI-P+FF good)
/// appears, metric by metric: PI-P+FF against the better of the other two
/// in peak deviation, IAE and recovery time, and whether PI and PI+FF are
/// alike (peaks within 25 %: the feedforward acts on the reference, not on
/// a load). The paper rates it without a test ("while not tested, also
/// theoretically allows for improved disturbance rejection"). None without
/// the three controllers' runs.
pub fn disturbance_verdict(results: &[RunResult]) -> Option<String> {
    let get = |key: &str| results.iter().find(|r| r.controller == key && r.test == Test::Disturbance).and_then(|r| r.rejection());
    let (pi, piff, pipff) = (get("pi")?, get("piff")?, get("pipff")?);
    let rec = |d: &crate::suite::Rejection| d.recovery.unwrap_or(f64::INFINITY);
    let metrics = [
        ("peak deviation", pipff.peak.to_degrees(), pi.peak.min(piff.peak).to_degrees(), "deg"),
        ("IAE", pipff.iae.to_degrees(), pi.iae.min(piff.iae).to_degrees(), "deg s"),
        ("recovery", rec(&pipff), rec(&pi).min(rec(&piff)), "s"),
    ];
    let (better, worse): (Vec<_>, Vec<_>) = metrics.iter().partition(|(_, c, o, _)| c < o);
    let say = |m: &[&(&str, f64, f64, &str)]| {
        m.iter().map(|(n, c, o, u)| format!("{n} {} against {} {u}", fixed(*c, 3), fixed(*o, 3))).collect::<Vec<_>>().join(", ")
    };
    let alike = (pi.peak - piff.peak).abs() <= 0.25 * pi.peak.max(piff.peak);
    let others = if alike { "PI and PI+FF alike, as the paper says" } else { "PI and PI+FF differ" };
    Some(match (better.is_empty(), worse.is_empty()) {
        (false, true) => format!("reproduced: PI-P+FF rejects the load best ({}); {others}", say(&better)),
        (true, _) => format!("not reproduced: PI-P+FF rejects the load worst ({}); {others}", say(&worse)),
        (false, false) => format!("partly reproduced: PI-P+FF is better in {} but worse in {}; {others}", say(&better), say(&worse)),
    })
}

/// The disturbance table for the terminal, beside the paper's ratings.
pub fn disturbance_table(setup: &Setup, results: &[RunResult]) -> String {
    let mut s = String::new();
    let rows: Vec<(&RunResult, [String; 4])> = results.iter().filter_map(|r| disturbance_cells(r).map(|c| (r, c))).collect();
    if rows.is_empty() {
        return s;
    }
    let _ = writeln!(
        s,
        "\nDisturbance rejection (holding -10 deg, a -2 N m load step at 5 s; paper: Table 2's last row; recovery to {} deg)",
        fixed(RECOVERY_BAND.to_degrees(), 1)
    );
    let _ =
        writeln!(s, "  {:<10} {:>10} {:>12} {:>12} {:>10} {:>7}", "", "peak [deg]", "IAE [deg s]", "recovery [s]", "max|u| [V]", "paper");
    for (r, c) in &rows {
        let (label, i) = controller(setup, &r.controller);
        let _ = writeln!(s, "  {label:<10} {:>10} {:>12} {:>12} {:>10} {:>7}", c[0], c[1], c[2], c[3], paper::DISTURBANCE_REJECTION[i]);
    }
    if let Some(v) = disturbance_verdict(results) {
        let _ = writeln!(s, "  verdict: {v}");
    }
    s
}

/// `step_metrics.csv`.
pub fn step_csv(results: &[RunResult]) -> String {
    metrics_csv(&STEP_COLUMNS, results.iter().filter(|r| r.test == Test::Step).map(|r| (r, step_cells(r).to_vec())))
}

/// `frequency_response.csv`.
pub fn frequency_csv(results: &[RunResult]) -> String {
    metrics_csv(&FREQUENCY_COLUMNS, results.iter().filter_map(|r| Some((r, frequency_cells(r, &r.frequency_point()?).to_vec()))))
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
            let v = if c[*col].is_empty() { cosim::table::NA } else { c[*col].as_str() };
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

/// The frequency points of each controller (0 PI, 1 PI+FF, 2 PI-P+FF), in
/// the order of frequency.
pub fn frequency_points(setup: &Setup, results: &[RunResult]) -> [Vec<FrequencyPoint>; 3] {
    let mut by: [Vec<FrequencyPoint>; 3] = Default::default();
    for r in results {
        if let Some(p) = r.frequency_point() {
            by[controller(setup, &r.controller).1].push(p);
        }
    }
    for points in &mut by {
        points.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    }
    by
}

/// Our value for a claim of the paper and whether it holds: (ours, verdict);
/// "n/a" where the runs lack the frequencies the claim needs.
pub fn claim_verdict(claim: &paper::Claim, points: &[Vec<FrequencyPoint>; 3]) -> (String, &'static str) {
    use paper::Check;
    let own = &points[claim.controller];
    let at = |hz: f64| own.iter().find(|p| (p.frequency - hz).abs() < 1e-9);
    let lag = |p: &FrequencyPoint| -p.phase_deg;
    let verdict = |ok: bool| if ok { "reproduced" } else { "not reproduced" };
    let na = ("n/a (not run)".to_owned(), "n/a");
    if own.is_empty() {
        return na;
    }
    match claim.check {
        Check::Crossing { lo, hi } => {
            let crossing = own.windows(2).find(|w| w[0].magnitude_db > -3.0 && w[1].magnitude_db <= -3.0).map(|w| {
                let (a, b) = (&w[0], &w[1]);
                a.frequency + (b.frequency - a.frequency) * (-3.0 - a.magnitude_db) / (b.magnitude_db - a.magnitude_db)
            });
            match crossing {
                Some(f) => (format!("{} Hz", fixed(f, 3)), verdict((lo..=hi).contains(&f))),
                None => ("no -3 dB crossing in the range run".to_owned(), "not reproduced"),
            }
        }
        Check::MagnitudeAt { hz, db, tol } => match at(hz) {
            Some(p) => (format!("{} dB", fixed(p.magnitude_db, 2)), verdict((p.magnitude_db - db).abs() <= tol)),
            None => na,
        },
        Check::LagAt { hz, deg, tol } => match at(hz) {
            Some(p) => (format!("{} deg", fixed(lag(p), 1)), verdict((lag(p) - deg).abs() <= tol)),
            None => na,
        },
        Check::RmsAboveBy { hz, deg } => {
            let upto: Vec<&FrequencyPoint> = own.iter().filter(|p| p.frequency <= hz + 1e-9).collect();
            match upto.iter().find(|p| p.rms_error.to_degrees() > deg) {
                Some(p) => (format!("{} deg at {} Hz", fixed(p.rms_error.to_degrees(), 2), sig(p.frequency, 4)), "reproduced"),
                None => {
                    let most = upto.iter().map(|p| p.rms_error.to_degrees()).fold(0.0, f64::max);
                    (format!("at most {} deg", fixed(most, 2)), "not reproduced")
                }
            }
        }
        Check::NearZeroDb { tol } => {
            let worst = own.iter().map(|p| p.magnitude_db.abs()).fold(0.0, f64::max);
            (format!("|magnitude| at most {} dB", fixed(worst, 2)), verdict(worst <= tol))
        }
        Check::LagBelow { deg } => {
            let worst = own.iter().map(lag).fold(f64::NEG_INFINITY, f64::max);
            (format!("lag at most {} deg", fixed(worst, 1)), verdict(worst < deg))
        }
        Check::RmsBelowMost { deg } => {
            let below = own.iter().filter(|p| p.rms_error.to_degrees() < deg).count();
            (format!("below {deg} deg at {below} of {}", own.len()), verdict(2 * below > own.len()))
        }
        Check::CloserToZeroDbThan { other } => {
            let mean = |ps: &[FrequencyPoint]| ps.iter().map(|p| p.magnitude_db.abs()).sum::<f64>() / ps.len() as f64;
            if points[other].is_empty() {
                return na;
            }
            let (a, b) = (mean(own), mean(&points[other]));
            (format!("mean |magnitude| {} dB against {} dB", fixed(a, 3), fixed(b, 3)), verdict(a < b))
        }
    }
}
