//! The study's numbers, formatted once for the terminal, the CSV files and
//! report.html (angles in degrees, the paper's unit).

use crate::campaign::{SETS, Study, VARIANTS};
use crate::loops::LoopRun;
use crate::paper;
use cosim::format::{fixed, sig};
use cosim::metrics::Indices;
use cosim::table::NA;
pub use cosim::table::Table;

const DEG: f64 = 180.0 / std::f64::consts::PI;

fn opt(v: Option<f64>, decimals: usize) -> String {
    v.map_or(NA.into(), |x| fixed(x, decimals))
}

pub fn identification(study: &Study) -> Table {
    let mut t = Table::new(
        "identification",
        "Identification of the open-loop valve step 5.0 -> 4.9 V (angle as the sensor reports it)",
        &[("set", ""), ("method", ""), ("k", "deg/V"), ("T", "s"), ("T0", "s"), ("T0/T", "1"), ("in 0.15-0.6", "")],
    );
    for (set, i) in SETS.iter().zip(&study.identification) {
        for (method, m) in [("tangent", i.tangent.model), ("least squares", i.least_squares.model)] {
            let r = m.t0 / m.t;
            let inside = (paper::RATIO_RANGE.0..=paper::RATIO_RANGE.1).contains(&r);
            t.rows.push(vec![
                (*set).into(),
                method.into(),
                fixed(m.k * DEG, 2),
                fixed(m.t, 3),
                fixed(m.t0, 3),
                fixed(r, 3),
                if inside { "yes" } else { "no" }.into(),
            ]);
        }
    }
    let p = paper::FOPDT;
    t.rows.push(vec![
        "paper".into(),
        "tangent".into(),
        // The paper states k = 0.021 with no unit: it cannot be set beside deg/V.
        NA.into(),
        fixed(p.t, 2),
        fixed(p.t0, 2),
        fixed(p.t0 / p.t, 3),
        "yes".into(),
    ]);
    t
}

/// The regulators' own step and the gains the study runs them with.
pub fn regulator_tuning(study: &Study) -> Table {
    let mut t = Table::new(
        "regulator-tuning",
        "The two regulators (P-CAL): their open-loop step of the pressure difference, its tangent model and Ziegler-Nichols PID, detuned where it cycles",
        &[
            ("method", ""),
            ("k", "deg/bar"),
            ("T", "s"),
            ("T0", "s"),
            ("T0/T", "1"),
            ("kp_p (rule)", "bar/deg"),
            ("Ti", "s"),
            ("Td", "s"),
            ("kp_p factor", "1"),
        ],
    );
    let r = &study.regulators;
    let factor = study.regulator_factor();
    let g = &study.regulator_gains;
    for (method, m) in [("tangent", r.tangent.model), ("least squares", r.least_squares.model)] {
        let tangent = method == "tangent";
        t.rows.push(vec![
            method.into(),
            fixed(m.k * 1e5 * DEG, 3),
            fixed(m.t, 3),
            fixed(m.t0, 3),
            fixed(m.t0 / m.t, 3),
            if tangent { sig6(g.kp * 1e-5 / DEG) } else { String::new() },
            if tangent { g.ti.map_or(NA.into(), sig6) } else { String::new() },
            if tangent { g.td.map_or(NA.into(), sig6) } else { String::new() },
            if tangent { opt(factor, 3) } else { String::new() },
        ]);
    }
    t
}

pub fn ziegler_nichols(study: &Study) -> Table {
    let mut t = Table::new(
        "ziegler-nichols",
        "Ziegler-Nichols step-response gains from the tangent models (a = k T0 / T)",
        &[("set", ""), ("controller", ""), ("form", ""), ("kp", "V/deg"), ("Ti", "s"), ("Td", "s")],
    );
    for (set, i) in SETS.iter().zip(&study.identification) {
        for (label, form, s) in crate::identification::tables(&i.tangent.model) {
            t.rows.push(vec![
                (*set).into(),
                label.into(),
                form.into(),
                sig6(s.kp / DEG),
                s.ti.map_or(NA.into(), sig6),
                s.td.map_or(NA.into(), sig6),
            ]);
        }
    }
    t
}

