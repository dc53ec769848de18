//! `cosim fit`: parameters of any system (an .ssp, or FMUs given one by
//! one) fitted to a recorded run by least squares (`cosim::fit`).

use crate::error::Error;
use crate::pair;
use cosim::fit::{FitParameter, FitProblem, Options, fit_system};
use cosim::format::{column, sig};
use cosim::plot::{BLACK, PALETTE, Series, canvas, err, panel};
use cosim::recorded::Recorded;
use cosim::report::{Cell, Page, command_line};
use cosim::system::Value;
use cosim::system::number_with_unit as value_with_unit;
use cosim::{Fmu, System};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct FitArgs {
    /// The system: an .ssp file (its components, bindings and connections)
    #[arg(long)]
    ssp: Option<PathBuf>,
    /// NAME=PATH of an FMU (repeat; order = execution order), instead of or beside --ssp
    #[arg(long = "fmu")]
    fmus: Vec<String>,
    /// FROM.VAR=TO.VAR: connect an output to an input of another instance
    #[arg(long = "connect")]
    connections: Vec<String>,
    /// The recorded run: `time [s]` first, then columns named like the variables (`plant.theta [rad]`)
    #[arg(long)]
    csv: PathBuf,
    /// NAME.VAR=LOW..HIGH[@START] to fit, e.g. plant.beta_e=1e6..1e9 or plant.p_s=5bar..9bar@7bar (SI or a display unit);
    /// the start is the FMU's start value when it lies within the bounds, else the middle (geometric for a range over a decade)
    #[arg(long = "param", required = true)]
    params: Vec<String>,
    /// NAME.VAR: an output to match against the recorded column of that name (repeat)
    #[arg(long = "match", required = true)]
    outputs: Vec<String>,
    /// NAME.VAR: an input driven from the recorded column of that name (linear between the rows; repeat)
    #[arg(long = "drive")]
    drives: Vec<String>,
    /// NAME.VAR=VALUE[unit]: a fixed parameter for every run of the fit
    #[arg(long = "set")]
    fixed: Vec<String>,
    /// Communication step [s]
    #[arg(long, default_value_t = 1e-3, value_parser = crate::positive)]
    step: f64,
    /// Forward-difference step of the Jacobian, relative to the parameter: larger than the roughness of the
    /// simulated outputs (an encoder's quantisation in a closed loop makes them rough below about 1e-3)
    #[arg(long, default_value_t = 1e-2, value_parser = crate::positive)]
    relative_step: f64,
    /// Output folder (fit.csv, fit_trace.csv, fit.svg, report.html)
    #[arg(long, default_value = "out/fit")]
    out: PathBuf,
}

fn number_in(sys: &System, path: &str, text: &str, what: &str) -> Result<f64, Error> {
    let (v, unit) = value_with_unit(text).map_err(|e| Error::Invalid(format!("{what}: {e}")))?;
    let (inst, var) = path.split_once('.').ok_or_else(|| Error::Invalid(format!("{what}: `{path}` must be instance.variable")))?;
    let md = sys.model_description(inst).map_err(|e| Error::Invalid(format!("{what}: {e}")))?;
    let sv = md
        .variable(var)
        .ok_or_else(|| Error::Invalid(format!("{what}: `{inst}` has no variable `{var}`{}", cosim::system::did_you_mean(md, var))))?;
    md.to_si(sv, v, &unit).map_err(|e| Error::Invalid(format!("{what}: {e}")))
}

