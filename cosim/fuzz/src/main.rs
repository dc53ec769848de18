//! fmu-fuzz: seeded fuzzers for FMI 2.0 co-simulation FMUs, generic over
//! any .fmu (by default every one in dist/). Three modes:
//! - `sequence`: random call sequences checked against the standard's
//!   state table, with wrong arguments and FMU-state round trips;
//! - `states`: mutated, resealed serialized states restored and stepped;
//! - `parameters`: random parameter sets, initialization, 1000 steps.
//!
//! Every case has its own seed, derived from the run's seed, so a finding
//! is replayed with the one command printed beside it. A call that does
//! not return within `--hang` seconds ends the process with that command.

#![forbid(unsafe_code)]

mod error;
mod parameters;
mod sequence;
mod states;
mod subject;
mod table;
mod values;
mod watch;

use clap::{Parser, ValueEnum};
use error::Error;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use subject::Subject;
use watch::{CaseId, Finding, Watch};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Mode {
    Sequence,
    States,
    Parameters,
    All,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::Sequence => "sequence",
            Mode::States => "states",
            Mode::Parameters => "parameters",
            Mode::All => "all",
        }
    }
}

#[derive(Parser, Debug)]
#[command(name = "fmu-fuzz", about = "Fuzz FMI 2.0 co-simulation FMUs through their C API")]
struct Args {
    /// FMUs to fuzz (default: every .fmu in --dist).
    #[arg(long = "fmu")]
    fmus: Vec<PathBuf>,
    /// Folder of FMUs when no --fmu is given.
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    #[arg(long, value_enum, default_value = "all")]
    mode: Mode,
    /// Seed of the run (default: from the clock, printed).
    #[arg(long)]
    seed: Option<u64>,
    /// Time for the whole run, shared evenly by FMU and mode.
    #[arg(long, default_value_t = 60.0)]
    seconds: f64,
    /// Cases per FMU and mode instead of a time budget.
    #[arg(long)]
    cases: Option<u64>,
    /// Replay this one case (needs --seed, one --fmu and a --mode), tracing every call.
    #[arg(long)]
    case: Option<u64>,
    /// A call taking longer than this is a finding.
    #[arg(long, default_value_t = 1.0)]
    call_limit: f64,
    /// A call not returning after this long ends the run.
    #[arg(long, default_value_t = 20.0)]
    hang: f64,
    /// Steps after initialization in the parameter fuzzer.
    #[arg(long, default_value_t = 1000)]
    steps: usize,
    /// Most actions in one sequence.
    #[arg(long, default_value_t = 200)]
    max_calls: usize,
    /// Print every call.
    #[arg(long)]
    trace: bool,
    /// Replay every case listed in this file (the regression corpus: one
    /// `ModelIdentifier mode seed case` a line, `#` starts a comment), each
    /// on `<dist>/<ModelIdentifier>.fmu`, instead of drawing new cases.
    #[arg(long)]
    replay: Option<PathBuf>,
}

/// One line of the regression corpus.
struct Listed {
    fmu: PathBuf,
    mode: Mode,
    seed: u64,
    case: u64,
}

/// Reads the regression corpus; a malformed line is an error naming it.
fn corpus(file: &std::path::Path, dist: &std::path::Path) -> Result<Vec<Listed>, Error> {
    let text = std::fs::read_to_string(file).map_err(|e| Error::io(file, e))?;
    let mut listed = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let bad = || Error::Invalid(format!("{}:{}: `{line}`: want `ModelIdentifier mode seed case`", file.display(), k + 1));
        let f: Vec<&str> = line.split_whitespace().collect();
        let [model, mode, seed, case] = f[..] else { return Err(bad()) };
        let mode = Mode::from_str(mode, true).map_err(|_| bad())?;
        if mode == Mode::All {
            return Err(bad());
        }
        listed.push(Listed {
            fmu: dist.join(format!("{model}.fmu")),
            mode,
            seed: seed.parse().map_err(|_| bad())?,
            case: case.parse().map_err(|_| bad())?,
        });
    }
    Ok(listed)
}