pub fn blackbox(study: &Study) -> Table {
    let mut t = Table::new(
        "blackbox",
        "The paper's black-box loop: Ziegler-Nichols PID on G(s) = k e^(-T0 s)/(T s + 1), unit step, Ts = 1 ms, filter Td/10",
        &[
            ("derivative on", ""),
            ("overshoot", "%"),
            ("decay ratio", "1"),
            ("settling 5 %", "s"),
            ("IAE", "s"),
            ("ISE", "s"),
            ("ITSE", "s2"),
            ("max |u - 5 V|", "V"),
        ],
    );
    for r in &study.blackbox {
        let m = r.step_metrics();
        let i = r.indices(0.05);
        let (lo, hi) = r.u_range();
        let kick = (hi - 5.0).abs().max((lo - 5.0).abs());
        let on = if r.variant == "pid_error" { "error" } else { "measurement" };
        t.rows.push(vec![
            on.into(),
            opt(m.map(|m| m.overshoot), 1),
            opt(r.decay_ratio(), 3),
            opt(m.and_then(|m| m.settling), 3),
            fixed(i.iae, 4),
            fixed(i.ise, 4),
            fixed(i.itse, 5),
            fixed(kick, 3),
        ]);
    }
    let b = paper::BLACKBOX;
    t.rows.push(vec![
        "reference (measurement)".into(),
        fixed(b[0], 0),
        fixed(b[1], 2),
        fixed(b[2], 2),
        fixed(b[3], 3),
        fixed(b[4], 3),
        fixed(b[5], 4),
        NA.into(),
    ]);
    t
}

fn label(study: &Study, variant: &str) -> String {
    study.spec().variant(variant).map_or(variant.to_owned(), |v| v.label.clone())
}

/// The physical loops' runs of `experiments`, in the tables' order: P, PI,
/// PID on the valve, then the two regulators.
fn physical_runs<'a>(study: &'a Study, experiments: &'a [&'a str]) -> impl Iterator<Item = (&'static str, &'a LoopRun)> + 'a {
    experiments.iter().flat_map(move |e| {
        VARIANTS.iter().map(|(v, _)| *v).chain(["regulators"]).filter_map(move |v| study.physical_run(v, e).map(|r| (v, r)))
    })
}

/// t_R of a run's indices: n/a on a ramp, which has no settling time.
fn settling_cell(r: &LoopRun, i: &Indices) -> String {
    if r.experiment == "ramp" { NA.to_owned() } else { opt(i.settling, 3) }
}

/// The paper's indices (Table 3's definitions) of a run, in degrees.
pub fn index_cells(r: &LoopRun) -> Vec<String> {
    let band = 0.5 / DEG; // settled within 0.5 deg
    let i = r.indices(band);
    let (lo, hi) = r.u_range();
    // The regulators command pressures, not the valve voltage u: its
    // control effort and range do not apply.
    let valve = r.variant != "regulators";
    let na = || NA.to_owned();
    vec![
        settling_cell(r, &i),
        fixed(i.e_st * DEG, 3),
        fixed(i.iae * DEG, 3),
        fixed(i.ise * DEG * DEG, 3),
        fixed(i.itse * DEG * DEG, 3),
        if valve { fixed(i.isc, 4) } else { na() },
        fixed(r.hold_amplitude() * DEG, 3),
        if valve { format!("{} - {}", fixed(lo, 2), fixed(hi, 2)) } else { na() },
    ]
}

pub const INDEX_HEADER: [(&str, &str); 10] = [
    ("controller", ""),
    ("test", ""),
    ("t_R (0.5 deg)", "s"),
    ("e_st", "deg"),
    ("IAE", "deg s"),
    ("ISE", "deg2 s"),
    ("ITSE", "deg2 s2"),
    ("ISC (u - 5 V)", "V2 s"),
    ("hold amplitude", "deg"),
    ("u range", "V"),
];

/// The indices of the runs on the true angle and on the measured one, side
/// by side: the conclusions are drawn on the true angle.
pub fn true_indices(study: &Study) -> Table {
    let mut t = Table::new(
        "true-indices",
        "The same runs judged on the true angle phi beside the measured phi_m the controller sees (P-CAL; the sensor's lag separates them)",
        &[
            ("controller", ""),
            ("test", ""),
            ("t_R true (0.5 deg)", "s"),
            ("e_st true", "deg"),
            ("IAE true", "deg s"),
            ("IAE measured", "deg s"),
            ("ISE true", "deg2 s"),
            ("ISE measured", "deg2 s"),
            ("ITSE true", "deg2 s2"),
            ("ITSE measured", "deg2 s2"),
        ],
    );
    let band = 0.5 / DEG;
    for (variant, r) in physical_runs(study, &["ramp", "step"]) {
        let (Some(tr), m) = (r.true_indices(band), r.indices(band)) else { continue };
        t.rows.push(vec![
            label(study, variant),
            r.experiment.clone(),
            settling_cell(r, &tr),
            fixed(tr.e_st * DEG, 3),
            fixed(tr.iae * DEG, 3),
            fixed(m.iae * DEG, 3),
            fixed(tr.ise * DEG * DEG, 3),
            fixed(m.ise * DEG * DEG, 3),
            fixed(tr.itse * DEG * DEG, 3),
            fixed(m.itse * DEG * DEG, 3),
        ]);
    }
    t
}