pub fn fit(a: FitArgs) -> Result<(), Error> {
    let ssp = a.ssp.as_deref().map(cosim::ssp::Ssp::load).transpose()?;
    let mut loaded = Vec::new();
    for f in &a.fmus {
        let (name, path) = pair(f, "--fmu")?;
        loaded.push((name.to_owned(), Fmu::load(Path::new(path)).map_err(cosim::Error::from)?));
    }
    if ssp.is_none() && loaded.is_empty() {
        return Err(Error::Invalid("nothing to fit: give --ssp FILE or at least one --fmu NAME=PATH".into()));
    }
    // Everything is checked on one system before the fit begins.
    let build = || -> Result<System, Error> {
        let mut sys = match &ssp {
            Some(s) => s.system()?,
            None => System::new(),
        };
        for (name, fmu) in &loaded {
            sys.add(name, fmu)?;
        }
        for c in &a.connections {
            let (from, to) = pair(c, "--connect")?;
            sys.connect(from, to).map_err(|e| Error::from(e).within(format!("--connect {c}")))?;
        }
        Ok(sys)
    };
    let probe = build()?;
    let mut fixed = Vec::new();
    for s in &a.fixed {
        let (path, value) = pair(s, "--set")?;
        fixed.push((path.to_owned(), number_in(&probe, path, value, &format!("--set {s}"))?));
    }
    let mut parameters = Vec::new();
    for p in &a.params {
        let what = format!("--param {p}");
        let (path, spec) = pair(p, "--param")?;
        let (range, start) = match spec.split_once('@') {
            Some((r, s)) => (r, Some(s)),
            None => (spec, None),
        };
        let (lo, hi) = range.split_once("..").ok_or_else(|| Error::Invalid(format!("{what}: expected NAME.VAR=LOW..HIGH[@START]")))?;
        let lower = number_in(&probe, path, lo, &what)?;
        let upper = number_in(&probe, path, hi, &what)?;
        if lower >= upper {
            return Err(Error::Invalid(format!("{what}: LOW must be below HIGH")));
        }
        let start = match start {
            Some(s) => number_in(&probe, path, s, &what)?,
            None => {
                let (inst, var) = path.split_once('.').unwrap_or(("", ""));
                let md_start = probe.model_description(inst).ok().and_then(|md| md.variable(var)).and_then(|v| v.numeric_start());
                match md_start {
                    Some(x) if x >= lower && x <= upper => x,
                    _ if lower > 0.0 && upper / lower > 10.0 => (lower * upper).sqrt(),
                    _ => 0.5 * (lower + upper),
                }
            }
        };
        if !(lower..=upper).contains(&start) {
            return Err(Error::Invalid(format!("{what}: the start {start} is not within {lower}..{upper}")));
        }
        parameters.push(FitParameter { path: path.to_owned(), lower, upper, start });
    }
    let recorded = Recorded::read(&a.csv, Some(("time", "s")))?;
    for o in &a.outputs {
        recorded.column(o).map_err(|e| Error::from(e).within(format!("--match {o}")))?;
        let mut s = build()?;
        s.log(o, o).map_err(|e| Error::from(e).within(format!("--match {o}")))?;
    }
    for d in &a.drives {
        recorded.column(d).map_err(|e| Error::from(e).within(format!("--drive {d}")))?;
    }
    let problem = FitProblem { parameters, drive: a.drives.clone(), outputs: a.outputs.clone(), step: a.step };
    let build_fixed = || -> Result<System, cosim::Error> {
        let mut sys = build()?;
        for (p, v) in &fixed {
            sys.set(p, &Value::si(*v))?;
        }
        Ok(sys)
    };
    std::fs::create_dir_all(&a.out).map_err(|e| Error::io(&a.out, e))?;
    let started = std::time::Instant::now();
    let result = fit_system(&build_fixed, &recorded, &problem, &Options { relative_step: a.relative_step, ..Options::default() })?;
    let s = &result.solution;
    let unit_of = |path: &str| probe.unit_of(path).unwrap_or_default();
    println!(
        "Fit of {} parameter(s) to {} ({} rows): {} iterations, {} runs, {:.1} s; stopped because {}.",
        problem.parameters.len(),
        a.csv.display(),
        recorded.time.len(),
        s.iterations,
        s.evaluations,
        started.elapsed().as_secs_f64(),
        s.stop
    );
    let mut table = [
        column("parameter", ""),
        column("value", "SI"),
        column("ci95", "SI"),
        column("unit", ""),
        column("lower", "SI"),
        column("upper", "SI"),
        column("start", "SI"),
    ]
    .join(",");
    table.push('\n');
    let mut rows = Vec::new();
    for (k, p) in problem.parameters.iter().enumerate() {
        let unit = unit_of(&p.path);
        let bound = if s.at_bound[k] { " (at its bound)" } else { "" };
        println!("  {} = {} +- {} {unit} (95 %){bound}", p.path, sig(s.x[k], 6), sig(s.ci95[k], 3));
        if s.at_bound[k] {
            // A value on its bound is where the search was stopped, not an
            // estimate: its interval means nothing.
            eprintln!(
                "cosim: warning: fit: {} ended on its bound {} {unit}: the record does not determine it inside {}..{}; widen the range or fix it",
                p.path,
                sig(s.x[k], 6),
                sig(p.lower, 6),
                sig(p.upper, 6)
            );
        }
        table.push_str(&format!(
            "{},{},{},{unit},{},{},{}\n",
            p.path,
            sig(s.x[k], 10),
            sig(s.ci95[k], 4),
            sig(p.lower, 10),
            sig(p.upper, 10),
            sig(p.start, 10)
        ));
        rows.push(vec![
            Cell::text(&p.path),
            Cell::number(sig(s.x[k], 6)),
            Cell::number(sig(s.ci95[k], 3)),
            Cell::text(unit),
            Cell::number(sig(p.start, 6)),
            Cell::text(format!("{} .. {}{bound}", sig(p.lower, 4), sig(p.upper, 4))),
        ]);
    }
    for (o, rms) in problem.outputs.iter().zip(&result.rms) {
        println!("  RMS of measured - simulated {o}: {} {}", sig(*rms, 4), unit_of(o));
    }
    std::fs::write(a.out.join("fit.csv"), &table).map_err(|e| Error::io(&a.out, e))?;
    let mut trace = column("time", "s");
    for o in &problem.outputs {
        let u = unit_of(o);
        trace.push_str(&format!(",{},{}", column(&format!("{o} measured"), &u), column(&format!("{o} simulated"), &u)));
    }
    trace.push('\n');
    for (i, t) in recorded.time.iter().enumerate() {
        trace.push_str(&sig(*t, 12));
        for (k, o) in problem.outputs.iter().enumerate() {
            let m = recorded.column(o)?[i];
            trace.push_str(&format!(",{},{}", sig(m, 10), sig(result.simulated[k][i], 10)));
        }
        trace.push('\n');
    }
    std::fs::write(a.out.join("fit_trace.csv"), trace).map_err(|e| Error::io(&a.out, e))?;
    let svg = a.out.join("fit.svg");
    {
        let n = problem.outputs.len() as u32;
        let root = canvas(&svg, (900, 320 * n))?;
        let areas = root.split_evenly((n as usize, 1));
        for (k, (o, area)) in problem.outputs.iter().zip(&areas).enumerate() {
            let m = recorded.column(o)?;
            let series: Vec<Series> = vec![
                ("measured".into(), BLACK, recorded.time.iter().copied().zip(m.iter().copied()).collect()),
                ("simulated".into(), PALETTE[0], recorded.time.iter().copied().zip(result.simulated[k].iter().copied()).collect()),
            ];
            panel(area, &format!("{o}: measured and simulated after the fit"), "t [s]", &format!("{o} [{}]", unit_of(o)), &series)?;
        }
        root.present().map_err(err)?;
    }
    let mut page = Page::new(&format!("Least-squares fit to {}", a.csv.display()));
    page.note(&format!("Made by the command {}.", command_line()));
    page.paragraph(&format!(
        "Levenberg-Marquardt (cosim::fit) over {} rows: {} iterations, {} co-simulations, stopped because {}. Intervals: 95 %, from sigma^2 (J^T J)^-1 with Student's t; residuals weighted by 1/(the standard deviation of each measured output).",
        recorded.time.len(),
        s.iterations,
        s.evaluations,
        s.stop
    ));
    page.table("fit", "Fitted parameters (SI)", &["parameter", "value", "± 95 %", "unit", "start", "bounds"], &rows);
    let rms: Vec<Vec<Cell>> = problem
        .outputs
        .iter()
        .zip(&result.rms)
        .map(|(o, r)| vec![Cell::text(o), Cell::number(sig(*r, 4)), Cell::text(unit_of(o))])
        .collect();
    page.table("rms", "RMS of measured - simulated", &["output", "RMS", "unit"], &rms);
    page.svg_file("Measured and simulated outputs after the fit", &svg)?;
    std::fs::write(a.out.join("report.html"), page.finish()).map_err(|e| Error::io(&a.out, e))?;
    println!("Wrote fit.csv, fit_trace.csv, fit.svg and report.html to {}", a.out.display());
    Ok(())
}
