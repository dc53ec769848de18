//! The robustness campaign: the three controllers, unchanged, on plants
//! drawn at random around M-CAL (load mass 0–9.07 kg, β_e ±50 %, supply
//! pressure 6.5–8.5 bar, valve flow coefficient ±20 %, each uniform and
//! independent; the same plants for every controller), each measured by
//! the suite's step and 1 Hz metrics (`crate::sweep`), through the generic
//! resumable sweep (`cosim::sweep`).
//!
//! The robustness measure, per metric of how badly a controller does
//! (settling time, overshoot, |magnitude at 1 Hz|, RMS error at 1 Hz): its
//! 95th percentile over the plants (the bad case that 1 plant in 20
//! exceeds) and its spread, the 5th to the 95th percentile (how much the
//! plant's uncertainty moves it). A run that does not settle within the
//! 15 s after the step counts with 15 s (censored; the count is reported).

use crate::Error;
use crate::sweep::{METRICS, MellerSweep};
use crate::tail::{Tail, Thresholds, tail};
use cosim::Setup;
use cosim::format::{column, fixed, sig};
use cosim::plot::{PALETTE, canvas, err};
use cosim::report::{Cell, Page, command_line};
use cosim::stats::Summary;
use cosim::sweep::{self, Design, Distribution, Factor, Kind, Row};
use std::path::Path;

/// The badness metrics of the report: (metric of `crate::sweep`, label, unit shown, factor from SI).
pub const BADNESS: [(&str, &str, &str, f64); 4] = [
    ("settling", "settling time 5 %", "s", 1.0),
    ("overshoot", "overshoot", "%", 1.0),
    ("magnitude_1Hz", "|magnitude| at 1 Hz", "dB", 1.0),
    ("rms_1Hz", "RMS error at 1 Hz", "deg", 180.0 / std::f64::consts::PI),
];
/// The longest settling time a 20 s step run can show (the step is at 5 s).
pub const SETTLING_CENSOR: f64 = 15.0;

/// The campaign's design around the plant's set.
pub fn design(setup: &Setup, runs: usize, seed: u64) -> Result<Design, Error> {
    let p = crate::identify::plant_parameters(setup)?;
    let u = |low: f64, high: f64| Distribution::Uniform { low, high };
    Design::new(
        vec![
            Factor { path: "plant.m_load".into(), distribution: u(0.0, 9.07) },
            Factor { path: "plant.beta_e".into(), distribution: u(0.5 * p.beta_e, 1.5 * p.beta_e) },
            Factor { path: "plant.p_s".into(), distribution: u(6.5e5, 8.5e5) },
            Factor { path: "plant.c_v".into(), distribution: u(0.8 * p.valve.c_v, 1.2 * p.valve.c_v) },
        ],
        Kind::MonteCarlo { runs, seed },
    )
}

/// A metric's badness values for one controller over the rows (NaN for
/// failed points; settling censored).
pub fn badness(rows: &[Row], outputs: &[(String, String)], controller: &str, metric: &str, factor: f64) -> Vec<f64> {
    let name = format!("{controller}.{metric}");
    let Some(k) = outputs.iter().position(|(n, _)| *n == name) else { return Vec::new() };
    rows.iter()
        .map(|r| {
            let v = r.outputs[k];
            if !r.error.is_empty() {
                f64::NAN
            } else if metric == "settling" && v.is_nan() {
                SETTLING_CENSOR
            } else if metric == "magnitude_1Hz" {
                v.abs() * factor
            } else {
                v * factor
            }
        })
        .collect()
}

/// Per controller and badness metric, the summary.
pub struct Analysis {
    pub controllers: Vec<String>,
    /// Indexed by controller, then metric.
    pub summaries: Vec<Vec<Summary>>,
    /// Per controller: runs that did not settle.
    pub unsettled: Vec<usize>,
    pub failed: usize,
    pub runs: usize,
    /// Per controller: the failures past `thresholds`, the worst plants and
    /// the magnitude split (`crate::tail`).
    pub thresholds: Thresholds,
    pub tails: Vec<Tail>,
}

