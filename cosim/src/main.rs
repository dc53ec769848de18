//! `cosim`: the project's co-simulation master on the command line.

use clap::{Parser, Subcommand};
use cosim::experiments::{self, Controller, Setup, Test};
use cosim::signals::{Chirp, Signal, Sine, Table};
use cosim::{Fmu, System, plots, report, tuning};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

#[derive(Parser)]
#[command(name = "cosim", version, about = "FMI 2.0 co-simulation master for the McKibben muscle FMUs (and any co-simulation FMU)")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Meller 2018 suite: Eq. 9 step and sines for the three controllers, with report, CSV and SVG plots
    Meller {
        /// Folder with the packaged FMUs and the .ssv parameter files
        #[arg(long, default_value = "dist")]
        dist: PathBuf,
        /// Output folder for CSV files and SVG plots
        #[arg(long, default_value = "out/meller")]
        out: PathBuf,
        /// Plant parameter set: M-CAL (calibrated, reproduces the paper) or M-STIFF (stiff oil)
        #[arg(long, default_value = "M-CAL")]
        set: String,
        /// Controllers, comma-separated: pi, piff, pipff
        #[arg(long, default_value = "pi,piff,pipff", value_delimiter = ',')]
        controllers: Vec<String>,
        /// Sine frequencies in Hz, comma-separated (default: 1/8 ... 1 Hz in steps of 1/8)
        #[arg(long, value_delimiter = ',')]
        frequencies: Option<Vec<f64>>,
        /// Leave out the step test
        #[arg(long)]
        no_step: bool,
        /// Gains: `spec` (the FMU defaults, spec section 2) or `tuned` (Tyreus-Luyben by linearisation of
        /// the chosen set). Default: spec for M-CAL, tuned otherwise
        #[arg(long)]
        gains: Option<String>,
        /// Worker threads
        #[arg(long, default_value_t = 2)]
        threads: usize,
        /// Write every n-th sample to the CSV time series (1 = every 1 ms)
        #[arg(long, default_value_t = 10)]
        csv_every: usize,
    },
    /// Ultimate gain and period and Tyreus-Luyben gains, by linearisation and by the nonlinear P-only experiment
    Tune {
        #[arg(long, default_value = "dist")]
        dist: PathBuf,
        #[arg(long, default_value = "M-CAL")]
        set: String,
        /// linear, nonlinear or both
        #[arg(long, default_value = "both")]
        method: String,
    },
    /// Co-simulate any FMUs: instances step in the order given by --fmu
    Run {
        /// NAME=PATH of an FMU (repeat; order = execution order)
        #[arg(long = "fmu", required = true)]
        fmus: Vec<String>,
        /// NAME.VAR=VALUE[unit], e.g. plant.theta_start=-10deg or plant.p_s=7.6bar
        #[arg(long = "param")]
        params: Vec<String>,
        /// FROM.VAR=TO.VAR: connect an output to an input
        #[arg(long = "connect")]
        connections: Vec<String>,
        /// NAME.VAR=OFFSET,AMPLITUDE,FREQUENCY: drive an input with a sine (SI)
        #[arg(long = "sine")]
        sines: Vec<String>,
        /// NAME.VAR=OFFSET,AMPLITUDE,F0,F1,DURATION: drive an input with a linear chirp (SI)
        #[arg(long = "chirp")]
        chirps: Vec<String>,
        /// NAME.VAR=FILE.csv: drive an input from a time,value table
        #[arg(long = "table")]
        tables: Vec<String>,
        /// NAME.VAR to log (repeat)
        #[arg(long = "log")]
        logs: Vec<String>,
        #[arg(long, default_value_t = 10.0)]
        stop: f64,
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// CSV file for the log (default: standard output)
        #[arg(long)]
        out: Option<PathBuf>,
        /// Pace the steps by the wall clock and report jitter, doStep cost and overruns
        #[arg(long)]
        realtime: bool,
    },
    /// Test-bench emulator: a plant FMU answering the HydraulicMuscleArmProxy FMU over UDP
    Bench {
        /// The plant FMU that stands in for the bench
        #[arg(long, default_value = "dist/HydraulicMuscleArm.fmu")]
        fmu: PathBuf,
        /// Address to listen on
        #[arg(long, default_value = "127.0.0.1:50400")]
        listen: String,
        /// VAR=VALUE[unit] parameters of the plant, e.g. theta_start=-15deg
        #[arg(long = "param")]
        params: Vec<String>,
        /// Drop every n-th reply (0: none), to exercise the proxy's loss handling
        #[arg(long, default_value_t = 0)]
        drop_every: u64,
        /// Exit after this many seconds without a request
        #[arg(long, default_value_t = 10.0)]
        idle_exit: f64,
    },
}

