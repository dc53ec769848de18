//! `cosim meller`: the suite (the default) and `cosim meller tune`.

use crate::Error;
use crate::suite::{self, Test};
use crate::{plots, report, tuning};
use clap::{Args, Subcommand};
use cosim::format::sig;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Command {
    #[command(subcommand)]
    action: Option<Action>,
    #[command(flatten)]
    suite: SuiteArgs,
}

#[derive(Subcommand, Debug)]
enum Action {
    /// Ultimate gain and period and Tyreus-Luyben gains, by linearisation and by the nonlinear P-only experiment
    Tune(TuneArgs),
    /// The robustness campaign: the three controllers on plants drawn at random (load 0-9.07 kg, beta_e +-50 %, p_s 6.5-8.5 bar, c_v +-20 %)
    Robustness(RobustnessArgs),
    /// Identify the braid angle alpha0 (section 4.1) and the valve flow coefficient c_v (section 4.2), on the plant FMU or from a CSV
    Identify(IdentifyArgs),
}

#[derive(Args, Debug)]
struct RobustnessArgs {
    /// Plants (Monte Carlo points); each runs the step and the 1 Hz sine for every controller
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u32).range(1..))]
    runs: u32,
    /// Seed of the plants' random draws
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Worker threads (default: every core)
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    #[arg(long, default_value = "M-CAL")]
    set: String,
    /// Output folder (sweep.csv, which an interrupted campaign resumes from, summary.csv, worst.csv, SVG plots, report.html)
    #[arg(long, default_value = "out/meller2018/robustness")]
    out: PathBuf,
    /// A controller fails on a plant whose RMS error at 1 Hz exceeds this, deg
    #[arg(long, default_value_t = 5.0, value_parser = positive_number)]
    fail_rms: f64,
    /// ... or whose step overshoot exceeds this, %
    #[arg(long, default_value_t = 50.0, value_parser = positive_number)]
    fail_overshoot: f64,
}

fn positive_number(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => Err(format!("`{s}` is not a number above 0")),
    }
}

#[derive(Args, Debug)]
struct IdentifyArgs {
    /// What to identify: alpha0, cv, or both (virtual experiments only)
    #[arg(default_value = "both", value_parser = ["alpha0", "cv", "both"])]
    what: String,
    /// Measured data instead of the virtual experiment: for alpha0 `theta [deg]`, `volume [ml]`;
    /// for cv `time [s]`, `u_v [V]`, `q_v [L/min]`, `p_s [bar]` (the tests at each pressure one after another)
    #[arg(long)]
    csv: Option<PathBuf>,
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Plant parameter set whose FMU values are compared (and, for alpha0 from a CSV, whose N, r0, l0, R, theta0 are used)
    #[arg(long, default_value = "M-CAL")]
    set: String,
    /// Your rig's geometry for alpha0 from a CSV, over the set's: NAME=VALUE[unit] for N, r0, l0, R, theta0 (repeat;
    /// SI or a display unit of the plant FMU, e.g. r0=6.35mm, theta0=-40deg)
    #[arg(long = "geometry", value_name = "NAME=VALUE")]
    geometry: Vec<String>,
    #[arg(long, default_value = "out/meller2018/identification")]
    out: PathBuf,
}

fn positive_frequency(s: &str) -> Result<f64, Error> {
    match s.trim().parse::<f64>() {
        Ok(f) if f > 0.0 && f.is_finite() => Ok(f),
        _ => Err(Error::Invalid(format!("`{s}` is not a frequency in Hz above 0"))),
    }
}

