//! `cosim`: the project's co-simulation master on the command line. The
//! generic commands (`run`, `bench`, `relay`) work with any FMI 2.0 co-simulation
//! FMU or SSP system (`relay` with any UDP traffic); each paper's experiments are one subcommand, from its
//! crate in cosim/experiments (one line each in `registry`).
#![forbid(unsafe_code)]

mod error;
mod fit;
mod registry;
mod sweep;

use clap::{CommandFactory, FromArgMatches, Subcommand};
use cosim::system::Order;
use cosim::{Fmu, System};
use error::Error;
use signals::{Chirp, Signal, Sine, SmoothStep, Step, Table};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

#[derive(clap::Parser)]
#[command(
    name = "cosim",
    version,
    about = "FMI 2.0 co-simulation master for the McKibben muscle FMUs (and any co-simulation FMU or SSP system)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Co-simulate FMUs (instances step in the order of --fmu) or an SSP system
    Run(RunArgs),
    /// Test-bench emulator: a plant FMU answering its proxy FMU (`<Plant>Proxy.fmu`) over UDP
    Bench(BenchArgs),
    /// A UDP relay that loses, duplicates, reorders and delays datagrams (seeded), e.g. between a proxy and its bench
    Relay(RelayArgs),
    /// Fit parameters of an SSP system or of FMUs to a recorded run (Levenberg-Marquardt, 95 % intervals)
    Fit(fit::FitArgs),
    /// A grid or Monte Carlo sweep of a declared system's parameters, measured by its experiments (resumable; threads)
    Sweep(sweep::SweepArgs),
}

fn finite(s: &str) -> Result<f64, Error> {
    match s.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(Error::Invalid(format!("`{s}` is not a finite number"))),
    }
}

fn positive(s: &str) -> Result<f64, Error> {
    match finite(s)? {
        x if x > 0.0 => Ok(x),
        x => Err(Error::Invalid(format!("{x} must be above 0"))),
    }
}

#[derive(clap::Args)]
#[command(allow_negative_numbers = true)]
struct RunArgs {
    /// An .ssp system to run (its components, bindings and connections); more FMUs may be added with --fmu
    system: Option<PathBuf>,
    /// NAME=PATH of an FMU (repeat; order = execution order)
    #[arg(long = "fmu")]
    fmus: Vec<String>,
    /// NAME.VAR=VALUE[unit], e.g. plant.theta_start=-10deg or plant.p_s=7.6bar (a display unit of the variable, or SI);
    /// an enumeration by item name or code, e.g. controller.mode=pi_ff
    #[arg(long = "param")]
    params: Vec<String>,
    /// FROM.VAR=TO.VAR: connect an output to an input of another instance
    #[arg(long = "connect")]
    connections: Vec<String>,
    /// NAME.VAR=OFFSET,AMPLITUDE,FREQUENCY: drive an input with a sine (SI: the input's unit, Hz).
    /// Every signal option also drives a derivative: NAME.VAR:d=... (first), NAME.VAR:dd=... (second),
    /// with the signal's parameters in the unit of its value
    #[arg(long = "sine")]
    sines: Vec<String>,
    /// NAME.VAR=OFFSET,AMPLITUDE,F0,F1,DURATION: drive an input with a linear chirp (SI, Hz, s)
    #[arg(long = "chirp")]
    chirps: Vec<String>,
    /// NAME.VAR=FROM,TO,T0: drive an input with a step from FROM to TO at T0 (SI, s)
    #[arg(long = "jump")]
    jumps: Vec<String>,
    /// NAME.VAR=FROM,TO,T0,TAU: drive an input with the smooth step (1 + tanh((t - T0)/TAU))/2 from FROM to
    /// TO (Eq. 9 of Meller 2018; SI, s)
    #[arg(long = "smooth-step")]
    smooth_steps: Vec<String>,
    /// NAME.VAR=FILE.csv: drive an input from a time,value table (SI)
    #[arg(long = "table")]
    tables: Vec<String>,
    /// NAME.VAR to log (repeat; default: every Real input and output of every instance)
    #[arg(long = "log")]
    logs: Vec<String>,
    /// Stop time [s], the run starts at 0 (default: the .ssp's default experiment, or 10 s)
    #[arg(long, value_parser = positive, value_name = "SECONDS")]
    stop: Option<f64>,
    /// Communication step size [s] with which every FMU steps (1 ms by default)
    #[arg(long, default_value_t = 1e-3, value_parser = positive, value_name = "SECONDS")]
    step: f64,
    /// CSV file for the log (default: standard output)
    #[arg(long)]
    out: Option<PathBuf>,
    /// Pace the steps by the wall clock and report jitter, doStep cost and overruns
    #[arg(long)]
    realtime: bool,
}