pub fn analyse(rows: &[Row], outputs: &[(String, String)], controllers: &[String], thresholds: &Thresholds) -> Analysis {
    let summaries =
        controllers.iter().map(|c| BADNESS.iter().map(|(m, _, _, f)| Summary::of(&badness(rows, outputs, c, m, *f))).collect()).collect();
    let unsettled = controllers
        .iter()
        .map(|c| {
            let k = outputs.iter().position(|(n, _)| *n == format!("{c}.settling"));
            rows.iter().filter(|r| r.error.is_empty() && k.is_some_and(|k| r.outputs[k].is_nan())).count()
        })
        .collect();
    Analysis {
        controllers: controllers.to_vec(),
        summaries,
        unsettled,
        failed: rows.iter().filter(|r| !r.error.is_empty()).count(),
        runs: rows.len(),
        thresholds: *thresholds,
        tails: controllers.iter().map(|c| tail(rows, outputs, c, thresholds)).collect(),
    }
}

impl Analysis {
    /// Per metric: the controller with the lowest 95th percentile, and the
    /// ratio of the next lowest to it.
    pub fn most_robust(&self) -> Vec<(usize, f64)> {
        (0..BADNESS.len())
            .map(|m| {
                let mut order: Vec<usize> = (0..self.controllers.len()).collect();
                order.sort_by(|&a, &b| self.summaries[a][m].p95.total_cmp(&self.summaries[b][m].p95));
                let best = order[0];
                let ratio = order.get(1).map_or(f64::NAN, |&n| self.summaries[n][m].p95 / self.summaries[best][m].p95);
                (best, ratio)
            })
            .collect()
    }

    /// The summary as CSV: one row per controller and metric.
    pub fn csv(&self) -> String {
        let mut s = [
            "controller",
            "metric",
            "unit",
            "n",
            "unsettled or failed",
            "mean",
            "sd",
            "min",
            "p5",
            "q1",
            "median",
            "q3",
            "p95",
            "max",
            "spread p5-p95",
        ]
        .iter()
        .map(|h| column(h, if matches!(*h, "controller" | "metric" | "unit" | "n" | "unsettled or failed") { "" } else { "unit" }))
        .collect::<Vec<_>>()
        .join(",");
        s.push('\n');
        for (c, name) in self.controllers.iter().enumerate() {
            for (m, (metric, _, unit, _)) in BADNESS.iter().enumerate() {
                let x = &self.summaries[c][m];
                let missing = if *metric == "settling" { self.unsettled[c] } else { x.missing };
                let nums: Vec<String> =
                    [x.mean, x.sd, x.min, x.p5, x.q1, x.median, x.q3, x.p95, x.max, x.p90_range()].iter().map(|v| sig(*v, 10)).collect();
                s.push_str(&format!("{name},{metric},{unit},{},{missing},{}\n", x.n, nums.join(",")));
            }
        }
        s
    }
}

/// Runs the campaign into `out` (resuming an interrupted one) and writes
/// the report. Returns the analysis and the wall time of the sweep.
pub fn campaign(
    setup: &Setup,
    runs: usize,
    seed: u64,
    threads: usize,
    out: &Path,
    progress: bool,
    thresholds: &Thresholds,
) -> Result<(Analysis, Vec<Row>, sweep::Outcome, f64), Error> {
    let controllers: Vec<String> = setup.spec.variants.iter().map(|v| v.key.clone()).collect();
    let evaluator = MellerSweep::new(setup, controllers.clone(), Vec::new())?;
    let design = design(setup, runs, seed)?;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let table = out.join("sweep.csv");
    let started = std::time::Instant::now();
    let options = sweep::Options { threads, points: None, out: Some(table.clone()), progress, force: false };
    let outcome = sweep::run(&design, &evaluator, &options)?;
    let text = &outcome.text;
    let wall = started.elapsed().as_secs_f64();
    let header = sweep::header(&design, &evaluator)?;
    let rows = sweep::read_rows(text, &header, design.factors.len(), &table.display().to_string())?;
    let outputs = cosim::sweep::Evaluator::outputs(&evaluator);
    let analysis = analyse(&rows, &outputs, &controllers, thresholds);
    std::fs::write(out.join("summary.csv"), analysis.csv()).map_err(|e| Error::io(out, e))?;
    let factors = &header[1..=design.factors.len()];
    std::fs::write(out.join("worst.csv"), worst_csv(setup, factors, &analysis, &rows)).map_err(|e| Error::io(out, e))?;
    plots(setup, &analysis, &rows, &outputs, out)?;
    page(setup, &design, factors, &analysis, &rows, (wall, &outcome), threads, out)?;
    Ok((analysis, rows, outcome, wall))
}