#[derive(Args, Debug)]
struct SuiteArgs {
    /// Folder with the packaged FMUs and the .ssv parameter files
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Output folder for the CSV files, SVG plots and report.html
    #[arg(long, default_value = "out/meller2018")]
    out: PathBuf,
    /// Plant parameter set: M-CAL (calibrated, reproduces the paper) or M-STIFF (stiff oil)
    #[arg(long, default_value = "M-CAL")]
    set: String,
    /// Controllers, comma-separated: pi, piff, pipff
    #[arg(long, default_value = "pi,piff,pipff", value_delimiter = ',')]
    controllers: Vec<String>,
    /// Sine frequencies in Hz, comma-separated (default: 1/8 ... 1 Hz in steps of 1/8)
    #[arg(long, value_delimiter = ',', value_parser = positive_frequency)]
    frequencies: Option<Vec<f64>>,
    /// Leave out the step test
    #[arg(long)]
    no_step: bool,
    /// Leave out the load-torque step (Table 2's disturbance rejection)
    #[arg(long)]
    no_disturbance: bool,
    /// Gains: `spec` (the FMU defaults) or `tuned` (Tyreus-Luyben by linearisation of the chosen set).
    /// Default: spec for M-CAL, tuned otherwise
    #[arg(long, value_parser = ["spec", "tuned"])]
    gains: Option<String>,
    /// Worker threads (1 or more)
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..))]
    threads: u16,
    /// Write every n-th sample to the CSV time series (1 = every 1 ms)
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..))]
    csv_every: u32,
}

#[derive(Args, Debug)]
struct TuneArgs {
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    #[arg(long, default_value = "M-CAL")]
    set: String,
    /// linear, nonlinear or both
    #[arg(long, default_value = "both", value_parser = ["linear", "nonlinear", "both"])]
    method: String,
}

pub fn run(cmd: Command) -> Result<(), Error> {
    match cmd.action {
        Some(Action::Tune(t)) => tune(&t.dist, &t.set, &t.method),
        Some(Action::Identify(a)) => identify(a),
        Some(Action::Robustness(a)) => robustness(a),
        None => meller(cmd.suite),
    }
}

/// The gains Tyreus-Luyben gives for the linearised set (SI), by name.
fn tuned_gains(setup: &cosim::Setup) -> Result<Vec<(String, f64)>, Error> {
    let empty = Vec::new();
    let set = setup.set("plant").map_or(&empty, |(_, v)| v);
    let p = tuning::plant_parameters(&setup.fmu("plant")?.md, set)?;
    let pi = tuning::linear_pi(&p, -10f64.to_radians(), 1e-3)?;
    let outer = tuning::linear_outer(&p, -10f64.to_radians(), 1e-3, 2e-5)?;
    Ok(vec![("Kp".into(), pi.kp), ("Ki".into(), pi.ki), ("Kp_outer".into(), outer.kp), ("Ki_outer".into(), outer.ki)])
}

