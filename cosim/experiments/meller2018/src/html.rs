//! `report.html`: the suite on one self-contained page (see
//! `cosim::report`): the paper's Table 2 beside ours with the deviations
//! and why, the frequency responses with the paper's observations, every
//! plot, the parameter set and gains used, the FMUs with versions and
//! GUIDs, and the command that made it.

use crate::Error;
use crate::paper;
use crate::report::{self, TABLE2_ROWS, controller, frequency_cells, pressure_range, step_cells};
use crate::suite::{RunResult, Test};
use cosim::Setup;
use cosim::format::sig;
use cosim::report::{Cell, FMU_HEADER, PARAMETER_HEADER, Page, command_line, fmu_rows, parameter_rows};
use std::path::Path;

/// What the report says about the run besides the results.
pub struct Context<'a> {
    /// How the controller gains were chosen, and the values set.
    pub gains_note: &'a str,
    pub gains: &'a [(String, f64)],
    /// Wall time of the suite, s.
    pub wall: f64,
    /// The folder with the SVG plots (and where report.html goes).
    pub out: &'a Path,
    /// The muscles' quasi-static loops (friction off and on), if run.
    pub loops: Option<&'a cosim::hysteresis::Loops>,
}

/// The band within which a Table 2 value counts as reproduced: this
/// project's reading, for a rig whose metrics the paper gives to two digits.
const TABLE2_BAND: f64 = 25.0;

/// Our value against the paper's, in %; `None` where ours is missing (a
/// step that never settles).
fn difference(ours: &str, paper: f64) -> Option<f64> {
    ours.parse::<f64>().ok().map(|x| (x - paper) / paper * 100.0)
}