/// splitmix64: a case's seed from the run's seed, the FMU, the mode and
/// the case number (independent streams, reproducible one by one).
fn case_seed(seed: u64, fmu: &str, mode: Mode, case: u64) -> u64 {
    let name = fmu.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3));
    let mut z = seed ^ name ^ (mode as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ case.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn fmus(args: &Args) -> Result<Vec<PathBuf>, Error> {
    if !args.fmus.is_empty() {
        return Ok(args.fmus.clone());
    }
    let mut found: Vec<PathBuf> = std::fs::read_dir(&args.dist)
        .map_err(|e| {
            Error::Invalid(format!("{}: {e} (build the FMUs with build-scripts/build-fmus.sh, or pass --fmu)", args.dist.display()))
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    found.sort();
    if found.is_empty() {
        return Err(Error::Invalid(format!("no .fmu in {}", args.dist.display())));
    }
    Ok(found)
}

fn main() {
    let args = Args::parse();
    if let Err(e) = run(&args) {
        eprintln!("fmu-fuzz: {e}");
        std::process::exit(2);
    }
}

/// Replays the regression corpus: every case listed, without a trace.
fn replay(args: &Args, file: &std::path::Path) -> Result<(), Error> {
    let listed = corpus(file, &args.dist)?;
    println!("fmu-fuzz: replaying the {} cases of {}", listed.len(), file.display());
    watch::start_watchdog(Duration::from_secs_f64(args.hang));
    let table = table::Table::standard();
    let mut findings = Vec::new();
    for l in &listed {
        let subject = Subject::load(&l.fmu)?;
        let mut w = Watch::new(Duration::from_secs_f64(args.call_limit), args.trace);
        if l.mode == Mode::States {
            w.limit += subject.designed_wait;
        }
        let bases = bases(&subject, l.mode, l.seed)?;
        run_case(&subject, &table, &mut w, args, l.mode, l.seed, l.case, &bases, None);
        findings.append(&mut w.findings);
    }
    println!("fmu-fuzz: {} regression cases replayed, {} findings", listed.len(), findings.len());
    report(&findings)
}

/// The serialized states a `states` case mutates, drawn once per FMU and seed.
fn bases(subject: &Subject, mode: Mode, seed: u64) -> Result<Vec<Vec<u8>>, Error> {
    let mut base_rng = fastrand::Rng::with_seed(case_seed(seed, &subject.name, mode, u64::MAX));
    if mode == Mode::States { states::bases(subject, &mut base_rng) } else { Ok(Vec::new()) }
}

/// One case of `mode`, from its own seed.
#[allow(clippy::too_many_arguments)]
fn run_case(
    subject: &Subject,
    table: &table::Table,
    w: &mut Watch,
    args: &Args,
    mode: Mode,
    seed: u64,
    case: u64,
    bases: &[Vec<u8>],
    deadline: Option<Instant>,
) {
    let cs = case_seed(seed, &subject.name, mode, case);
    w.case = Arc::new(CaseId { fmu: subject.path.display().to_string(), mode: mode.name(), seed, case });
    if w.trace {
        eprintln!("case {case} (seed {cs}):");
    }
    let mut rng = fastrand::Rng::with_seed(cs);
    match mode {
        Mode::Sequence => sequence::run(subject, table, w, &mut rng, args.max_calls),
        Mode::States => states::run(subject, w, &mut rng, bases),
        Mode::Parameters => parameters::run(subject, w, &mut rng, args.steps, deadline),
        Mode::All => unreachable!("expanded by the caller"),
    }
}

/// Prints the first finding of each kind and message with its replay
/// command; an error if there was any.
fn report(findings: &[Finding]) -> Result<(), Error> {
    if findings.is_empty() {
        return Ok(());
    }
    let mut seen = std::collections::BTreeSet::new();
    for f in findings {
        if seen.insert((f.kind, f.detail.clone())) && seen.len() <= 40 {
            println!("FINDING [{}] {}\n    replay: {}", f.kind, f.detail, f.case.replay());
        }
    }
    Err(Error::Invalid(format!("{} findings ({} distinct)", findings.len(), seen.len())))
}

fn run(args: &Args) -> Result<(), Error> {
    if !(args.call_limit > 0.0 && args.hang > args.call_limit && args.seconds > 0.0) {
        return Err(Error::Invalid("--call-limit and --seconds must be positive and --hang larger than --call-limit".into()));
    }
    if let Some(file) = &args.replay {
        return replay(args, file);
    }
    let modes: Vec<Mode> = if args.mode == Mode::All { vec![Mode::Sequence, Mode::States, Mode::Parameters] } else { vec![args.mode] };
    let paths = fmus(args)?;
    if args.case.is_some() && (args.seed.is_none() || paths.len() != 1 || modes.len() != 1) {
        return Err(Error::Invalid("--case replays one case: give --seed, one --fmu and one --mode".into()));
    }
    let seed =
        args.seed.unwrap_or_else(|| std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(1, |d| d.as_nanos() as u64));
    println!(
        "fmu-fuzz: seed {seed}, {} FMU(s), modes {:?}, {}",
        paths.len(),
        modes.iter().map(|m| m.name()).collect::<Vec<_>>(),
        match args.cases {
            Some(n) => format!("{n} cases each"),
            None => format!("{:.0} s in all", args.seconds),
        }
    );
    watch::start_watchdog(Duration::from_secs_f64(args.hang));
    let table = table::Table::standard();
    let budget = Duration::from_secs_f64(args.seconds / (paths.len() * modes.len()) as f64);
    let mut findings: Vec<Finding> = Vec::new();
    let (mut total_cases, mut total_calls) = (0u64, 0u64);
    for path in &paths {
        let subject = Subject::load(path)?;
        for &mode in &modes {
            let mut w = Watch::new(Duration::from_secs_f64(args.call_limit), args.trace || args.case.is_some());
            if mode == Mode::States {
                // A mutated proxy state may hold a longer (valid) bench timeout.
                w.limit += subject.designed_wait;
            }
            let bases = bases(&subject, mode, seed)?;
            let start = Instant::now();
            let cases: Box<dyn Iterator<Item = u64>> = match (args.case, args.cases) {
                (Some(k), _) => Box::new(std::iter::once(k)),
                (None, Some(n)) => Box::new(0..n),
                (None, None) => Box::new(0..),
            };
            let mut done = 0u64;
            let deadline = (args.case.is_none() && args.cases.is_none()).then(|| start + budget);
            for case in cases {
                if args.case.is_none() && args.cases.is_none() && start.elapsed() >= budget {
                    break;
                }
                run_case(&subject, &table, &mut w, args, mode, seed, case, &bases, deadline);
                done += 1;
            }
            let took = start.elapsed().as_secs_f64();
            println!(
                "{:<28} {:<10} {:>7} cases {:>10} calls in {:>5.1} s | OK {} Warning {} Discard {} Error {} Fatal {} | slowest {:.1} ms ({}) | findings {}",
                subject.name,
                mode.name(),
                done,
                w.calls,
                took,
                w.statuses[0],
                w.statuses[1],
                w.statuses[2],
                w.statuses[3],
                w.statuses[4],
                w.slowest.0.as_secs_f64() * 1e3,
                w.slowest.1,
                w.findings.len()
            );
            for (what, n) in &w.counters {
                println!("    {what}: {n}");
            }
            total_cases += done;
            total_calls += w.calls;
            findings.append(&mut w.findings);
        }
    }
    println!("fmu-fuzz: {total_cases} cases, {total_calls} calls, {} findings (seed {seed})", findings.len());
    report(&findings)
}