fn label(setup: &Setup, key: &str) -> String {
    setup.spec.variant(key).map_or(key.to_owned(), |v| v.label.clone())
}

fn plots(setup: &Setup, a: &Analysis, rows: &[Row], outputs: &[(String, String)], out: &Path) -> Result<(), Error> {
    let set = setup.set("plant").map_or("defaults".to_owned(), |(n, _)| n.clone());
    let path = out.join("boxes.svg");
    {
        let root = canvas(&path, (1000, 760))?;
        let areas = root.split_evenly((2, 2));
        for (m, ((_, title, unit, _), area)) in BADNESS.iter().zip(&areas).enumerate() {
            let boxes: Vec<cosim::plot::BoxSeries> =
                a.controllers.iter().enumerate().map(|(c, k)| (label(setup, k), PALETTE[c % PALETTE.len()], a.summaries[c][m])).collect();
            cosim::plot::box_panel(area, &format!("{title}, {} plants around {set}", a.runs), &format!("{title} [{unit}]"), &boxes)?;
        }
        root.present().map_err(err)?;
    }
    let path = out.join("histograms.svg");
    let root = canvas(&path, (1000, 760))?;
    let areas = root.split_evenly((2, 2));
    for ((metric, title, unit, f), area) in BADNESS.iter().zip(&areas) {
        let samples: Vec<(String, cosim::plot::RGBColor, Vec<f64>)> = a
            .controllers
            .iter()
            .enumerate()
            .map(|(c, k)| (label(setup, k), PALETTE[c % PALETTE.len()], badness(rows, outputs, k, metric, *f)))
            .collect();
        cosim::plot::histogram_panel(area, &format!("{title}, {set}"), &format!("{title} [{unit}]"), &samples, 30)?;
    }
    root.present().map_err(err)
}