/// Every parameter of a component with its value in display units: the
/// set's value, else the run's override, else the FMU's start value.
pub fn write(setup: &Setup, results: &[RunResult], cx: &Context<'_>) -> Result<std::path::PathBuf, Error> {
    let set = setup.set("plant").map_or("defaults".to_owned(), |(n, _)| n.clone());
    let mut page = Page::new(&format!("Meller et al. 2018: the hydraulic McKibben arm in closed loop ({set})"));
    page.explain_sets(setup)?;
    page.paragraph(&format!("{}. Paper: {}.", setup.spec.description, setup.spec.paper));
    page.note(&format!(
        "Made by the command {} in {:.2} s of wall time; {} closed-loop co-simulations of the packaged FMUs at a {} ms communication step.",
        command_line(),
        cx.wall,
        results.len(),
        sig(setup.step_size * 1e3, 6)
    ));

    let steps: Vec<&RunResult> = results.iter().filter(|r| r.test == Test::Step).collect();
    if !steps.is_empty() {
        page.heading("Step response against Table 2");
        let mut header = vec!["metric"];
        let labels: Vec<String> = steps.iter().map(|r| controller(setup, &r.controller).0).collect();
        for l in &labels {
            header.extend([l.as_str(), "paper", "difference"]);
        }
        let cells: Vec<[String; 6]> = steps.iter().map(|r| step_cells(r)).collect();
        let mut rows = Vec::new();
        let (mut held, mut all) = (0, 0);
        // A 0-100 % rise reached only on a later swing (the first stops
        // short of 100 %) is no match for the paper's, whatever the number.
        let later: Vec<bool> =
            steps.iter().zip(&cells).map(|(r, c)| r.first_swing_peak().is_some_and(|p| p < 100.0) && !c[0].is_empty()).collect();
        for (k, (label, col)) in TABLE2_ROWS.iter().enumerate() {
            let mut row = vec![Cell::text(*label)];
            for ((r, c), &later) in steps.iter().zip(&cells).zip(&later) {
                let p = paper::TABLE2[controller(setup, &r.controller).1][k];
                let d = difference(&c[*col], p);
                let comparable = !(k == 0 && later);
                let ok = comparable && d.is_some_and(|d| d.abs() <= TABLE2_BAND);
                let verdict = match d {
                    None => cosim::table::NA.to_owned(),
                    Some(d) if !comparable => format!("{d:+.0} %, not comparable: a later swing"),
                    Some(d) => format!("{d:+.0} %, {}", if ok { "reproduced" } else { "not reproduced" }),
                };
                (held, all) = (held + usize::from(ok), all + 1);
                row.extend([Cell::number(c[*col].clone()), Cell::number(format!("{p:.2}")), Cell::number(verdict)]);
            }
            rows.push(row);
        }
        // Two rows the paper does not have: the 10-90 % rise time, and how
        // far the first swing gets (a 0-100 % rise reached only on a later
        // swing cannot pass for a match).
        let na = || Cell::text(cosim::table::NA);
        let mut rise = vec![Cell::text("rise time 10-90 % [s] (ours only)")];
        let mut swing = vec![Cell::text("first swing peak [% of the step] (ours only)")];
        for ((r, c), &later) in steps.iter().zip(&cells).zip(&later) {
            rise.extend([Cell::number(c[1].clone()), na(), na()]);
            let peak = r.first_swing_peak();
            swing.extend([
                Cell::number(peak.map_or(cosim::table::NA.to_owned(), |p| format!("{p:.1}"))),
                na(),
                if later { Cell::text("0-100 % only on a later swing") } else { na() },
            ]);
        }
        rows.extend([rise, swing]);
        page.table("table2", "Eq. 9 step, -15 to -5 deg, times from t0 = 5 s (5 % band)", &header, &rows);
        page.paragraph(&format!(
            "Verdict: {held} of {all} values of Table 2 reproduced within {TABLE2_BAND} % (this project's band); the deviations and why are below."
        ));
        let extra_header: Vec<&str> = std::iter::once("controller").chain(report::STEP_COLUMNS.iter().map(|(n, _)| *n)).collect();
        let extra: Vec<Vec<Cell>> = steps
            .iter()
            .zip(&cells)
            .map(|(r, c)| std::iter::once(Cell::text(&r.controller)).chain(c.iter().map(|x| Cell::number(x.clone()))).collect())
            .collect();
        page.table("step-metrics", "All step metrics (as in step_metrics.csv; s, %, V)", &extra_header, &extra);
        page.heading("Deviations and why");
        page.list(&paper::DEVIATIONS.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    }

    let any_sine = results.iter().any(|r| r.frequency_point().is_some());
    if any_sine {
        page.heading("Frequency response");
        for v in &setup.spec.variants {
            let rows: Vec<Vec<Cell>> = results
                .iter()
                .filter(|r| r.controller == v.key)
                .filter_map(|r| r.frequency_point().map(|p| (r, p)))
                .map(|(r, p)| {
                    let (lo, hi) = pressure_range(setup, r);
                    let mut row: Vec<Cell> = frequency_cells(r, &p).into_iter().map(Cell::number).collect();
                    row.push(Cell::number(format!("{lo:.0} - {hi:.0}")));
                    row
                })
                .collect();
            if rows.is_empty() {
                continue;
            }
            let (label, index) = controller(setup, &v.key);
            page.paragraph(&format!("Paper, {}.", paper::OBSERVATIONS[index]));
            page.table(
                &format!("frequency-{}", v.key),
                &format!("{label}: 10 deg peak-to-peak around -10 deg, last 16 s of 40 s"),
                &["frequency [Hz]", "magnitude [dB]", "phase [deg]", "rms_error [deg]", "max_u [V]", "p_m/p_s [%]"],
                &rows,
            );
        }
    }

    if any_sine {
        let points = report::frequency_points(setup, results);
        // The declaration's label of the controller a claim is about.
        let label = |i: usize| {
            setup.spec.variants.iter().map(|v| controller(setup, &v.key)).find(|(_, j)| *j == i).map_or(String::new(), |(l, _)| l)
        };
        let verdicts: Vec<(String, &str)> = paper::CLAIMS.iter().map(|c| report::claim_verdict(c, &points)).collect();
        let held = verdicts.iter().filter(|(_, v)| *v == "reproduced").count();
        let rows: Vec<Vec<Cell>> = paper::CLAIMS
            .iter()
            .zip(verdicts)
            .map(|(c, (ours, verdict))| {
                vec![
                    Cell::text(label(c.controller)),
                    Cell::text(c.statement),
                    Cell::text(ours),
                    Cell::text(c.criterion),
                    Cell::text(verdict),
                ]
            })
            .collect();
        page.table(
            "frequency-verdicts",
            "The paper's statements on the frequency responses beside ours (the criterion is this project's reading of \"about\" and \"near\")",
            &["controller", "paper", "ours", "criterion", "verdict"],
            &rows,
        );
        page.paragraph(&format!("Verdict: {held} of {} statements reproduced.", rows.len()));
    }

    let rejections: Vec<(&RunResult, [String; 4])> = results.iter().filter_map(|r| report::disturbance_cells(r).map(|c| (r, c))).collect();
    if !rejections.is_empty() {
        page.heading("Disturbance rejection against Table 2");
        page.paragraph(
            "The paper rates the disturbance rejection of the three controllers in Table 2 without numbers. Here the arm \
             holds -10 deg and a load torque of -2 N m (a tenth of the gravity torque, pulling the arm down) comes on at \
             5 s within 40 ms, through the plant's input tau_load; measured on the true angle.",
        );
        let rows: Vec<Vec<Cell>> = rejections
            .iter()
            .map(|(r, c)| {
                let (label, i) = controller(setup, &r.controller);
                let mut row = vec![Cell::text(label)];
                row.extend(c.iter().map(|x| Cell::number(x.clone())));
                row.push(Cell::text(paper::DISTURBANCE_REJECTION[i]));
                row
            })
            .collect();
        page.table(
            "disturbance",
            "Load step -2 N m at 5 s while holding -10 deg (as in disturbance.csv)",
            &["controller", "peak deviation [deg]", "IAE [deg s]", "recovery to 0.1 deg [s]", "max_u after the step [V]", "paper"],
            &rows,
        );
        if let Some(v) = report::disturbance_verdict(results) {
            page.paragraph(&format!("Verdict: {v}."));
        }
    }

    if let Some(l) = cx.loops {
        page.heading("Hysteresis of the muscles");
        page.paragraph(&format!(
            "The plant alone, its valve command cycled slowly (0.08 V amplitude, 20 s period): the muscle pressure \
             against the arm's angle over the second period, with the muscles' friction off (the named sets) and on \
             (hysteresis = true, the declared F_h0, a_h, delta_h). Width of the loop at mid-stroke: {} bar with the \
             friction, {} bar without (the joint's own Coulomb friction tau_c and damping b_v); docs/muscle-hysteresis.md gives \
             the model.",
            sig(l.on.width * 1e-5, 3),
            sig(l.off.width * 1e-5, 3)
        ));
    }

    page.heading("Plots");
    for (file, caption) in [
        ("step.svg", "Step responses and valve commands (like Fig. 12)"),
        ("bode.svg", "Magnitude, phase and RMS error against frequency (like Fig. 11)"),
        ("tracking_0.25Hz.svg", "Tracking at 1/4 Hz and its error (like Figs. 8-9)"),
        ("tracking_1Hz.svg", "Tracking at 1 Hz and its error (like Fig. 10)"),
        ("disturbance.svg", "The load step while holding -10 deg: deviation of the true angle and valve commands"),
        ("hysteresis.svg", "The muscles' hysteresis loop: p_m against theta in a slow valve cycle, friction off and on"),
    ] {
        let path = cx.out.join(file);
        if path.exists() {
            page.svg_file(caption, &path)?;
        }
    }

    page.heading("Parameters and gains");
    page.paragraph(&format!("Plant parameter set {set}. Controller gains: {}", cx.gains_note));
    page.table("plant-parameters", &format!("Plant ({set})"), &PARAMETER_HEADER, &parameter_rows(setup, "plant", &[])?);
    page.table("controller-parameters", "Controller", &PARAMETER_HEADER, &parameter_rows(setup, "controller", cx.gains)?);
    let variants: Vec<Vec<Cell>> = setup
        .spec
        .variants
        .iter()
        .map(|v| {
            let shown = |x: &system_spec::Value| match x {
                system_spec::Value::Number(n) => sig(*n, 6),
                system_spec::Value::Boolean(b) => b.to_string(),
                system_spec::Value::Text(t) => t.clone(),
            };
            let p = v.parameters.iter().map(|(n, x)| format!("{n} = {}", shown(x))).collect::<Vec<_>>().join(", ");
            vec![Cell::text(&v.key), Cell::text(&v.label), Cell::text(p)]
        })
        .collect();
    page.table("variants", "Controllers (variants of the system declaration)", &["key", "label", "parameters"], &variants);

    page.heading("FMUs");
    page.table("fmus", "The packaged FMUs of this run", &FMU_HEADER, &fmu_rows(setup));

    let messages: Vec<String> = results
        .iter()
        .flat_map(|r| {
            r.trace.messages.iter().map(move |(i, m)| format!("{} {} {i}: [{}] {}", r.controller, r.test.key(), m.category, m.message))
        })
        .collect();
    if !messages.is_empty() {
        page.heading("What the FMUs logged");
        page.list(&messages);
    }
    let path = cx.out.join("report.html");
    std::fs::write(&path, page.finish()).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}