#[derive(clap::Args)]
struct BenchArgs {
    /// The plant FMU that stands in for the bench
    #[arg(long, default_value = "dist/HydraulicMuscleArm.fmu")]
    fmu: PathBuf,
    /// Address to listen on
    #[arg(long, default_value = "127.0.0.1:50400")]
    listen: String,
    /// VAR=VALUE[unit] parameters of the plant, e.g. theta_start=-15deg
    #[arg(long = "param")]
    params: Vec<String>,
    /// Drop every n-th reply datagram (0: none), to exercise the proxy's loss handling
    #[arg(long, default_value_t = 0)]
    drop_every: u64,
    /// Exit after this many seconds without a request
    #[arg(long, default_value_t = 10.0, value_parser = positive)]
    idle_exit: f64,
    /// Keep the plant's state and clock when a proxy opens a session, and adopt the session of a proxy this bench does
    /// not know (after a restart) instead of refusing it
    #[arg(long)]
    resume: bool,
}

fn probability(s: &str) -> Result<f64, Error> {
    match finite(s)? {
        p if (0.0..=1.0).contains(&p) => Ok(p),
        p => Err(Error::Invalid(format!("{p} is no probability in [0, 1]"))),
    }
}

/// `MIN..MAX` in milliseconds (or one value for both).
fn millis_range(s: &str) -> Result<(f64, f64), Error> {
    let (lo, hi) = s.split_once("..").unwrap_or((s, s));
    let (lo, hi) = (finite(lo)?, finite(hi)?);
    if lo < 0.0 || hi < lo || hi > 10_000.0 {
        return Err(Error::Invalid(format!("`{s}`: expected MIN..MAX milliseconds with 0 <= MIN <= MAX <= 10000")));
    }
    Ok((lo, hi))
}

#[derive(clap::Args)]
struct RelayArgs {
    /// Address the clients send to
    #[arg(long)]
    listen: String,
    /// Address of the server the datagrams go on to
    #[arg(long)]
    to: String,
    /// Probability that a datagram is lost (each direction)
    #[arg(long, default_value_t = 0.0, value_parser = probability)]
    loss: f64,
    /// Probability that a datagram is sent twice
    #[arg(long, default_value_t = 0.0, value_parser = probability)]
    duplicate: f64,
    /// Probability that a datagram is held back and released after the next one
    #[arg(long, default_value_t = 0.0, value_parser = probability)]
    reorder: f64,
    /// Delay of every datagram, drawn uniformly from MIN..MAX milliseconds
    #[arg(long, default_value = "0..0", value_parser = millis_range)]
    jitter: (f64, f64),
    /// Seed of the faults (each direction has its own stream)
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Exit after this many seconds without a datagram
    #[arg(long, default_value_t = 10.0, value_parser = positive)]
    idle_exit: f64,
}

fn pair<'a>(s: &'a str, what: &str) -> Result<(&'a str, &'a str), Error> {
    s.split_once('=').map(|(a, b)| (a.trim(), b.trim())).ok_or_else(|| Error::Invalid(format!("{what} `{s}`: expected A=B")))
}