fn meller(a: SuiteArgs) -> Result<(), Error> {
    let started = Instant::now();
    let setup = crate::setup(&a.dist, &a.set)?;
    for c in &a.controllers {
        setup.spec.variant(c)?;
    }
    let mut tests: Vec<Test> = if a.no_step { vec![] } else { vec![Test::Step] };
    tests.extend(a.frequencies.unwrap_or_else(suite::paper_frequencies).into_iter().map(Test::Sine));
    if !a.no_disturbance {
        tests.push(Test::Disturbance);
    }
    if tests.is_empty() {
        return Err(Error::Invalid("nothing to run: --no-step, --no-disturbance and no frequencies".into()));
    }
    let gains = a.gains.unwrap_or(if a.set == "M-CAL" { "spec".into() } else { "tuned".into() });
    let gains = if gains == "tuned" {
        let g = tuned_gains(&setup)?;
        println!(
            "Gains: Tyreus-Luyben by linearisation of {}: Kp {:.4} V/deg, Ki {:.4} V/(deg s), Kp_outer {:.4} bar/deg, Ki_outer {:.4} bar/(deg s)",
            a.set,
            g[0].1.to_radians(),
            g[1].1.to_radians(),
            g[2].1.to_radians() * 1e-5,
            g[3].1.to_radians() * 1e-5
        );
        g
    } else {
        println!("Gains: the controller FMU's defaults (docs/meller2018.md section 4).");
        Vec::new()
    };
    let threads = usize::from(a.threads);
    let runs = a.controllers.len() * tests.len();
    println!("Parameter set {}; {runs} runs on {threads} threads, 1 ms communication step.", a.set);
    let bar = cosim::progress::Progress::new(runs, "runs");
    let results = suite::suite(&setup, &a.controllers, &tests, &gains, threads, &|done, name| bar.finished(done, name))?;
    bar.finish();
    let simulated: f64 = results.iter().map(|r| r.duration).sum();
    let wall = started.elapsed().as_secs_f64();
    eprintln!("  {} runs, {simulated:.0} s simulated in {wall:.2} s of wall time", results.len());
    println!();
    print!("{}", report::step_table(&setup, &results));
    print!("{}", report::frequency_table(&setup, &results));
    print!("{}", report::disturbance_table(&setup, &results));
    for r in &results {
        let label = setup.spec.variant(&r.controller).map_or(r.controller.clone(), |v| v.label.clone());
        for (inst, m) in &r.trace.messages {
            println!("  [{label} {} {}] {}: {}", r.test.key(), inst, m.category, m.message);
        }
    }
    let out = &a.out;
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io(&path, e))
    };
    for r in &results {
        write(&format!("{}_{}.csv", r.controller, r.test.key()), r.trace.every(a.csv_every as usize).to_csv())?;
    }
    write("step_metrics.csv", report::step_csv(&results))?;
    write("frequency_response.csv", report::frequency_csv(&results))?;
    if results.iter().any(|r| r.test == Test::Disturbance) {
        write("disturbance.csv", report::disturbance_csv(&results))?;
        plots::disturbance(&setup, &results, &out.join("disturbance.svg"))?;
    }
    plots::step(&setup, &results, &out.join("step.svg"))?;
    plots::bode(&setup, &results, &out.join("bode.svg"))?;
    plots::tracking(&setup, &results, 0.25, &out.join("tracking_0.25Hz.svg"))?;
    plots::tracking(&setup, &results, 1.0, &out.join("tracking_1Hz.svg"))?;
    let loops = crate::hysteresis::loops(&setup)?;
    write("hysteresis_loop.csv", loops.csv(&crate::hysteresis::X, &crate::hysteresis::Y))?;
    let title = format!("Slow valve cycle of the plant alone ({})", a.set);
    loops.plot(&out.join("hysteresis.svg"), &title, &crate::hysteresis::X, &crate::hysteresis::Y)?;
    println!(
        "\nHysteresis loop (slow valve cycle, p_m against theta at mid-stroke): {} bar with the muscles' friction, {} bar without",
        cosim::format::sig(loops.on.width * 1e-5, 3),
        cosim::format::sig(loops.off.width * 1e-5, 3)
    );
    let note = if gains.is_empty() {
        "the controller FMU's defaults (the values of docs/meller2018.md section 4)".to_owned()
    } else {
        format!("Tyreus-Luyben by linearisation of {} (marked `this run` below)", a.set)
    };
    let html =
        crate::html::write(&setup, &results, &crate::html::Context { gains_note: &note, gains: &gains, wall, out, loops: Some(&loops) })?;
    println!(
        "\nWrote CSV time series, metrics, SVG plots and {} to {}",
        html.file_name().map_or("".into(), |f| f.to_string_lossy()),
        out.display()
    );
    Ok(())
}