#[allow(clippy::too_many_arguments)] // the campaign's pieces, each written once
fn page(
    setup: &Setup,
    design: &Design,
    factors: &[String],
    a: &Analysis,
    plants: &[Row],
    (wall, outcome): (f64, &sweep::Outcome),
    threads: usize,
    out: &Path,
) -> Result<(), Error> {
    let set = setup.set("plant").map_or("defaults".to_owned(), |(n, _)| n.clone());
    let mut p = Page::new(&format!("Meller et al. 2018: robustness of the three controllers ({} plants around {set})", a.runs));
    p.explain_sets(setup)?;
    p.paragraph(&format!(
        "Each controller, with its gains unchanged, on the same {} plants drawn at random (Monte Carlo, {}): the Eq. 9 step (20 s) and the 1 Hz sine (40 s) per plant and controller, {} closed-loop co-simulations in all, measured by the suite's metrics.",
        a.runs,
        match design.kind {
            Kind::MonteCarlo { seed, .. } => format!("seed {seed}"),
            Kind::Grid => "grid".into(),
        },
        a.runs * a.controllers.len() * 2
    ));
    p.note(&format!(
        "Made by the command {}; the sweep took {:.1} s of wall time on {threads} threads: {}.",
        command_line(),
        wall,
        outcome.describe()
    ));
    let rows: Vec<Vec<Cell>> = design
        .factors
        .iter()
        .map(|f| {
            let (lo, hi) = match f.distribution {
                Distribution::Uniform { low, high } => (low, high),
                _ => (f64::NAN, f64::NAN),
            };
            let (k, unit) = match f.path.as_str() {
                "plant.p_s" => (1e-5, "bar"),
                "plant.beta_e" => (1e-6, "MPa"),
                "plant.c_v" => (hydraulics::servovalve::C_V_DISPLAY.1, "L/min/(V sqrt(bar))"),
                _ => (1.0, "kg"),
            };
            vec![Cell::text(&f.path), Cell::text("uniform"), Cell::number(sig(lo * k, 4)), Cell::number(sig(hi * k, 4)), Cell::text(unit)]
        })
        .collect();
    p.table("design", "The plants: independent uniform distributions", &["parameter", "distribution", "from", "to", "unit"], &rows);
    p.paragraph(&format!(
        "The robustness measure, for each metric of how badly a controller does: its 95th percentile over the plants (the bad case that one plant in twenty exceeds), and its spread from the 5th to the 95th percentile. A run that does not settle within the {SETTLING_CENSOR} s after the step counts with {SETTLING_CENSOR} s. Failed points: {} of {}.",
        a.failed, a.runs
    ));
    let best = a.most_robust();
    let mut rows = Vec::new();
    for (m, (_, title, unit, _)) in BADNESS.iter().enumerate() {
        for (c, k) in a.controllers.iter().enumerate() {
            let s = &a.summaries[c][m];
            let mark = if best[m].0 == c { format!("most robust (next: {}x its p95)", fixed(best[m].1, 2)) } else { String::new() };
            rows.push(vec![
                Cell::text(format!("{title} [{unit}]")),
                Cell::text(label(setup, k)),
                Cell::number(sig(s.p5, 4)),
                Cell::number(sig(s.median, 4)),
                Cell::number(sig(s.p95, 4)),
                Cell::number(sig(s.p90_range(), 4)),
                Cell::number(if m == 0 { a.unsettled[c].to_string() } else { s.missing.to_string() }),
                Cell::text(mark),
            ]);
        }
    }
    p.table(
        "robustness",
        "Distributions of the metrics per controller",
        &["metric", "controller", "p5", "median", "p95", "spread p5-p95", "unsettled / failed", ""],
        &rows,
    );
    p.heading("The tail the percentiles hide");
    p.paragraph(&format!("Failures: {}.", a.thresholds.describe()));
    let failures: Vec<Vec<Cell>> = a
        .controllers
        .iter()
        .zip(&a.tails)
        .map(|(k, t)| {
            let (at, re) = (&t.attenuation, &t.resonance);
            // A split with no plants has no statistics to show.
            let sig = |x: f64, d: usize| if x.is_nan() { "-".to_owned() } else { sig(x, d) };
            vec![
                Cell::text(label(setup, k)),
                Cell::number(t.failures.len().to_string()),
                Cell::number(fixed(100.0 * t.failures.len() as f64 / a.runs.max(1) as f64, 1)),
                Cell::number(at.n.to_string()),
                Cell::number(sig(at.p95, 4)),
                Cell::number(sig(at.max, 4)),
                Cell::number(re.n.to_string()),
                Cell::number(sig(re.p95, 4)),
                Cell::number(sig(re.max, 4)),
            ]
        })
        .collect();
    p.table(
        "failures",
        "Failures per controller, and the magnitude at 1 Hz split into attenuation (below 0 dB, depth) and resonance (above)",
        &[
            "controller",
            "failures",
            "share [%]",
            "attenuated plants",
            "depth p95 [dB]",
            "deepest [dB]",
            "resonant plants",
            "gain p95 [dB]",
            "largest [dB]",
        ],
        &failures,
    );
    let worst = worst_rows(setup, a, plants);
    let mut header = vec!["controller".to_owned(), "point".to_owned()];
    header.extend(factors.iter().cloned());
    header.extend(["RMS at 1 Hz [deg]".to_owned(), "overshoot [%]".to_owned()]);
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let cells: Vec<Vec<Cell>> = worst.into_iter().map(|r| r.into_iter().map(Cell::text).collect()).collect();
    p.table("worst", "The five plants with the largest RMS error at 1 Hz, per controller (SI; as in worst.csv)", &header, &cells);
    p.paragraph(&verdict(setup, a));
    p.svg_file("Box plots: box from the first to the third quartile, line at the median, whiskers from the 5th to the 95th percentile, dots at the extremes", &out.join("boxes.svg"))?;
    p.svg_file("Histograms of the same metrics (fraction of the runs per bin)", &out.join("histograms.svg"))?;
    p.note(
        "Files: sweep.csv (every point: sampled parameters and the metrics of every controller, SI), summary.csv (the statistics above).",
    );
    std::fs::write(out.join("report.html"), p.finish()).map_err(|e| Error::io(out, e))
}

