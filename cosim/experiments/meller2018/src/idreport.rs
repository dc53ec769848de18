//! What `cosim meller identify` writes to out/meller2018/identification/:
//! the data and the model as CSV with units, the plots like Figs. 6 and 7,
//! a summary table and report.html.

use crate::Error;
use crate::identify::{self, Alpha0Fit, CvFit, LEVEL, NoLoadTest, VolumeData};
use cosim::format::{column, fixed, sig};
use cosim::plot::{PALETTE, Series, Style, canvas, err, panel_styled};
use cosim::report::{Cell, Page, command_line};
use hydraulics::servovalve::C_V_DISPLAY;
use mckibben::MuscleArmGeometry;
use std::path::Path;

const DEG: f64 = 180.0 / std::f64::consts::PI;
/// m³/s per V → L/min/V.
const LPM: f64 = 6e4;

fn write(out: &Path, name: &str, text: &str) -> Result<(), Error> {
    let path = out.join(name);
    std::fs::write(&path, text).map_err(|e| Error::io(&path, e))
}

/// What was identified, for the summary and the page.
#[derive(Default)]
pub struct Results {
    /// Where the data came from ("the plant FMU (virtual experiment)" or the CSV file).
    pub alpha0: Option<(Alpha0Fit, VolumeData, String)>,
    /// Fitting V_in (∫ q_v) instead of V_m, where the data has it.
    pub alpha0_from_valve: Option<Alpha0Fit>,
    pub cv: Option<(CvFit, Vec<NoLoadTest>, String)>,
    /// The FMU's own values (α0, c_v), to compare.
    pub fmu_alpha0: f64,
    pub fmu_cv: f64,
    pub set: String,
}

pub fn alpha0_files(out: &Path, geometry: &MuscleArmGeometry, fit: &Alpha0Fit, data: &VolumeData, set: &str) -> Result<(), Error> {
    let first = data.theta[0];
    let model = |t: f64| identify::delivered_volume(geometry, fit.alpha0, t, first);
    let mut csv = format!("{},{},{}\n", column("theta", "deg"), column("volume", "ml"), column("model", "ml"));
    for (t, v) in data.theta.iter().zip(&data.volume) {
        csv.push_str(&format!("{},{},{}\n", sig(t * DEG, 10), sig(v * 1e6, 10), sig(model(*t) * 1e6, 10)));
    }
    write(out, "alpha0_volume.csv", &csv)?;
    let path = out.join("alpha0.svg");
    let root = canvas(&path, (800, 450))?;
    let step = (data.theta.len() / 60).max(1);
    let points: Vec<(f64, f64)> = data.theta.iter().zip(&data.volume).step_by(step).map(|(t, v)| (t * DEG, v * 1e6)).collect();
    let (lo, hi) = (data.theta[0], data.theta[data.theta.len() - 1]);
    let line: Vec<(f64, f64)> = (0..=200).map(|k| lo + (hi - lo) * k as f64 / 200.0).map(|t| (t * DEG, model(t) * 1e6)).collect();
    let series: Vec<Series> =
        vec![("data".into(), PALETTE[1], points), (format!("Eq. 8, alpha0 {} deg", fixed(fit.alpha0 * DEG, 2)), PALETTE[0], line)];
    panel_styled(
        &root,
        &format!("Volume delivered against arm angle (like Fig. 6), {set}"),
        "arm angle [deg]",
        "volume delivered [ml]",
        &series,
        Style { points_only: 1, ..Style::default() },
    )?;
    root.present().map_err(err)
}