fn tune(dist: &Path, set: &str, method: &str) -> Result<(), Error> {
    use cosim::format::{engineering, fixed};
    let setup = crate::setup(dist, set)?;
    let empty = Vec::new();
    let values = setup.set("plant").map_or(&empty, |(_, v)| v);
    let p = tuning::plant_parameters(&setup.fmu("plant")?.md, values)?;
    let mut rows: Vec<[String; 6]> = Vec::new();
    let row = |label: &str, t: &tuning::Tuning, pressure: bool| {
        // Display units as the paper gives them (per degree, bar for the
        // outer loop), SI beside them in engineering form.
        let (k, unit, si) = if pressure { (1e-5, "bar", "Pa") } else { (1.0, "V", "V") };
        [
            label.to_owned(),
            format!("{} {unit}/deg", fixed(t.ku.to_radians() * k, 4)),
            format!("{} s", fixed(t.tu, 3)),
            format!("{} {unit}/deg", fixed(t.kp.to_radians() * k, 4)),
            format!("{} {unit}/(deg s)", fixed(t.ki.to_radians() * k, 4)),
            format!("Kp {}, Ki {}", engineering(t.kp, &format!("{si}/rad"), 4), engineering(t.ki, &format!("{si}/(rad s)"), 4)),
        ]
    };
    let lin_pi = tuning::linear_pi(&p, -10f64.to_radians(), 1e-3)?;
    let lin_outer = tuning::linear_outer(&p, -10f64.to_radians(), 1e-3, 2e-5)?;
    if method == "linear" || method == "both" {
        rows.push(row("PI, linearisation at -10 deg", &lin_pi, false));
        rows.push(row("cascade outer PI, linearisation (Kpi 2 V/bar)", &lin_outer, true));
    }
    if method == "nonlinear" || method == "both" {
        eprintln!("  P-only experiments on the co-simulation (1 deg set-point step, tau_c = 0) ...");
        rows.push(row("PI, nonlinear P-only experiment", &tuning::nonlinear(&setup, "pi", lin_pi.ku)?, false));
        rows.push(row("cascade outer PI, nonlinear P-only experiment", &tuning::nonlinear(&setup, "pipff", lin_outer.ku)?, true));
    }
    let header = ["method", "Ku", "tu", "Kp", "Ki", "Tyreus-Luyben gains in SI"];
    let widths: Vec<usize> =
        (0..6).map(|c| rows.iter().map(|r| r[c].chars().count()).chain([header[c].len()]).max().unwrap_or(0)).collect();
    let line = |cells: &[&str]| {
        let mut s = format!("{:<w$}", cells[0], w = widths[0]);
        for (c, x) in cells.iter().enumerate().skip(1) {
            s.push_str(&if c == 5 { format!("  {x}") } else { format!("  {x:>w$}", w = widths[c]) });
        }
        println!("{}", s.trim_end());
    };
    println!("Ultimate gain Ku and period tu, and the Tyreus-Luyben gains (Kp = Ku/3.2, Ti = 2.2 tu), parameter set {set}:");
    line(&header);
    for r in &rows {
        line(&r.iter().map(String::as_str).collect::<Vec<_>>());
    }
    Ok(())
}