pub fn indices(study: &Study) -> Table {
    let mut t = Table::new(
        "indices",
        "The paper's indices on the pair (P-CAL, Ziegler-Nichols gains; the two regulators tuned on their own step)",
        &INDEX_HEADER,
    );
    for (variant, r) in physical_runs(study, &["ramp", "step"]) {
        let mut row = vec![label(study, variant), r.experiment.clone()];
        row.extend(index_cells(r));
        t.rows.push(row);
    }
    t
}

/// The step response of the physical loop in control-engineering terms
/// (the paper reports none; a user comparing controllers looks here first).
pub fn step_response(study: &Study) -> Table {
    let mut t = Table::new(
        "step-response",
        "The 10 deg step on the pair (P-CAL): overshoot, rise, 5 % settling and decay ratio of the measured angle phi_m and of the true angle phi",
        &[
            ("controller", ""),
            ("overshoot", "%"),
            ("overshoot true", "%"),
            ("rise 10-90 %", "s"),
            ("rise 10-90 % true", "s"),
            ("settling 5 %", "s"),
            ("settling 5 % true", "s"),
            ("decay ratio", "1"),
            ("decay ratio true", "1"),
            ("final", "deg"),
            ("final true", "deg"),
        ],
    );
    for (variant, r) in physical_runs(study, &["step"]) {
        let (m, tr) = (r.step_metrics(), r.step_metrics_of("phi"));
        let last = |c: &str| r.trace.get(c).and_then(|y| y.last().copied()).map_or(NA.to_owned(), |x| fixed(x * DEG, 3));
        t.rows.push(vec![
            label(study, variant),
            opt(m.map(|m| m.overshoot), 1),
            opt(tr.map(|m| m.overshoot), 1),
            opt(m.and_then(|m| m.rise_10_90), 3),
            opt(tr.and_then(|m| m.rise_10_90), 3),
            opt(m.and_then(|m| m.settling), 3),
            opt(tr.and_then(|m| m.settling), 3),
            opt(r.decay_ratio(), 3),
            opt(r.decay_ratio_of("phi"), 3),
            last("phi_m"),
            last("phi"),
        ]);
    }
    t
}

pub fn limit_cycles(study: &Study) -> Table {
    let mut t = Table::new(
        "limit-cycles",
        "Limit cycles at the Ziegler-Nichols gains (the last 4 s of the run), and the factor on kp that removes them",
        &[
            ("set", ""),
            ("controller", ""),
            ("test", ""),
            ("cycle amplitude", "deg"),
            ("cycle period", "s"),
            ("kp factor without a cycle", "1"),
        ],
    );
    for (set, variant, d) in &study.detuning {
        t.rows.push(vec![
            set.clone(),
            label(study, variant),
            d.run.experiment.clone(),
            d.cycle.map_or("none".into(), |c| fixed(c.amplitude * DEG, 3)),
            d.cycle.map_or(String::new(), |c| fixed(c.period, 3)),
            d.factor.map_or("none found".into(), |f| fixed(f, 3)),
        ]);
    }
    t
}

pub fn characteristic(study: &Study) -> Table {
    let mut t = Table::new(
        "characteristic",
        "Blocked-port pressures of the MPYE valve (the pair at rest)",
        &[("set", ""), ("u", "V"), ("p1", "bar"), ("p2", "bar")],
    );
    for (set, pts) in &study.characteristic {
        for (u, p1, p2) in pts {
            t.rows.push(vec![set.clone(), fixed(*u, 2), fixed(p1 * 1e-5, 4), fixed(p2 * 1e-5, 4)]);
        }
    }
    t
}