/// Which controller is most robust, in words.
pub fn verdict(setup: &Setup, a: &Analysis) -> String {
    let best = a.most_robust();
    let mut wins = vec![0usize; a.controllers.len()];
    for (c, _) in &best {
        wins[*c] += 1;
    }
    let top = (0..a.controllers.len()).max_by_key(|&c| wins[c]).unwrap_or(0);
    let parts: Vec<String> = BADNESS
        .iter()
        .enumerate()
        .map(|(m, (_, title, unit, _))| {
            let (b, ratio) = best[m];
            format!(
                "{title}: {} ({} {unit} at the 95th percentile; the next {}x as much)",
                label(setup, &a.controllers[b]),
                sig(a.summaries[b][m].p95, 3),
                fixed(ratio, 2)
            )
        })
        .collect();
    let spread: Vec<String> = BADNESS
        .iter()
        .enumerate()
        .map(|(m, (_, title, unit, _))| {
            let c = (0..a.controllers.len())
                .min_by(|&x, &y| a.summaries[x][m].p90_range().total_cmp(&a.summaries[y][m].p90_range()))
                .unwrap_or(0);
            format!("{title}: {} ({} {unit})", label(setup, &a.controllers[c]), sig(a.summaries[c][m].p90_range(), 3))
        })
        .collect();
    let fails: Vec<String> = a
        .controllers
        .iter()
        .zip(&a.tails)
        .map(|(k, t)| {
            format!("{} {} ({} %)", label(setup, k), t.failures.len(), fixed(100.0 * t.failures.len() as f64 / a.runs.max(1) as f64, 1))
        })
        .collect();
    let fewest = (0..a.controllers.len()).min_by_key(|&c| a.tails[c].failures.len()).unwrap_or(0);
    let caveat = if a.tails[top].failures.len() > a.tails[fewest].failures.len() {
        format!(
            " But {} fails on more plants than {} ({} against {}): its 95th percentiles do not show its tail.",
            label(setup, &a.controllers[top]),
            label(setup, &a.controllers[fewest]),
            a.tails[top].failures.len(),
            a.tails[fewest].failures.len()
        )
    } else {
        String::new()
    };
    format!(
        "Most robust by this measure: {}, lowest 95th percentile in {} of the {} metrics. Per metric, the most robust: {}. The smallest spread (p5 to p95), whatever the level: {}. Failures ({}) of {} plants: {}.{caveat}",
        label(setup, &a.controllers[top]),
        wins[top],
        BADNESS.len(),
        parts.join("; "),
        spread.join("; "),
        a.thresholds.describe(),
        a.runs,
        fails.join(", ")
    )
}

/// The worst plants per controller as text cells: controller, point, the
/// sampled parameters (SI), RMS error at 1 Hz (deg) and overshoot (%).
pub fn worst_rows(setup: &Setup, a: &Analysis, rows: &[Row]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for (k, t) in a.controllers.iter().zip(&a.tails) {
        for w in &t.worst {
            let r = &rows[w.row];
            let mut row = vec![label(setup, k), r.point.to_string()];
            row.extend(r.values.iter().map(|v| sig(*v, 6)));
            row.extend([sig(w.rms_deg, 4), sig(w.overshoot, 4)]);
            out.push(row);
        }
    }
    out
}

/// `worst.csv`: the rows of [`worst_rows`]; `factors` are the sweep's
/// parameter columns (`name [unit]`).
pub fn worst_csv(setup: &Setup, factors: &[String], a: &Analysis, rows: &[Row]) -> String {
    let mut header = vec![column("controller", ""), column("point", "")];
    header.extend(factors.iter().cloned());
    header.extend([column("rms_1Hz", "deg"), column("overshoot", "%")]);
    let mut s = header.join(",");
    s.push('\n');
    for r in worst_rows(setup, a, rows) {
        s.push_str(&r.join(","));
        s.push('\n');
    }
    s
}

/// The column names of the sweep's metrics, for tests.
pub fn metric_names() -> Vec<&'static str> {
    METRICS.iter().map(|(m, _)| *m).collect()
}
