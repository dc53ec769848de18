//! `cosim sweep`: a grid or a Monte Carlo design over any parameters of a
//! declared system, evaluated by that system's experiments (each paper's
//! evaluator, found through the registry).

use crate::error::Error;
use cosim::sweep::{self, Design, Distribution, Evaluator, Factor, Kind};
use cosim::system::number_with_unit as value_with_unit;
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct SweepArgs {
    /// The system whose experiments measure each point (meller2018, takosoglu2020, hildebrandt2005)
    #[arg(long, value_parser = crate::registry::PAPERS.iter().map(|p| p.key()).collect::<Vec<_>>())]
    system: String,
    /// NAME.VAR=SPEC (repeat): uniform:LOW..HIGH, normal:MEAN,SD, lognormal:MEDIAN,SIGMA (sigma of ln x), or for a grid
    /// LOW..HIGH:N or A,B,C; numbers in SI or a display unit of the parameter (plant.p_s=uniform:6.5bar..8.5bar)
    #[arg(long = "param", required = true)]
    params: Vec<String>,
    /// Monte Carlo points (exclusive with --grid)
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    runs: Option<u64>,
    /// Seed of the Monte Carlo draws: point i's values depend on the seed and i only
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Full-factorial grid of the parameters' levels
    #[arg(long)]
    grid: bool,
    /// FIRST..END: only these points (END not included), e.g. a chunk for a distributed run
    #[arg(long)]
    points: Option<String>,
    /// Worker threads (default: every core); the table is the same bytes for any number
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// The table (CSV); a run interrupted before it is written resumes from FILE.partial when started again.
    /// Default: standard output (no resume)
    #[arg(long)]
    out: Option<PathBuf>,
    /// No progress on stderr
    #[arg(long)]
    quiet: bool,
    /// Resume a journal even though the FMUs changed since it was written (its rows then mix two builds)
    #[arg(long)]
    force: bool,
    /// Folder with the packaged FMUs and parameter files
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// The plant's parameter set (default: the declaration's first, e.g. M-CAL, P-CAL, H-SPEC)
    #[arg(long)]
    set: Option<String>,
    /// The declaration's variants (controllers) each point runs, comma-separated (default: all; meller2018: pi,
    /// piff, pipff)
    #[arg(long, alias = "controllers", value_delimiter = ',')]
    variants: Vec<String>,
    /// The experiments each variant runs, comma-separated (default: all the declaration's; meller2018: step and
    /// sine1, the suite's Eq. 9 step and 1 Hz sine)
    #[arg(long, value_delimiter = ',')]
    experiments: Vec<String>,
    /// Print the number of points of the design and exit (for a distributed run that splits it)
    #[arg(long)]
    count: bool,
}

fn design(a: &SweepArgs, ev: &dyn Evaluator) -> Result<Design, Error> {
    let mut factors = Vec::new();
    for p in &a.params {
        let (path, spec) = p.split_once('=').ok_or_else(|| Error::Invalid(format!("--param {p}: expected NAME.VAR=SPEC")))?;
        let path = path.trim();
        ev.parameter_unit(path).map_err(|e| Error::from(e).within(format!("--param {p}")))?;
        let number = |s: &str| -> Result<f64, cosim::Error> {
            let (v, unit) = value_with_unit(s)?;
            ev.to_si(path, v, &unit)
        };
        let distribution = Distribution::parse(spec.trim(), &number).map_err(|e| Error::from(e).within(format!("--param {p}")))?;
        factors.push(Factor { path: path.to_owned(), distribution });
    }
    let kind = match (a.grid, a.runs) {
        (true, None) => Kind::Grid,
        (false, Some(runs)) => Kind::MonteCarlo { runs: runs as usize, seed: a.seed },
        (true, Some(_)) => {
            return Err(Error::Invalid("--grid and --runs exclude each other: a grid has as many points as its levels combine".into()));
        }
        (false, None) => return Err(Error::Invalid("say which points: --runs N (Monte Carlo) or --grid (levels)".into())),
    };
    Ok(Design::new(factors, kind)?)
}

pub fn sweep(a: SweepArgs) -> Result<(), Error> {
    if let Some(out) = &a.out {
        if out.is_dir() {
            return Err(Error::Invalid(format!("--out {}: is a folder; give a file such as {}/sweep.csv", out.display(), out.display())));
        }
    }
    let paper = crate::registry::by_key(&a.system).ok_or_else(|| Error::Invalid(format!("--system {}: no such system", a.system)))?;
    let setup = paper.setup(&a.dist, a.set.as_deref())?;
    let ev = paper.evaluator(&setup, &a.variants, &a.experiments)?;
    run(&a, ev.as_ref())
}

fn run(a: &SweepArgs, ev: &dyn Evaluator) -> Result<(), Error> {
    let d = design(a, ev)?;
    if a.count {
        println!("{}", d.len());
        return Ok(());
    }
    let points = a.points.as_deref().map(|p| sweep::parse_points(p, d.len())).transpose()?;
    let threads = a.threads.map_or_else(meller2018::cli::all_cores, usize::from);
    let n = points.as_ref().map_or(d.len(), |r| r.len());
    if !a.quiet {
        eprintln!("sweep: {}; {n} of them on {threads} threads", d.describe());
    }
    let started = std::time::Instant::now();
    let outcome = sweep::run(&d, ev, &sweep::Options { threads, points, out: a.out.clone(), progress: !a.quiet, force: a.force })?;
    let text = &outcome.text;
    if !a.quiet {
        eprintln!("sweep: {} in {:.1} s", outcome.describe(), started.elapsed().as_secs_f64());
    }
    match &a.out {
        Some(p) => {
            if !a.quiet {
                eprintln!("sweep: wrote {}", p.display());
            }
        }
        None => print!("{text}"),
    }
    Ok(())
}