/// Whether the two regulators beat the single MPYE valve on the ramp, as
/// the paper's conclusion expects, in one sentence with the numbers.
pub fn regulators_verdict(study: &Study) -> String {
    let (Some(pid), Some(reg)) = (study.physical_run("pid", "ramp"), study.physical_run("regulators", "ramp")) else {
        return "The ramp was not run for both PID and the two regulators.".into();
    };
    // Judged on the true angle; the measured angle, which the lagging
    // sensor smooths, is quoted beside it.
    let (am, bm) = (pid.indices(0.5 / DEG), reg.indices(0.5 / DEG));
    let (a, b) = match (pid.true_indices(0.5 / DEG), reg.true_indices(0.5 / DEG)) {
        (Some(a), Some(b)) => (a, b),
        _ => (am, bm),
    };
    let ratio = b.iae / a.iae;
    let holds = ratio < 1.0;
    let percent = format!("{:.0} %", ratio * 100.0);
    let factor = study.regulator_factor();
    let tuning = match factor {
        Some(f) if f < 1.0 => {
            format!("the Ziegler-Nichols PID of their own step with kp_p at {} of the rule's (the full gain cycles)", fixed(f, 3))
        }
        Some(_) => "the Ziegler-Nichols PID of their own step".to_owned(),
        None => "the Ziegler-Nichols PID of their own step, which cycles at every gain tried".to_owned(),
    };
    format!(
        "Tuned like the valve ({tuning}), on the ramp and judged on the true angle, the two pressure regulators give an IAE of {} deg s \
         against {} deg s for the single MPYE valve's PID ({} of it; on the measured angle {} against {} deg s), and a hold amplitude \
         of {} against {} deg: the paper's expectation that two proportional pressure valves improve the accuracy {} in the model.",
        fixed(b.iae * DEG, 3),
        fixed(a.iae * DEG, 3),
        percent,
        fixed(bm.iae * DEG, 3),
        fixed(am.iae * DEG, 3),
        fixed(reg.hold_amplitude() * DEG, 3),
        fixed(pid.hold_amplitude() * DEG, 3),
        if holds { "holds" } else { "does not hold" }
    )
}

/// Each time series, written with units.
pub fn run_csv(r: &LoopRun) -> String {
    r.trace.to_csv()
}

pub fn file_name(r: &LoopRun) -> String {
    let set = if r.set.is_empty() { "blackbox".to_owned() } else { r.set.to_lowercase().replace('-', "_") };
    format!("{set}_{}_{}.csv", r.variant, r.experiment)
}

pub fn sig6(x: f64) -> String {
    sig(x, 6)
}

/// The identification against the paper's model, in one sentence: P-CAL's
/// tangent T and T0 beside the paper's, within 10 %. P-CAL was calibrated
/// on this step, so the sentence says that this checks the calibration.
pub fn identification_verdict(study: &Study) -> String {
    let Some(i) = study.identification_of("P-CAL") else {
        return "P-CAL was not identified.".into();
    };
    let (m, p) = (i.tangent.model, paper::FOPDT);
    let off = |a: f64, b: f64| (a - b) / b * 100.0;
    let (dt, dt0) = (off(m.t, p.t), off(m.t0, p.t0));
    let ok = dt.abs() <= 10.0 && dt0.abs() <= 10.0;
    format!(
        "Verdict: {}. P-CAL's tangent model has T = {} s ({dt:+.1} %) and T0 = {} s ({dt0:+.1} %) against the paper's {} s and {} s \
         (band: 10 %). P-CAL was calibrated on this very step, so this checks the calibration rather than the physics; \
         P-NOM, the uncalibrated plant, gives T0/T = {} outside the rule's range.",
        if ok { "reproduced" } else { "not reproduced" },
        fixed(m.t, 3),
        fixed(m.t0, 3),
        p.t,
        p.t0,
        study.identification_of("P-NOM").map_or(NA.to_owned(), |n| fixed(n.ratio(), 3))
    )
}

/// The black-box loop against the reference computed when the model was
/// specified: the largest relative difference of its six indices.
pub fn blackbox_verdict(study: &Study) -> String {
    let Some(r) = study.blackbox.iter().find(|r| r.variant != "pid_error") else {
        return "The black-box loop was not run.".into();
    };
    let (Some(m), Some(decay)) = (r.step_metrics(), r.decay_ratio()) else {
        return "Verdict: not reproduced: the black-box step has no overshoot or decay ratio.".into();
    };
    let i = r.indices(0.05);
    let ours = [m.overshoot, decay, m.settling.unwrap_or(f64::NAN), i.iae, i.ise, i.itse];
    let worst = ours.iter().zip(paper::BLACKBOX).map(|(a, b)| ((a - b) / b).abs() * 100.0).fold(0.0, f64::max);
    let ok = worst <= 5.0;
    format!(
        "Verdict: {}: the six indices of the derivative-on-measurement loop lie within {} % of the reference row (band: 5 %).",
        if ok { "reproduced" } else { "not reproduced" },
        fixed(worst, 1)
    )
}