pub fn cv_files(out: &Path, fit: &CvFit, tests: &[NoLoadTest], set: &str) -> Result<(), Error> {
    let mut csv = [
        column("p_s", "bar"),
        column("q_sat", "L/min"),
        column("u_plus", "V"),
        column("u_minus", "V"),
        column("K_q0", "L/min/V"),
        column("model", "L/min/V"),
    ]
    .join(",");
    csv.push('\n');
    for g in &fit.points {
        let model = fit.c_v * (g.p_s / 2.0).sqrt();
        csv.push_str(&format!(
            "{},{},{},{},{},{}\n",
            sig(g.p_s / 1e5, 10),
            sig(g.q_sat * LPM, 8),
            sig(g.u_plus, 8),
            sig(g.u_minus, 8),
            sig(g.gain * LPM, 8),
            sig(model * LPM, 8)
        ));
    }
    write(out, "cv_gains.csv", &csv)?;
    // The highest pressure's test, like Fig. 7 (a).
    let Some((k, test)) = tests.iter().enumerate().max_by(|a, b| a.1.p_s.total_cmp(&b.1.p_s)) else { return Ok(()) };
    let mut csv = format!("{},{},{}\n", column("time", "s"), column("u_v", "V"), column("q_v", "L/min"));
    for ((t, u), q) in test.time.iter().zip(&test.command).zip(&test.flow) {
        csv.push_str(&format!("{},{},{}\n", sig(*t, 10), sig(*u, 10), sig(q * LPM, 10)));
    }
    write(out, "cv_no_load_flow.csv", &csv)?;
    let g = fit.points.iter().find(|g| g.p_s == test.p_s).copied().unwrap_or(fit.points[k.min(fit.points.len() - 1)]);
    let path = out.join("cv.svg");
    let root = canvas(&path, (900, 820))?;
    let (top, bottom) = root.split_vertically(420);
    let s = identify::NO_LOAD_FROM;
    let from = test.time.partition_point(|&t| t < s);
    let flow: Vec<(f64, f64)> = test.command[from..].iter().zip(&test.flow[from..]).map(|(u, q)| (*u, q * LPM)).collect();
    let level = LEVEL * g.q_sat * LPM;
    let a: Vec<Series> = vec![
        ("+-40 % points".into(), PALETTE[0], vec![(g.u_minus, -level), (g.u_plus, level)]),
        (format!("no-load flow, {} bar", fixed(test.p_s / 1e5, 2)), PALETTE[1], flow),
        (
            format!("gain {} L/min/V", fixed(g.gain * LPM, 3)),
            PALETTE[0],
            vec![(g.u_minus * 1.6, -level * 1.6), (g.u_plus * 1.6, level * 1.6)],
        ),
    ];
    panel_styled(
        &top,
        &format!("(a) No-load flow against command (like Fig. 7 a), {set}"),
        "commanded valve voltage [V]",
        "valve no-load flow [L/min]",
        &a,
        Style { points_only: 1, ..Style::default() },
    )?;
    let p_max = fit.points.iter().map(|g| g.p_s).fold(0.0, f64::max) * 1.1;
    let data: Vec<(f64, f64)> = fit.points.iter().map(|g| (g.p_s / 1e5, g.gain * LPM)).collect();
    let model: Vec<(f64, f64)> = (0..=100).map(|k| p_max * k as f64 / 100.0).map(|p| (p / 1e5, fit.c_v * (p / 2.0).sqrt() * LPM)).collect();
    let b: Vec<Series> =
        vec![("flow gain data".into(), PALETTE[1], data), (format!("Eq. 5, c_v {}", fixed(fit.c_v * C_V_DISPLAY.1, 3)), PALETTE[0], model)];
    panel_styled(
        &bottom,
        &format!("(b) Null flow gain against supply pressure (like Fig. 7 b), {set}"),
        "supply pressure [bar]",
        "flow gain [L/min/V]",
        &b,
        Style { points_only: 1, ..Style::default() },
    )?;
    root.present().map_err(err)
}

/// The summary rows: quantity, identified, ±95 %, unit, the FMU's value, the paper's.
pub fn summary(r: &Results) -> Vec<[String; 7]> {
    let mut rows = Vec::new();
    if let Some((f, _, from)) = &r.alpha0 {
        rows.push([
            "alpha0".into(),
            fixed(f.alpha0 * DEG, 4),
            fixed(f.ci95 * DEG, 4),
            "deg".into(),
            fixed(r.fmu_alpha0 * DEG, 4),
            "29.7".into(),
            from.clone(),
        ]);
    }
    if let Some((f, _, from)) = &r.cv {
        rows.push([
            "c_v".into(),
            fixed(f.c_v * C_V_DISPLAY.1, 5),
            fixed(f.ci95 * C_V_DISPLAY.1, 5),
            "L/min/(V sqrt(bar))".into(),
            fixed(r.fmu_cv * C_V_DISPLAY.1, 5),
            "1.34".into(),
            from.clone(),
        ]);
    }
    rows
}

pub fn summary_csv(r: &Results) -> String {
    let mut s = "quantity [1],identified [unit],ci95 [unit],unit [1],fmu [unit],paper [unit],data [1]\n".to_owned();
    for row in summary(r) {
        let quoted: Vec<String> = row.iter().map(|c| if c.contains(',') { format!("\"{c}\"") } else { c.clone() }).collect();
        s.push_str(&quoted.join(","));
        s.push('\n');
    }
    s
}