fn identify(a: IdentifyArgs) -> Result<(), Error> {
    use crate::identify as id;
    use crate::idreport::{self, Results};
    use cosim::format::fixed;
    if a.csv.is_some() && a.what == "both" {
        return Err(Error::Invalid(
            "--csv holds one experiment's data: give `identify alpha0 --csv FILE` or `identify cv --csv FILE`".into(),
        ));
    }
    if let Some(c) = &a.csv {
        if !c.is_file() {
            return Err(Error::Invalid(format!("--csv {}: no such file", c.display())));
        }
    }
    let setup = crate::setup(&a.dist, &a.set)?;
    let mut plant = id::plant_parameters(&setup)?;
    if !a.geometry.is_empty() && (a.what != "alpha0" || a.csv.is_none()) {
        return Err(Error::Invalid("--geometry describes your rig: give it with `identify alpha0 --csv FILE`".into()));
    }
    for g in &a.geometry {
        id::set_geometry(&mut plant.geometry, &setup.fmu("plant")?.md, g)?;
    }
    if !a.geometry.is_empty() {
        let shown: Vec<String> = id::rig_geometry().map(|p| format!("{} {}", p.meta.name, sig((p.get)(&plant.geometry), 6))).collect();
        println!("  (your rig's geometry, SI: {})", shown.join(", "));
    }
    let mut r = Results { fmu_alpha0: plant.geometry.alpha0, fmu_cv: plant.valve.c_v, set: a.set.clone(), ..Results::default() };
    // Read the user's data first: a bad file is refused before any work.
    let alpha0_csv = if a.what == "alpha0" { a.csv.as_deref().map(id::alpha0_from_csv).transpose()? } else { None };
    let cv_csv = if a.what == "cv" { a.csv.as_deref().map(id::no_load_from_csv).transpose()? } else { None };
    std::fs::create_dir_all(&a.out).map_err(|e| Error::io(&a.out, e))?;
    let deg = 180.0 / std::f64::consts::PI;
    if a.what != "cv" {
        let (data, from) = match alpha0_csv {
            Some(d) => (d, a.csv.as_deref().map_or(String::new(), |p| p.display().to_string())),
            None => (id::alpha0_virtual(&setup)?, format!("the plant FMU (virtual experiment, {} V, V_m and theta)", id::ALPHA0_COMMAND)),
        };
        let fit = id::fit_alpha0(&plant.geometry, &data)?;
        println!(
            "alpha0 = {} +- {} deg (95 %), RMS residual {:.3} ml; the FMU's alpha0 {} deg; the paper 29.7 deg",
            fixed(fit.alpha0 * deg, 4),
            fixed(fit.ci95 * deg, 4),
            fit.rms * 1e6,
            fixed(plant.geometry.alpha0 * deg, 4)
        );
        if let Some(v_in) = &data.delivered_through_valve {
            let by_valve = id::VolumeData { theta: data.theta.clone(), volume: v_in.clone(), delivered_through_valve: None };
            let f = id::fit_alpha0(&plant.geometry, &by_valve)?;
            println!("  (fitting V_in, what a flowmeter at the valve reads, oil compression included: {} deg)", fixed(f.alpha0 * deg, 3));
            r.alpha0_from_valve = Some(f);
        }
        idreport::alpha0_files(&a.out, &plant.geometry, &fit, &data, &a.set)?;
        r.alpha0 = Some((fit, data, from));
    }
    if a.what != "alpha0" {
        let (tests, from) = match cv_csv {
            Some(t) => (t, a.csv.as_deref().map_or(String::new(), |p| p.display().to_string())),
            None => (
                id::no_load_virtual(&setup, &id::no_load_pressures())?,
                "the plant FMU with load = 1 (valve ports A and B connected), +-10 V at 0.25 Hz, 3.45 ... 17.24 bar".to_owned(),
            ),
        };
        // A recording skips each test's first period (the valve's start-up);
        // the virtual tests start at rest and skip the first half.
        let mut points = Vec::new();
        for t in &tests {
            let (from_time, period) =
                if a.csv.is_some() { id::recorded_start(t)? } else { (id::NO_LOAD_FROM, 1.0 / id::NO_LOAD_FREQUENCY) };
            let g = id::flow_gain(t, from_time)?;
            if let Some(w) = id::crossing_warning(t, &g, from_time, period) {
                eprintln!("cosim: warning: c_v: {w}");
            }
            points.push(g);
        }
        if a.csv.is_some() {
            println!("  (each recorded test from one period of its command after its first sample: the valve's start-up left out)");
        }
        let fit = id::fit_cv(points)?;
        let k = hydraulics::servovalve::C_V_DISPLAY.1;
        println!(
            "c_v = {} +- {} L/min/(V sqrt(bar)) (95 %); the FMU's c_v {}; the paper 1.34",
            fixed(fit.c_v * k, 5),
            fixed(fit.ci95 * k, 5),
            fixed(plant.valve.c_v * k, 5)
        );
        for g in &fit.points {
            println!("  p_s {:6.2} bar: q_sat {:.3} L/min, K_q0 {:.4} L/min/V", g.p_s / 1e5, g.q_sat * 6e4, g.gain * 6e4);
        }
        idreport::cv_files(&a.out, &fit, &tests, &a.set)?;
        r.cv = Some((fit, tests, from));
    }
    std::fs::write(a.out.join("identification.csv"), idreport::summary_csv(&r)).map_err(|e| Error::io(&a.out, e))?;
    let page = idreport::page(&r, &setup, &a.out)?;
    println!("Wrote CSV files, SVG plots and {} to {}", page.file_name().map_or("".into(), |f| f.to_string_lossy()), a.out.display());
    Ok(())
}

