//! `cosim takosoglu`: the study and its report (the default) and
//! `cosim takosoglu identify` (the identification alone, on the plant FMU,
//! on any FMU with its interface such as the bench proxy, or on a CSV).

use crate::Error;
use crate::campaign::{self, SETS};
use crate::{html, identification, plots, report};
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Command {
    #[command(subcommand)]
    action: Option<Action>,
    #[command(flatten)]
    study: StudyArgs,
}

#[derive(Subcommand, Debug)]
enum Action {
    /// Identify k, T, T0 from an open-loop valve step (plant FMU, proxy, or CSV) and print the Ziegler-Nichols gains
    Identify(IdentifyArgs),
}

#[derive(Args, Debug)]
struct StudyArgs {
    /// Folder with the packaged FMUs and the .ssv parameter files
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Output folder for the CSV files, SVG plots and report.html
    #[arg(long, default_value = "out/takosoglu2020")]
    out: PathBuf,
    /// Worker threads (1 or more)
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..))]
    threads: u16,
}

fn voltage(s: &str) -> Result<f64, Error> {
    match s.trim().trim_end_matches('V').trim().parse::<f64>() {
        Ok(v) if (0.0..=10.0).contains(&v) => Ok(v),
        _ => Err(Error::Invalid(format!("`{s}` is not a valve voltage in 0 ... 10 V"))),
    }
}

#[derive(Args, Debug)]
struct IdentifyArgs {
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// The plant's parameter set when the plant FMU is used: P-CAL or P-NOM
    #[arg(long, default_value = "P-CAL")]
    set: String,
    /// Another FMU with the plant's interface instead of the plant FMU, e.g. dist/PneumaticMusclePairProxy.fmu with a bench
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// NAME=VALUE[unit] set on the --fmu before the step (repeat), e.g. bench_port=5005 for the proxy
    #[arg(long = "param", requires = "fmu")]
    params: Vec<String>,
    /// A recorded step response instead of a run: columns `time [s]`, `u [V]`, `phi [rad]` (or `phi [deg]`); `plant.u`,
    /// `plant.phi` as `cosim run` writes them are taken too
    #[arg(long, conflicts_with = "fmu")]
    csv: Option<PathBuf>,
    /// Voltage before the step (V)
    #[arg(long, default_value = "5.0", value_parser = voltage)]
    from: f64,
    /// Voltage after the step (V)
    #[arg(long, default_value = "4.9", value_parser = voltage)]
    to: f64,
}

pub fn run(cmd: Command) -> Result<(), Error> {
    match cmd.action {
        Some(Action::Identify(a)) => identify(a),
        None => study(cmd.study),
    }
}

fn identify(a: IdentifyArgs) -> Result<(), Error> {
    if a.from == a.to {
        return Err(Error::Invalid(format!("--from and --to are both {} V: no step", a.from)));
    }
    if !SETS.contains(&a.set.as_str()) {
        return Err(Error::Invalid(format!("--set {}: the plant has the sets {}", a.set, SETS.join(", "))));
    }
    let record = match (&a.csv, &a.fmu) {
        (Some(csv), _) => identification::from_csv(csv)?,
        (None, Some(path)) => {
            let fmu = cosim::Fmu::load(path).map_err(cosim::Error::from)?;
            let output = if fmu.md.variable("phi_m").is_some() { "phi_m" } else { "phi" };
            let mut values = Vec::new();
            for p in &a.params {
                let (name, value) = p.split_once('=').ok_or_else(|| Error::Invalid(format!("--param {p}: expected NAME=VALUE")))?;
                if fmu.md.variable(name.trim()).is_none() {
                    return Err(Error::Invalid(format!(
                        "--param {p}: {} has no variable `{}`{}",
                        fmu.model_identifier(),
                        name.trim(),
                        cosim::system::did_you_mean(&fmu.md, name.trim())
                    )));
                }
                values.push((name.trim().to_owned(), cosim::system::parse_value(value)));
            }
            identification::valve_step(&fmu, &values, output, campaign::valve_step(a.from, a.to, 1e-3))?
        }
        (None, None) => {
            let setup = crate::setup(&a.dist, &a.set)?;
            let values: Vec<_> = setup
                .set("plant")
                .map(|(_, v)| v.iter().map(|(n, x)| (n.clone(), cosim::setup::value_of_ssv(x))).collect())
                .unwrap_or_default();
            identification::valve_step(setup.fmu("plant")?, &values, "phi_m", campaign::valve_step(a.from, a.to, setup.step_size))?
        }
    };
    let i = identification::identify(record)?;
    println!("Identification of {}", i.record.source);
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    for (method, m) in [("tangent at the inflection point", i.tangent.model), ("least squares", i.least_squares.model)] {
        let r = m.t0 / m.t;
        let inside = (crate::paper::RATIO_RANGE.0..=crate::paper::RATIO_RANGE.1).contains(&r);
        println!(
            "  {method:<32} k {:>9.4} deg/V  T {:>7.4} s  T0 {:>7.4} s  T0/T {:>6.3} ({} the paper's 0.15-0.6)",
            m.k * DEG,
            m.t,
            m.t0,
            r,
            if inside { "inside" } else { "outside" }
        );
    }
    if let Some(w) = i.least_squares.bound_warning() {
        eprintln!("cosim: warning: {}: {w}", i.record.source);
    }
    let p = crate::paper::FOPDT;
    println!("  {:<32} k {:>9} (no unit) T {:>7.4} s  T0 {:>7.4} s  T0/T {:>6.3}", "the paper", p.k, p.t, p.t0, p.t0 / p.t);
    println!("Ziegler-Nichols gains from the tangent model:");
    for (label, form, s) in identification::tables(&i.tangent.model) {
        let opt = |v: Option<f64>| v.map_or("-".into(), |x| format!("{x:.4} s"));
        println!("  {label:<4} {form:<20} kp {:>9.4} V/deg  Ti {:>9}  Td {:>9}", s.kp / DEG, opt(s.ti), opt(s.td));
    }
    Ok(())
}