/// Everything a run needs, checked before any work starts.
fn run(a: RunArgs) -> Result<(), Error> {
    let ssp = a.system.as_deref().map(cosim::ssp::Ssp::load).transpose()?;
    let mut loaded = Vec::new();
    for f in &a.fmus {
        let (name, path) = pair(f, "--fmu")?;
        if path.ends_with(".ssp") {
            return Err(Error::Invalid(format!("--fmu {f}: {path} is an SSP system; give it as `cosim run {path}`")));
        }
        loaded.push((name.to_owned(), Fmu::load(Path::new(path)).map_err(cosim::Error::from)?));
    }
    if ssp.is_none() && loaded.is_empty() {
        return Err(Error::Invalid("nothing to run: give an .ssp file or at least one --fmu NAME=PATH".into()));
    }
    let mut sys = match &ssp {
        Some(s) => s.system()?,
        None => System::new(),
    };
    for (name, fmu) in &loaded {
        sys.add(name, fmu)?;
    }
    for p in &a.params {
        let (var, value) = pair(p, "--param")?;
        let v = cosim::system::parse_value(value);
        sys.set(var, &v).map_err(|e| Error::from(e).within(format!("--param {p}")))?;
    }
    for c in &a.connections {
        let (from, to) = pair(c, "--connect")?;
        sys.connect(from, to).map_err(|e| Error::from(e).within(format!("--connect {c}")))?;
    }
    let numbers = |s: &str, flag: &str, n: usize, what: &str| -> Result<(String, Vec<f64>), Error> {
        let (var, spec) = pair(s, flag)?;
        let v: Vec<f64> =
            spec.split(',').map(finite).collect::<Result<_, _>>().map_err(|_| Error::Invalid(format!("{flag} {s}: need {what}")))?;
        if v.len() != n {
            return Err(Error::Invalid(format!("{flag} {s}: need {what}")));
        }
        Ok((var.to_owned(), v))
    };
    // A target NAME.VAR:d or NAME.VAR:dd takes the signal's derivative.
    let target = |var: &str| -> (String, Order) {
        match var.rsplit_once(':') {
            Some((v, "d")) => (v.to_owned(), Order::Derivative),
            Some((v, "dd")) => (v.to_owned(), Order::SecondDerivative),
            _ => (var.to_owned(), Order::Value),
        }
    };
    let mut drive = |var: &str, sig: Arc<dyn Signal>| -> Result<(), Error> {
        let (var, order) = target(var);
        Ok(sys.drive(&var, sig, order)?)
    };
    for s in &a.sines {
        let (var, v) = numbers(s, "--sine", 3, "OFFSET,AMPLITUDE,FREQUENCY")?;
        drive(&var, Arc::new(Sine { offset: v[0], amplitude: v[1], frequency: v[2], phase: 0.0 }))?;
    }
    for s in &a.chirps {
        let (var, v) = numbers(s, "--chirp", 5, "OFFSET,AMPLITUDE,F0,F1,DURATION")?;
        if !(v[2] > 0.0 && v[3] > 0.0 && v[4] > 0.0) {
            return Err(Error::Invalid(format!("--chirp {s}: F0, F1 and DURATION must be above 0")));
        }
        drive(&var, Arc::new(Chirp { offset: v[0], amplitude: v[1], f0: v[2], f1: v[3], duration: v[4] }))?;
    }
    for s in &a.jumps {
        let (var, v) = numbers(s, "--jump", 3, "FROM,TO,T0")?;
        drive(&var, Arc::new(Step { from: v[0], to: v[1], t0: v[2] }))?;
    }
    for s in &a.smooth_steps {
        let (var, v) = numbers(s, "--smooth-step", 4, "FROM,TO,T0,TAU")?;
        if v[3] <= 0.0 {
            return Err(Error::Invalid(format!("--smooth-step {s}: TAU must be above 0")));
        }
        drive(&var, Arc::new(SmoothStep::between(v[0], v[1], v[2], v[3])))?;
    }
    for t in &a.tables {
        let (var, file) = pair(t, "--table")?;
        let text = std::fs::read_to_string(file).map_err(|e| Error::Invalid(format!("{file}: {e}")))?;
        drive(var, Arc::new(Table::from_csv(&text).map_err(|e| Error::Invalid(format!("{file}: {e}")))?))?;
    }
    // Nothing named: every input and output, said on stderr so that a user
    // knows.
    let logs = if a.logs.is_empty() {
        let all = sys.real_inputs_and_outputs();
        eprintln!("cosim run: no --log given: logging every input and output ({}): {}", all.len(), all.join(", "));
        all
    } else {
        a.logs.clone()
    };
    for l in &logs {
        sys.log(l, l)?;
    }
    let stop = a.stop.or(ssp.as_ref().and_then(|s| s.stop_time())).unwrap_or(10.0);
    if a.step > stop {
        return Err(Error::Invalid(format!("--step {} is longer than the run ({stop} s)", a.step)));
    }
    let trace = if a.realtime {
        let (trace, stats) = sys.run_realtime(0.0, stop, a.step)?;
        eprint!("{}", stats.report());
        trace
    } else {
        sys.run(0.0, stop, a.step)?
    };
    for (inst, m) in &trace.messages {
        eprintln!("[{inst}] {}: {}", m.category, m.message);
    }
    match a.out {
        Some(p) => std::fs::write(&p, trace.to_csv()).map_err(|e| Error::io(&p, e))?,
        None => print!("{}", trace.to_csv()),
    }
    Ok(())
}