/// Every core of the machine.
pub fn all_cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn robustness(a: RobustnessArgs) -> Result<(), Error> {
    use crate::robustness as rb;
    let setup = crate::setup(&a.dist, &a.set)?;
    let threads = a.threads.map_or_else(all_cores, usize::from);
    let runs = a.runs as usize;
    println!(
        "Robustness: {runs} plants around {} (seed {}), 3 controllers, step and 1 Hz sine each: {} co-simulations on {threads} threads.",
        a.set,
        a.seed,
        runs * 6
    );
    let thresholds = crate::tail::Thresholds { rms_deg: a.fail_rms, overshoot: a.fail_overshoot };
    let (an, rows, outcome, wall) = rb::campaign(&setup, runs, a.seed, threads, &a.out, true, &thresholds)?;
    println!("  {}, {wall:.1} s of wall time", outcome.describe());
    let label = |k: &str| setup.spec.variant(k).map_or(k.to_owned(), |v| v.label.clone());
    println!("{:<24} {:<10} {:>10} {:>10} {:>10} {:>10}", "metric", "controller", "p5", "median", "p95", "p5-p95");
    for (m, (_, title, unit, _)) in rb::BADNESS.iter().enumerate() {
        for (c, k) in an.controllers.iter().enumerate() {
            let s = &an.summaries[c][m];
            println!(
                "{:<24} {:<10} {:>10.4} {:>10.4} {:>10.4} {:>10.4}",
                format!("{title} [{unit}]"),
                label(k),
                s.p5,
                s.median,
                s.p95,
                s.p90_range()
            );
        }
    }
    println!(
        "Runs that did not settle: {}; failed points: {}",
        an.controllers.iter().zip(&an.unsettled).map(|(c, n)| format!("{} {n}", label(c))).collect::<Vec<_>>().join(", "),
        an.failed
    );
    println!("Failures ({}):", thresholds.describe());
    for (k, t) in an.controllers.iter().zip(&an.tails) {
        let (at, re) = (&t.attenuation, &t.resonance);
        let extreme = |n: usize, x: f64, word: &str| if n == 0 { String::new() } else { format!(" ({word} {x:.2} dB)") };
        println!(
            "  {:<10} {} of {} ({:.1} %); at 1 Hz attenuated on {} plants{}, resonant on {}{}",
            label(k),
            t.failures.len(),
            an.runs,
            100.0 * t.failures.len() as f64 / an.runs.max(1) as f64,
            at.n,
            extreme(at.n, at.max, "deepest"),
            re.n,
            extreme(re.n, re.max, "largest")
        );
    }
    println!(
        "The five worst plants per controller by RMS error at 1 Hz (controller, point, m_load, beta_e, p_s, c_v (SI), RMS deg, overshoot %):"
    );
    for r in rb::worst_rows(&setup, &an, &rows) {
        println!("  {}", r.join(", "));
    }
    println!("{}", rb::verdict(&setup, &an));
    println!("Wrote sweep.csv, summary.csv, worst.csv, boxes.svg, histograms.svg and report.html to {}", a.out.display());
    Ok(())
}