fn study(a: StudyArgs) -> Result<(), Error> {
    let started = Instant::now();
    let bar_total = std::sync::OnceLock::new();
    let bar: std::sync::OnceLock<cosim::progress::Progress> = std::sync::OnceLock::new();
    let study = campaign::run(&a.dist, usize::from(a.threads), &|n, total, name| {
        bar_total.get_or_init(|| total);
        bar.get_or_init(|| cosim::progress::Progress::new(total, "jobs")).finished(n, name);
    })?;
    if let Some(b) = bar.get() {
        b.finish();
    }
    let wall = started.elapsed().as_secs_f64();
    eprintln!("  the study in {wall:.2} s of wall time");
    let tables = [
        report::identification(&study),
        report::ziegler_nichols(&study),
        report::regulator_tuning(&study),
        report::blackbox(&study),
        report::indices(&study),
        report::true_indices(&study),
        report::step_response(&study),
        report::limit_cycles(&study),
    ];
    for t in &tables {
        println!("\n{}", t.text());
    }
    println!("{}\n", crate::paper::TABLE4_WHY);
    println!("{}", report::regulators_verdict(&study));
    write_all(&study, &a.out, &tables, wall)
}

fn write_all(study: &campaign::Study, out: &Path, tables: &[report::Table], wall: f64) -> Result<(), Error> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io(&path, e))
    };
    for t in tables.iter().chain([&report::characteristic(study)]) {
        write(&format!("{}.csv", t.id.replace('-', "_")), t.csv())?;
    }
    for r in study.physical.iter().chain(&study.blackbox) {
        write(&report::file_name(r), r.trace.every(10).to_csv())?;
    }
    plots::characteristic(study, &out.join("characteristic.svg"))?;
    plots::identification(study, &out.join("identification.svg"))?;
    plots::ramp(study, &out.join("ramp.svg"))?;
    plots::step(study, &out.join("step.svg"))?;
    plots::blackbox(study, &out.join("blackbox.svg"))?;
    plots::limit_cycles(study, &out.join("limit_cycles.svg"))?;
    let loops = crate::hysteresis::loops(&study.setups[0])?;
    write("hysteresis_loop.csv", loops.csv(&crate::hysteresis::X, &crate::hysteresis::Y))?;
    let title = format!("Slow pressure cycle of the plant alone ({}, regulators)", campaign::SETS[0]);
    loops.plot(&out.join("hysteresis.svg"), &title, &crate::hysteresis::X, &crate::hysteresis::Y)?;
    println!(
        "Hysteresis loop (slow pressure cycle, phi against p1 - p2 at mid-stroke): {} deg with the muscles' friction, {} deg without",
        cosim::format::sig(loops.on.width.to_degrees(), 3),
        cosim::format::sig(loops.off.width.to_degrees(), 3)
    );
    let html = html::write(study, out, wall, &loops)?;
    println!("\nWrote CSV files, SVG plots and {} to {}", html.file_name().map_or("".into(), |f| f.to_string_lossy()), out.display());
    Ok(())
}