pub fn page(r: &Results, setup: &cosim::Setup, out: &Path) -> Result<std::path::PathBuf, Error> {
    let mut p = Page::new(&format!("Meller et al. 2018: identification of alpha0 and c_v ({})", r.set));
    p.explain_sets(setup)?;
    p.paragraph("The two identifications of the paper's section 4, as virtual experiments on the plant FMU or on a user's measurements, fitted by Levenberg-Marquardt least squares (cosim::fit); the intervals are 95 % confidence intervals from the Jacobian, sigma^2 (J^T J)^-1 with Student's t.");
    p.note(&format!("Made by the command {}.", command_line()));
    let header = ["quantity", "identified", "± 95 %", "unit", "the FMU's value", "paper", "data"];
    let rows: Vec<Vec<Cell>> = summary(r)
        .into_iter()
        .map(|row| {
            row.into_iter()
                .enumerate()
                .map(|(k, c)| if (1..=2).contains(&k) || (4..=5).contains(&k) { Cell::number(c) } else { Cell::text(c) })
                .collect()
        })
        .collect();
    p.table("identified", "Identified parameters", &header, &rows);
    if let Some((f, data, from)) = &r.alpha0 {
        p.heading("Braid angle alpha0 (section 4.1, Eq. 8)");
        p.paragraph(&format!(
            "Data: {from}; {} angle-volume pairs from {} to {} deg. Fit: alpha0 = {} ± {} deg, RMS residual {} ml, {} iterations ({}).",
            data.theta.len(),
            fixed(data.theta[0] * DEG, 2),
            fixed(data.theta[data.theta.len() - 1] * DEG, 2),
            fixed(f.alpha0 * DEG, 4),
            fixed(f.ci95 * DEG, 4),
            sig(f.rms * 1e6, 3),
            f.solution.iterations,
            f.solution.stop
        ));
        if let Some(v) = &r.alpha0_from_valve {
            p.note(&format!(
                "A flowmeter at the valve reads the integral of q_v (V_in), which also holds the oil compressed as the pressure rises with the arm (M-CAL's effective bulk modulus is soft, section 5 of docs/meller2018.md). Fitting V_in instead of the muscle volume V_m gives alpha0 = {} ± {} deg: the compliance biases the identification by {} deg.",
                fixed(v.alpha0 * DEG, 3),
                fixed(v.ci95 * DEG, 3),
                fixed((v.alpha0 - f.alpha0) * DEG, 3)
            ));
        }
        p.svg_file("Volume delivered against arm angle, data and Eq. 8 with the fitted alpha0 (like Fig. 6)", &out.join("alpha0.svg"))?;
    }
    if let Some((f, _, from)) = &r.cv {
        p.heading("Valve flow gain c_v (section 4.2, Eq. 5)");
        p.paragraph(&format!(
            "Data: {from}. At each supply pressure the gain is the slope between the mean commands at which the no-load flow crosses +40 % and -40 % of its saturation flow; then K_q0 = c_v sqrt(p_s/2) (Eq. 5) by least squares: c_v = {} ± {} L/min/(V sqrt(bar)).",
            fixed(f.c_v * C_V_DISPLAY.1, 4),
            fixed(f.ci95 * C_V_DISPLAY.1, 4)
        ));
        let rows: Vec<Vec<Cell>> = f
            .points
            .iter()
            .map(|g| {
                vec![
                    Cell::number(fixed(g.p_s / 1e5, 2)),
                    Cell::number(fixed(g.q_sat * LPM, 3)),
                    Cell::number(fixed(g.u_plus, 4)),
                    Cell::number(fixed(g.u_minus, 4)),
                    Cell::number(fixed(g.gain * LPM, 4)),
                    Cell::number(fixed(f.c_v * (g.p_s / 2.0).sqrt() * LPM, 4)),
                ]
            })
            .collect();
        p.table(
            "gains",
            "Flow gain at each supply pressure",
            &["p_s [bar]", "q_sat [L/min]", "u at +40 % [V]", "u at -40 % [V]", "K_q0 [L/min/V]", "Eq. 5 [L/min/V]"],
            &rows,
        );
        p.svg_file(
            "No-load flow against command at the highest pressure, and the flow gain against supply pressure (like Fig. 7)",
            &out.join("cv.svg"),
        )?;
    }
    let path = out.join("report.html");
    std::fs::write(&path, p.finish()).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}