fn bench(a: BenchArgs) -> Result<(), Error> {
    let fmu = Fmu::load(&a.fmu).map_err(cosim::Error::from)?;
    let mut values = Vec::new();
    for p in &a.params {
        let (name, value) = pair(p, "--param")?;
        let var = fmu.md.variable(name).ok_or_else(|| Error::Invalid(format!("--param {p}: the bench FMU has no `{name}`")))?;
        let (v, unit) = cosim::system::number_with_unit(value).map_err(|e| Error::from(e).within(format!("--param {p}")))?;
        values.push((var.value_reference, fmu.md.to_si(var, v, &unit).map_err(Error::Invalid)?));
    }
    let socket = std::net::UdpSocket::bind(&a.listen).map_err(|e| Error::Invalid(format!("{}: {e}", a.listen)))?;
    eprintln!("bench: {} on {}", fmu.model_identifier(), socket.local_addr().map_err(|e| Error::Invalid(e.to_string()))?);
    let options = cosim::bench::BenchOptions {
        drop_every: a.drop_every,
        idle_exit: std::time::Duration::from_secs_f64(a.idle_exit),
        resume: a.resume,
        log_sessions: true,
    };
    let served = cosim::bench::serve(&fmu, &values, &socket, &options)?;
    eprintln!("bench: idle for {} s after {served}; exiting", a.idle_exit);
    Ok(())
}

fn relay(a: RelayArgs) -> Result<(), Error> {
    use std::time::Duration;
    let to: std::net::SocketAddr = a.to.parse().map_err(|e| Error::Invalid(format!("--to {}: {e}", a.to)))?;
    let socket = std::net::UdpSocket::bind(&a.listen).map_err(|e| Error::Invalid(format!("--listen {}: {e}", a.listen)))?;
    let options = cosim::relay::RelayOptions {
        loss: a.loss,
        duplicate: a.duplicate,
        reorder: a.reorder,
        jitter: (Duration::from_secs_f64(a.jitter.0 / 1e3), Duration::from_secs_f64(a.jitter.1 / 1e3)),
        seed: a.seed,
        idle_exit: Duration::from_secs_f64(a.idle_exit),
    };
    options.check()?;
    eprintln!(
        "relay: on {} to {to}: loss {} duplicate {} reorder {} jitter {}..{} ms seed {}",
        socket.local_addr().map_err(|e| Error::Invalid(e.to_string()))?,
        a.loss,
        a.duplicate,
        a.reorder,
        a.jitter.0,
        a.jitter.1,
        a.seed
    );
    let c = cosim::relay::relay(&socket, to, &options)?;
    eprintln!("relay: to server: {}", c.to_server);
    eprintln!("relay: to client: {}", c.to_client);
    eprintln!("relay: idle for {} s; exiting", a.idle_exit);
    Ok(())
}

/// The generic commands, then one subcommand per paper of the registry.
fn command_line() -> clap::Command {
    registry::PAPERS.iter().fold(Cli::command(), |c, p| c.subcommand(p.command()))
}

fn main() -> ExitCode {
    let matches = command_line().get_matches();
    let paper = matches.subcommand().and_then(|(name, args)| registry::PAPERS.iter().find(|p| p.subcommand() == name).map(|p| (p, args)));
    let result = match paper {
        Some((p, args)) => p.run(args).map_err(Error::from),
        None => Cli::from_arg_matches(&matches).map_err(|e| e.exit()).and_then(generic),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cosim: {e}");
            ExitCode::FAILURE
        }
    }
}

fn generic(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Run(a) => run(a),
        Command::Bench(a) => bench(a),
        Command::Relay(a) => relay(a),
        Command::Fit(a) => fit::fit(a),
        Command::Sweep(a) => sweep::sweep(a),
    }
}