/// "−10deg" → (−10, "deg"); "7.6e5" → (7.6e5, "").
fn value_with_unit(s: &str) -> Result<(f64, String), String> {
    let s = s.trim();
    let split = s
        .char_indices()
        .find(|&(i, c)| c.is_alphabetic() && !(c == 'e' || c == 'E') || (c == 'e' && s[i + 1..].starts_with(|d: char| d.is_alphabetic())))
        .map_or(s.len(), |(i, _)| i);
    let (num, unit) = s.split_at(split);
    let v: f64 = num.trim().parse().map_err(|_| format!("`{s}` is not a number with an optional unit"))?;
    Ok((v, unit.trim().to_owned()))
}

fn meller(
    dist: &Path,
    out: &Path,
    set: &str,
    controllers: &[String],
    frequencies: Option<Vec<f64>>,
    no_step: bool,
    gains: Option<String>,
    threads: usize,
    csv_every: usize,
) -> Result<(), String> {
    let started = Instant::now();
    let controllers: Vec<Controller> = controllers.iter().map(|c| Controller::parse(c)).collect::<Result<_, _>>()?;
    let mut tests: Vec<Test> = if no_step { vec![] } else { vec![Test::Step] };
    tests.extend(frequencies.unwrap_or_else(experiments::paper_frequencies).into_iter().map(Test::Sine));
    let mut setup = Setup::load(dist, set)?;
    let gains = gains.unwrap_or(if set == "M-CAL" { "spec".into() } else { "tuned".into() });
    match gains.as_str() {
        "spec" => println!("Gains: the controller FMU's defaults (spec section 2)."),
        "tuned" => {
            let p = tuning::plant_parameters(&setup.plant.md, &setup.plant_parameters)?;
            let pi = tuning::linear_pi(&p, -10f64.to_radians(), 1e-3)?;
            let outer = tuning::linear_outer(&p, -10f64.to_radians(), 1e-3, 2e-5)?;
            setup.controller_parameters = vec![
                ("Kp".into(), pi.kp),
                ("Ki".into(), pi.ki),
                ("Kp_outer".into(), outer.kp),
                ("Ki_outer".into(), outer.ki),
            ];
            println!(
                "Gains: Tyreus-Luyben by linearisation of {set}: Kp {:.4} V/deg, Ki {:.4} V/(deg s), Kp_outer {:.4} bar/deg, Ki_outer {:.4} bar/(deg s)",
                pi.kp.to_radians(),
                pi.ki.to_radians(),
                outer.kp.to_radians() * 1e-5,
                outer.ki.to_radians() * 1e-5
            );
        }
        g => return Err(format!("--gains {g}: use spec or tuned")),
    }
    println!("Parameter set {set}; {} runs on {threads} threads, 1 ms communication step.", controllers.len() * tests.len());
    let progress = |done: usize, total: usize| {
        eprint!("\r  running {done:>3}/{total}");
        let _ = std::io::stderr().flush();
    };
    let results = experiments::suite(&setup, &controllers, &tests, threads, &progress)?;
    let simulated: f64 = results.iter().map(|r| r.test.duration()).sum();
    let wall = started.elapsed().as_secs_f64();
    eprintln!("\r  {} runs, {simulated:.0} s simulated in {wall:.2} s of wall time", results.len());
    println!();
    print!("{}", report::step_table(&results));
    print!("{}", report::frequency_table(&results));
    for r in &results {
        for (inst, m) in &r.trace.messages {
            println!("  [{} {} {}] {}: {}", r.controller.label(), r.test.key(), inst, m.category, m.message);
        }
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    for r in &results {
        let mut t = r.trace.clone();
        let keep: Vec<usize> = (0..t.time.len()).step_by(csv_every.max(1)).collect();
        t.time = keep.iter().map(|&i| t.time[i]).collect();
        for c in &mut t.columns {
            *c = keep.iter().map(|&i| c[i]).collect();
        }
        let path = out.join(format!("{}_{}.csv", r.controller.key(), r.test.key()));
        std::fs::write(&path, t.to_csv()).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    write_metrics(&results, out)?;
    plots::step(&results, &out.join("step.svg"))?;
    plots::bode(&results, &out.join("bode.svg"))?;
    plots::tracking(&results, 0.25, &out.join("tracking_0.25Hz.svg"))?;
    plots::tracking(&results, 1.0, &out.join("tracking_1Hz.svg"))?;
    println!("\nWrote CSV time series, metrics and SVG plots to {}", out.display());
    Ok(())
}

fn write_metrics(results: &[experiments::RunResult], out: &Path) -> Result<(), String> {
    let mut step = String::from("controller,rise_0_100_s,rise_10_90_s,delay_s,settling_5pct_s,overshoot_pct,max_u_V\n");
    let mut freq = String::from("controller,frequency_Hz,magnitude_dB,phase_deg,rms_error_deg,max_u_V\n");
    let f = |v: Option<f64>| v.map_or("".into(), |x| format!("{x}"));
    for r in results {
        match r.test {
            Test::Step => {
                let m = r.step_metrics();
                step.push_str(&format!(
                    "{},{},{},{},{},{},{}\n",
                    r.controller.key(),
                    f(m.rise),
                    f(m.rise_10_90),
                    f(m.delay),
                    f(m.settling),
                    m.overshoot,
                    r.max_u()
                ));
            }
            Test::Sine(_) => {
                if let Some(p) = r.frequency_point() {
                    freq.push_str(&format!(
                        "{},{},{},{},{},{}\n",
                        r.controller.key(),
                        p.frequency,
                        p.magnitude_db,
                        p.phase_deg,
                        p.rms_error_deg,
                        r.max_u()
                    ));
                }
            }
        }
    }
    std::fs::write(out.join("step_metrics.csv"), step).map_err(|e| e.to_string())?;
    std::fs::write(out.join("frequency_response.csv"), freq).map_err(|e| e.to_string())
}

fn tune(dist: &Path, set: &str, method: &str) -> Result<(), String> {
    let setup = Setup::load(dist, set)?;
    let p = tuning::plant_parameters(&setup.plant.md, &setup.plant_parameters)?;
    let show = |label: &str, t: &tuning::Tuning, pressure: bool| {
        let (k, unit) = if pressure { (1e-5, "bar") } else { (1.0, "V") };
        println!(
            "{label:<44} Ku {:.4} {unit}/deg  tu {:.3} s  ->  Kp {:.4} {unit}/deg  Ki {:.4} {unit}/(deg s)  (SI: Kp {:.4e}, Ki {:.4e})",
            t.ku.to_radians() * k,
            t.tu,
            t.kp.to_radians() * k,
            t.ki.to_radians() * k,
            t.kp,
            t.ki
        );
    };
    let lin_pi = tuning::linear_pi(&p, -10f64.to_radians(), 1e-3)?;
    let lin_outer = tuning::linear_outer(&p, -10f64.to_radians(), 1e-3, 2e-5)?;
    if method == "linear" || method == "both" {
        show("PI, linearisation at -10 deg:", &lin_pi, false);
        show("cascade outer PI, linearisation (Kpi 2 V/bar):", &lin_outer, true);
    }
    if method == "nonlinear" || method == "both" {
        eprintln!("  P-only experiments on the co-simulation (1 deg set-point step, tau_c = 0) ...");
        let nl_pi = tuning::nonlinear(&setup, Controller::Pi, lin_pi.ku)?;
        show("PI, nonlinear P-only experiment:", &nl_pi, false);
        let nl_outer = tuning::nonlinear(&setup, Controller::PiPFf, lin_outer.ku)?;
        show("cascade outer PI, nonlinear P-only experiment:", &nl_outer, true);
    }
    if !["linear", "nonlinear", "both"].contains(&method) {
        return Err(format!("--method {method}: use linear, nonlinear or both"));
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn run(
    fmus: &[String],
    params: &[String],
    connections: &[String],
    sines: &[String],
    chirps: &[String],
    tables: &[String],
    logs: &[String],
    stop: f64,
    step: f64,
    out: Option<PathBuf>,
    realtime: bool,
) -> Result<(), String> {
    let pair = |s: &str, what: &str| s.split_once('=').map(|(a, b)| (a.trim().to_owned(), b.trim().to_owned())).ok_or(format!("{what} `{s}`: expected A=B"));
    let mut loaded = Vec::new();
    for f in fmus {
        let (name, path) = pair(f, "--fmu")?;
        loaded.push((name, Fmu::load(Path::new(&path))?));
    }
    let mut sys = System::new();
    for (name, fmu) in &loaded {
        sys.add(name, fmu)?;
    }
    for p in params {
        let (var, value) = pair(p, "--param")?;
        let (v, unit) = value_with_unit(&value)?;
        sys.parameter(&var, v, &unit)?;
    }
    for c in connections {
        let (from, to) = pair(c, "--connect")?;
        sys.connect(&from, &to)?;
    }
    let numbers = |s: &str, flag: &str, n: usize, what: &str| -> Result<(String, Vec<f64>), String> {
        let (var, spec) = pair(s, flag)?;
        let v: Vec<f64> = spec.split(',').map(|x| x.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| format!("{flag} {s}: need {what}"))?;
        if v.len() != n {
            return Err(format!("{flag} {s}: need {what}"));
        }
        Ok((var, v))
    };
    for s in sines {
        let (var, v) = numbers(s, "--sine", 3, "OFFSET,AMPLITUDE,FREQUENCY")?;
        let sig: Arc<dyn Signal> = Arc::new(Sine { offset: v[0], amplitude: v[1], frequency: v[2] });
        sys.drive(&var, sig, false)?;
    }
    for s in chirps {
        let (var, v) = numbers(s, "--chirp", 5, "OFFSET,AMPLITUDE,F0,F1,DURATION")?;
        let sig: Arc<dyn Signal> = Arc::new(Chirp { offset: v[0], amplitude: v[1], f0: v[2], f1: v[3], duration: v[4] });
        sys.drive(&var, sig, false)?;
    }
    for t in tables {
        let (var, file) = pair(t, "--table")?;
        let text = std::fs::read_to_string(&file).map_err(|e| format!("{file}: {e}"))?;
        let sig: Arc<dyn Signal> = Arc::new(Table::from_csv(&text).map_err(|e| format!("{file}: {e}"))?);
        sys.drive(&var, sig, false)?;
    }
    for l in logs {
        sys.log(l, l)?;
    }
    let trace = if realtime {
        let (trace, stats) = sys.run_realtime(0.0, stop, step)?;
        eprint!("{}", stats.report());
        trace
    } else {
        sys.run(0.0, stop, step)?
    };
    for (inst, m) in &trace.messages {
        eprintln!("[{inst}] {}: {}", m.category, m.message);
    }
    match out {
        Some(p) => std::fs::write(&p, trace.to_csv()).map_err(|e| format!("{}: {e}", p.display()))?,
        None => print!("{}", trace.to_csv()),
    }
    Ok(())
}

fn bench(path: &Path, listen: &str, params: &[String], drop_every: u64, idle_exit: f64) -> Result<(), String> {
    let fmu = Fmu::load(path)?;
    let mut values = Vec::new();
    for p in params {
        let (name, value) = p.split_once('=').ok_or(format!("--param {p}: expected VAR=VALUE"))?;
        let var = fmu.md.variable(name.trim()).ok_or(format!("the bench FMU has no `{name}`"))?;
        let (v, unit) = value_with_unit(value)?;
        values.push((var.value_reference, fmu.md.to_si(var, v, &unit)?));
    }
    let socket = std::net::UdpSocket::bind(listen).map_err(|e| format!("{listen}: {e}"))?;
    eprintln!("bench: {} on {}", fmu.model_identifier(), socket.local_addr().map_err(|e| e.to_string())?);
    let options = cosim::bench::BenchOptions { drop_every, idle_exit: std::time::Duration::from_secs_f64(idle_exit) };
    let served = cosim::bench::serve(&fmu, &values, &socket, &options)?;
    eprintln!("bench: idle for {idle_exit} s after {served} requests; exiting");
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Meller { dist, out, set, controllers, frequencies, no_step, gains, threads, csv_every } => {
            meller(&dist, &out, &set, &controllers, frequencies, no_step, gains, threads, csv_every)
        }
        Command::Tune { dist, set, method } => tune(&dist, &set, &method),
        Command::Run { fmus, params, connections, sines, chirps, tables, logs, stop, step, out, realtime } => {
            run(&fmus, &params, &connections, &sines, &chirps, &tables, &logs, stop, step, out, realtime)
        }
        Command::Bench { fmu, listen, params, drop_every, idle_exit } => bench(&fmu, &listen, &params, drop_every, idle_exit),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim: {e}");
            ExitCode::FAILURE
        }
    }
}
