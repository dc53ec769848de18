//! Parameter sweeps of any system: full-factorial grids and Monte Carlo
//! samples over distributions, each point evaluated by a system's
//! [`Evaluator`] (its experiments and their metrics), on local threads,
//! into one CSV table.
//!
//! - **Deterministic points.** Point i of a Monte Carlo design draws its
//!   values from its own ChaCha8 stream (the seed, stream i), so a point's
//!   values depend on the seed and i alone: not on the thread count, on
//!   which points run first, or on which machine runs them.
//! - **Bit-identical tables.** Each row is formatted from its point alone,
//!   and the table is sorted by point: whatever the thread count or the
//!   split into chunks (`points`), the rows are the same bytes.
//! - **Resuming.** With an output file, every finished row is appended to
//!   `<out>.partial` at once (and `<out>.sweep` says which sweep it
//!   belongs to); a sweep started again with the same arguments reads it
//!   back and runs only the points missing. When all are done the sorted
//!   table is written to `<out>` and the journal removed; the same sweep
//!   started again finds its finished table and runs nothing.
//! - **Tied to its FMUs.** `<out>.sweep` also records the sha256 of every
//!   FMU that computes the points ([`Evaluator::fmus`]); a resume after a
//!   rebuild is refused, since it would mix rows of two builds, unless the
//!   caller forces it ([`Options::force`]). [`Outcome`] says how many
//!   points were computed and how many were taken from the journal.

use crate::Error;
use crate::format::{column, sig};
use crate::progress::Progress;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::Distribution as _;
use std::io::Write;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// How a factor's values are chosen.
#[derive(Clone, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform on [low, high).
    Uniform { low: f64, high: f64 },
    /// Normal with this mean and standard deviation.
    Normal { mean: f64, sd: f64 },
    /// Log-normal: ln x is normal with mean ln(median) and deviation sigma.
    LogNormal { median: f64, sigma: f64 },
    /// These values: a grid's levels; in a Monte Carlo design one of them
    /// with equal probability.
    Levels(Vec<f64>),
}

impl Distribution {
    /// Parses `uniform:LOW..HIGH`, `normal:MEAN,SD`, `lognormal:MEDIAN,SIGMA`,
    /// `LOW..HIGH:N` (N equally spaced levels, ends included) or `A,B,C`
    /// (levels). Numbers go through `number` (units), SI otherwise.
    pub fn parse(text: &str, number: &dyn Fn(&str) -> Result<f64, Error>) -> Result<Distribution, Error> {
        let numbers = |s: &str, n: usize, what: &str| -> Result<Vec<f64>, Error> {
            let v: Vec<f64> = s.split(',').map(|x| number(x.trim())).collect::<Result<_, _>>()?;
            if v.len() != n {
                return Err(Error::Invalid(format!("`{text}`: expected {what}")));
            }
            Ok(v)
        };
        let range = |s: &str| -> Result<(f64, f64), Error> {
            let (a, b) = s.split_once("..").ok_or_else(|| Error::Invalid(format!("`{text}`: expected LOW..HIGH")))?;
            Ok((number(a.trim())?, number(b.trim())?))
        };
        let d = if let Some(r) = text.strip_prefix("uniform:") {
            let (low, high) = range(r)?;
            Distribution::Uniform { low, high }
        } else if let Some(r) = text.strip_prefix("normal:") {
            let v = numbers(r, 2, "normal:MEAN,SD")?;
            Distribution::Normal { mean: v[0], sd: v[1] }
        } else if let Some(r) = text.strip_prefix("lognormal:") {
            let v = numbers(r, 2, "lognormal:MEDIAN,SIGMA")?;
            Distribution::LogNormal { median: v[0], sigma: v[1] }
        } else if let Some((r, n)) = text.split_once("..").and_then(|(a, b)| b.rsplit_once(':').map(|(b, n)| ((a, b), n))) {
            let n: usize = n.trim().parse().map_err(|_| Error::Invalid(format!("`{text}`: the number of levels `{n}` is not a count")))?;
            let (low, high) = (number(r.0.trim())?, number(r.1.trim())?);
            if n < 2 {
                return Err(Error::Invalid(format!("`{text}`: at least 2 levels")));
            }
            Distribution::Levels((0..n).map(|k| low + (high - low) * k as f64 / (n - 1) as f64).collect())
        } else {
            Distribution::Levels(text.split(',').map(|x| number(x.trim())).collect::<Result<_, _>>()?)
        };
        d.check().map_err(|e| Error::Invalid(format!("`{text}`: {e}")))?;
        Ok(d)
    }

    fn check(&self) -> Result<(), Error> {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        match self {
            Distribution::Uniform { low, high } if finite(&[*low, *high]) && low < high => Ok(()),
            Distribution::Uniform { .. } => Err(Error::Invalid("a uniform distribution needs LOW < HIGH, both finite".into())),
            Distribution::Normal { mean, sd } if finite(&[*mean, *sd]) && *sd > 0.0 => Ok(()),
            Distribution::Normal { .. } => Err(Error::Invalid("a normal distribution needs a finite mean and SD > 0".into())),
            Distribution::LogNormal { median, sigma } if finite(&[*median, *sigma]) && *median > 0.0 && *sigma > 0.0 => Ok(()),
            Distribution::LogNormal { .. } => Err(Error::Invalid("a log-normal distribution needs MEDIAN > 0 and SIGMA > 0".into())),
            Distribution::Levels(v) if !v.is_empty() && finite(v) => Ok(()),
            Distribution::Levels(_) => Err(Error::Invalid("levels must be finite numbers, at least one".into())),
        }
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Distribution::Uniform { low, high } => rand_distr::Uniform::new(*low, *high).map_or(*low, |u| u.sample(rng)),
            Distribution::Normal { mean, sd } => rand_distr::Normal::new(*mean, *sd).map_or(*mean, |n| n.sample(rng)),
            Distribution::LogNormal { median, sigma } => rand_distr::LogNormal::new(median.ln(), *sigma).map_or(*median, |n| n.sample(rng)),
            Distribution::Levels(v) => {
                let k = rand_distr::Uniform::new(0, v.len()).map_or(0, |u| u.sample(rng));
                v[k]
            }
        }
    }

    /// How it reads in a report.
    pub fn describe(&self) -> String {
        match self {
            Distribution::Uniform { low, high } => format!("uniform {low}..{high}"),
            Distribution::Normal { mean, sd } => format!("normal mean {mean} sd {sd}"),
            Distribution::LogNormal { median, sigma } => format!("log-normal median {median} sigma {sigma}"),
            Distribution::Levels(v) => format!("levels {}", v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")),
        }
    }
}

/// One swept parameter: `instance.variable` (SI) and how it varies.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    pub path: String,
    pub distribution: Distribution,
}

/// Which points.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// Every combination of the factors' levels; the last factor varies
    /// fastest.
    Grid,
    /// `runs` points drawn from the factors' distributions.
    MonteCarlo { runs: usize, seed: u64 },
}

/// A design: factors and how they combine.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    pub factors: Vec<Factor>,
    pub kind: Kind,
}

impl Design {
    /// Checks the design: at least one factor, names unique, a grid of
    /// levels only, at least one point.
    pub fn new(factors: Vec<Factor>, kind: Kind) -> Result<Design, Error> {
        if factors.is_empty() {
            return Err(Error::Invalid("a sweep needs at least one parameter".into()));
        }
        for (i, f) in factors.iter().enumerate() {
            if factors[..i].iter().any(|g| g.path == f.path) {
                return Err(Error::Invalid(format!("the parameter `{}` is swept twice", f.path)));
            }
            f.distribution.check().map_err(|e| Error::Invalid(format!("{}: {e}", f.path)))?;
            if kind == Kind::Grid && !matches!(f.distribution, Distribution::Levels(_)) {
                return Err(Error::Invalid(format!(
                    "{}: a grid needs levels (A,B,C or LOW..HIGH:N), not a {}",
                    f.path,
                    f.distribution.describe()
                )));
            }
        }
        let d = Design { factors, kind };
        if d.is_empty() {
            return Err(Error::Invalid("the sweep has no point: --runs must be at least 1".into()));
        }
        Ok(d)
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        match &self.kind {
            Kind::Grid => self
                .factors
                .iter()
                .map(|f| match &f.distribution {
                    Distribution::Levels(v) => v.len(),
                    _ => 1,
                })
                .product(),
            Kind::MonteCarlo { runs, .. } => *runs,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of point `i` (SI, in the order of the factors).
    pub fn point(&self, i: usize) -> Vec<f64> {
        match &self.kind {
            Kind::Grid => {
                let mut rest = i;
                let mut v = vec![0.0; self.factors.len()];
                for (k, f) in self.factors.iter().enumerate().rev() {
                    if let Distribution::Levels(levels) = &f.distribution {
                        v[k] = levels[rest % levels.len()];
                        rest /= levels.len();
                    }
                }
                v
            }
            Kind::MonteCarlo { seed, .. } => {
                let mut rng = ChaCha8Rng::seed_from_u64(*seed);
                rng.set_stream(i as u64);
                self.factors.iter().map(|f| f.distribution.sample(&mut rng)).collect()
            }
        }
    }

    /// What the design is, in one line (for the resume check and reports).
    pub fn describe(&self) -> String {
        let kind = match &self.kind {
            Kind::Grid => format!("grid of {} points", self.len()),
            Kind::MonteCarlo { runs, seed } => format!("Monte Carlo, {runs} runs, seed {seed}"),
        };
        let factors: Vec<String> = self.factors.iter().map(|f| format!("{} {}", f.path, f.distribution.describe())).collect();
        format!("{kind}: {}", factors.join("; "))
    }
}

/// What a system computes at one point of a sweep: its experiments and
/// their metrics. Each system's experiments crate implements it; the
/// sweep knows nothing else of the system.
pub trait Evaluator: Sync {
    /// The metrics, as (name, unit) for the table's header.
    fn outputs(&self) -> Vec<(String, String)>;
    /// The metrics at a point: the swept parameters as (path, SI value).
    /// An error fails this point only (its row says why).
    fn evaluate(&self, parameters: &[(String, f64)]) -> Result<Vec<f64>, Error>;
    /// What is evaluated, in one line (system, parameter set, experiments),
    /// for the resume check.
    fn describe(&self) -> String;
    /// The FMUs that compute the points, as (file name, sha256 in hex),
    /// which a journal records (none by default).
    fn fmus(&self) -> Vec<(String, String)> {
        Vec::new()
    }
    /// The unit of a parameter that can be swept (SI), or an error naming
    /// it if the system has no such parameter.
    fn parameter_unit(&self, path: &str) -> Result<String, Error>;
    /// `value` in `unit` (a display unit of the parameter, or SI when
    /// empty) in SI. By default only SI is taken.
    fn to_si(&self, path: &str, value: f64, unit: &str) -> Result<f64, Error> {
        let si = self.parameter_unit(path)?;
        if unit.is_empty() || unit == si {
            Ok(value)
        } else {
            Err(Error::Invalid(format!("{path} is in {si}; `{unit}` is not a unit this system converts")))
        }
    }
}

/// The result of one point, as the table holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub point: usize,
    pub values: Vec<f64>,
    /// The metrics (NaN where the point failed).
    pub outputs: Vec<f64>,
    /// Why the point failed ("" if it did not).
    pub error: String,
}

/// How a sweep runs.
#[derive(Clone, Debug)]
pub struct Options {
    pub threads: usize,
    /// Which points (all by default).
    pub points: Option<Range<usize>>,
    /// The table; None: standard output, no journal.
    pub out: Option<PathBuf>,
    /// Show progress on stderr.
    pub progress: bool,
    /// Resume a journal even if the FMUs changed since it was written.
    pub force: bool,
}

/// What a sweep did.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The table.
    pub text: String,
    /// Points this run computed.
    pub computed: usize,
    /// Points read back from a journal or a finished table (0: a fresh run).
    pub from_journal: usize,
}

impl Outcome {
    /// "n points computed" and, after a resume, how many the journal gave.
    pub fn describe(&self) -> String {
        if self.from_journal == 0 {
            format!("{} points computed", self.computed)
        } else {
            format!("{} points computed, {} taken from the journal (resumed)", self.computed, self.from_journal)
        }
    }
}

/// The sidecar's record of the FMUs: one `name sha256` line each.
fn identity(evaluator: &dyn Evaluator) -> String {
    evaluator.fmus().iter().map(|(n, h)| format!("{n} {h}\n")).collect()
}

/// The sha256 of a file, in hex.
pub fn sha256_of(path: &Path) -> Result<String, Error> {
    use sha2::Digest;
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    Ok(sha2::Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect())
}

const FMUS: &str = "fmus:\n";

/// Which FMUs differ between two sidecar records, with the digests'
/// first 12 hex digits: "X.fmu a1b2… recorded, c3d4… now".
fn changed_fmus(was: &str, now: &str) -> String {
    let map = |t: &str| t.lines().filter_map(|l| l.split_once(' ')).map(|(n, h)| (n.to_owned(), h.to_owned())).collect::<Vec<_>>();
    let (was, now) = (map(was), map(now));
    let short = |h: Option<&String>| h.map_or("none".to_owned(), |h| format!("{}…", &h[..h.len().min(12)]));
    let mut names: Vec<&String> = was.iter().chain(&now).map(|(n, _)| n).collect();
    names.sort();
    names.dedup();
    let get = |list: &[(String, String)], n: &str| list.iter().find(|(m, _)| m == n).map(|(_, h)| h).cloned();
    let diffs: Vec<String> = names
        .into_iter()
        .filter(|n| get(&was, n) != get(&now, n))
        .map(|n| format!("{n} {} recorded, {} now", short(get(&was, n).as_ref()), short(get(&now, n).as_ref())))
        .collect();
    if diffs.is_empty() { "the journal records no FMUs".to_owned() } else { diffs.join("; ") }
}

/// The table's header.
pub fn header(design: &Design, evaluator: &dyn Evaluator) -> Result<Vec<String>, Error> {
    let mut h = vec![column("point", "")];
    for f in &design.factors {
        h.push(column(&f.path, &evaluator.parameter_unit(&f.path)?));
    }
    for (n, u) in evaluator.outputs() {
        h.push(column(&n, &u));
    }
    h.push(column("error", ""));
    Ok(h)
}

fn csv_line(cells: &[String]) -> Result<String, Error> {
    let mut w = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(Vec::new());
    let invalid = |e: &dyn std::fmt::Display| Error::Invalid(e.to_string());
    w.write_record(cells).map_err(|e| invalid(&e))?;
    String::from_utf8(w.into_inner().map_err(|e| invalid(&e))?).map_err(|e| invalid(&e))
}

/// The values of a point written so that they read back to the same bits
/// (Rust's shortest round-trip form); the metrics with 10 significant
/// digits, as every time series of the project.
fn row_line(point: usize, values: &[f64], result: &Result<Vec<f64>, Error>, outputs: usize) -> Result<String, Error> {
    let mut cells = vec![point.to_string()];
    cells.extend(values.iter().map(|v| format!("{v:?}")));
    match result {
        Ok(o) => {
            cells.extend(o.iter().map(|v| if v.is_finite() { sig(*v, 10) } else { String::new() }));
            cells.push(String::new());
        }
        Err(e) => {
            cells.extend(std::iter::repeat_n(String::new(), outputs));
            // One line per row: the message without line breaks.
            cells.push(e.to_string().replace(['\n', '\r'], " "));
        }
    }
    csv_line(&cells)
}

/// Reads a sweep table (or journal) back: rows with the header `header`.
/// Lines after the last complete one (a write cut short) are ignored.
pub fn read_rows(text: &str, header: &[String], factors: usize, source: &str) -> Result<Vec<Row>, Error> {
    let complete = match text.rfind('\n') {
        Some(k) => &text[..=k],
        None => "",
    };
    let mut r = csv::ReaderBuilder::new().has_headers(true).from_reader(complete.as_bytes());
    let h: Vec<String> = r.headers().map_err(|e| Error::Invalid(format!("{source}: {e}")))?.iter().map(str::to_owned).collect();
    if h != header {
        return Err(Error::Invalid(format!("{source}: its columns ({}) are not this sweep's ({})", h.join(","), header.join(","))));
    }
    let mut rows = Vec::new();
    for (k, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| Error::Invalid(format!("{source}: line {}: {e}", k + 2)))?;
        let num = |s: &str| -> Result<f64, Error> {
            if s.is_empty() {
                Ok(f64::NAN)
            } else {
                s.parse().map_err(|_| Error::Invalid(format!("{source}: line {}: `{s}` is not a number", k + 2)))
            }
        };
        let point: usize =
            rec[0].parse().map_err(|_| Error::Invalid(format!("{source}: line {}: `{}` is not a point index", k + 2, &rec[0])))?;
        let values = (1..=factors).map(|c| num(&rec[c])).collect::<Result<_, _>>()?;
        let outputs = (factors + 1..rec.len() - 1).map(|c| num(&rec[c])).collect::<Result<_, _>>()?;
        rows.push(Row { point, values, outputs, error: rec[rec.len() - 1].to_owned() });
    }
    Ok(rows)
}

/// Parses `I..J` (points I to J − 1).
pub fn parse_points(text: &str, total: usize) -> Result<Range<usize>, Error> {
    let (a, b) =
        text.split_once("..").ok_or_else(|| Error::Invalid(format!("--points `{text}`: expected FIRST..END (END not included)")))?;
    let a: usize = a.trim().parse().map_err(|_| Error::Invalid(format!("--points `{text}`: `{a}` is not a point index")))?;
    let b: usize = b.trim().parse().map_err(|_| Error::Invalid(format!("--points `{text}`: `{b}` is not a point index")))?;
    if a >= b || b > total {
        return Err(Error::Invalid(format!("--points `{text}`: need FIRST < END <= {total}, the number of points")));
    }
    Ok(a..b)
}

fn journal_paths(out: &Path) -> (PathBuf, PathBuf) {
    let mut p = out.as_os_str().to_owned();
    p.push(".partial");
    let mut s = out.as_os_str().to_owned();
    s.push(".sweep");
    (PathBuf::from(p), PathBuf::from(s))
}

/// The whole table: header and rows sorted by point.
pub fn table_text(header: &[String], lines: &mut [(usize, String)]) -> Result<String, Error> {
    lines.sort_by_key(|(p, _)| *p);
    let mut text = csv_line(header)?;
    for (_, l) in lines.iter() {
        text.push_str(l);
    }
    Ok(text)
}

/// Runs the points of `design` that `options.points` selects with
/// `evaluator` on `options.threads` threads, resuming from a journal of an
/// interrupted run, and writes the sorted table.
pub fn run(design: &Design, evaluator: &dyn Evaluator, options: &Options) -> Result<Outcome, Error> {
    let header = header(design, evaluator)?;
    let n_out = evaluator.outputs().len();
    let range = options.points.clone().unwrap_or(0..design.len());
    if range.end > design.len() || range.start >= range.end {
        return Err(Error::Invalid(format!(
            "points {}..{} are not within the {} points of the sweep",
            range.start,
            range.end,
            design.len()
        )));
    }
    let fingerprint =
        format!("{}\n{}\npoints {}..{}\n{}\n", evaluator.describe(), design.describe(), range.start, range.end, header.join(","));
    let fmus = identity(evaluator);
    let mut lines: Vec<(usize, String)> = Vec::new();
    let mut journal = None;
    if let Some(out) = &options.out {
        let (partial, sidecar) = journal_paths(out);
        let sidecar_text = std::fs::read_to_string(&sidecar).unwrap_or_default();
        let (was, was_fmus) = sidecar_text.split_once(FMUS).unwrap_or((sidecar_text.as_str(), ""));
        // A finished table of the same sweep is read back like a journal.
        let finished = !partial.exists() && out.exists() && was == fingerprint;
        if finished {
            std::fs::copy(out, &partial).map_err(|e| Error::io(&partial, e))?;
        }
        if partial.exists() {
            if was != fingerprint {
                return Err(Error::Invalid(format!(
                    "{} holds an interrupted sweep with other arguments ({}); remove it and {} to start afresh, or run the same sweep again to resume",
                    partial.display(),
                    sidecar.display(),
                    out.display()
                )));
            }
            if was_fmus != fmus && !options.force {
                if finished {
                    let _ = std::fs::remove_file(&partial);
                }
                return Err(Error::Invalid(format!(
                    "{} was written by other FMUs than these ({}): resuming would mix rows of two builds. Remove it to \
                     start afresh, or force the resume (cosim sweep --force)",
                    if finished { out.display() } else { partial.display() },
                    changed_fmus(was_fmus, &fmus)
                )));
            }
            let text = std::fs::read_to_string(&partial).map_err(|e| Error::io(&partial, e))?;
            let complete = text.rfind('\n').map_or(0, |k| k + 1);
            let mut seen = std::collections::BTreeSet::new();
            for line in text[..complete].lines().skip(1) {
                let point: Option<usize> = line.split(',').next().and_then(|p| p.parse().ok());
                match point {
                    Some(p) if range.contains(&p) && seen.insert(p) => lines.push((p, format!("{line}\n"))),
                    _ => {}
                }
            }
            // Check what was read (and drop a line cut short).
            read_rows(&text[..complete], &header, design.factors.len(), &partial.display().to_string())?;
            let f = std::fs::OpenOptions::new().write(true).open(&partial).map_err(|e| Error::io(&partial, e))?;
            f.set_len(complete as u64).map_err(|e| Error::io(&partial, e))?;
            if options.progress {
                let what = if finished { "finished" } else { "interrupted" };
                eprintln!(
                    "  resuming: {} of {} points already done in the {what} {}",
                    lines.len(),
                    range.len(),
                    if finished { out.display() } else { partial.display() }
                );
            }
        } else {
            if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
            }
            std::fs::write(&sidecar, format!("{fingerprint}{FMUS}{fmus}")).map_err(|e| Error::io(&sidecar, e))?;
            std::fs::write(&partial, csv_line(&header)?).map_err(|e| Error::io(&partial, e))?;
        }
        let file = std::fs::OpenOptions::new().append(true).open(&partial).map_err(|e| Error::io(&partial, e))?;
        journal = Some((file, partial, sidecar));
    }
    let done: std::collections::BTreeSet<usize> = lines.iter().map(|(p, _)| *p).collect();
    let from_journal = done.len();
    let pending: Vec<usize> = range.clone().filter(|p| !done.contains(p)).collect();
    let bar = options.progress.then(|| Progress::throttled(pending.len(), "points", 10.0));
    // Each finished point goes to the journal at once, so an interrupted
    // sweep loses only the points still running.
    let journal = std::sync::Mutex::new(journal);
    let written = std::sync::Mutex::new(Ok(()));
    let evaluate = |&p: &usize| -> Result<String, Error> {
        let values = design.point(p);
        let assigned: Vec<(String, f64)> = design.factors.iter().map(|f| f.path.clone()).zip(values.iter().copied()).collect();
        row_line(p, &values, &evaluator.evaluate(&assigned), n_out)
    };
    let record = |count: usize, p: &usize, line: &Result<String, Error>| {
        if let (Ok(line), Some((f, path, _))) = (line, journal.lock().unwrap_or_else(|e| e.into_inner()).as_mut()) {
            if let Err(e) = f.write_all(line.as_bytes()).and_then(|_| f.flush()) {
                *written.lock().unwrap_or_else(|e| e.into_inner()) = Err(Error::io(path, e));
            }
        }
        if let Some(b) = &bar {
            b.finished(count, &format!("point {p}"));
        }
    };
    let results = crate::parallel::map(&pending, options.threads, &evaluate, &record);
    if let Some(b) = &bar {
        b.finish();
    }
    written.into_inner().unwrap_or_else(|e| e.into_inner())?;
    for (p, line) in pending.iter().zip(results) {
        lines.push((*p, line?));
    }
    let journal = journal.into_inner().unwrap_or_else(|e| e.into_inner());
    let text = table_text(&header, &mut lines)?;
    if let (Some(out), Some((_, partial, _))) = (&options.out, journal) {
        std::fs::write(out, &text).map_err(|e| Error::io(out, e))?;
        // The sidecar stays: the same sweep run again reads the table back.
        let _ = std::fs::remove_file(partial);
    }
    Ok(Outcome { text, computed: pending.len(), from_journal })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A system that is a formula: y = a + 10 b, and an error for a < 0.
    struct Formula;
    impl Evaluator for Formula {
        fn outputs(&self) -> Vec<(String, String)> {
            vec![("y".into(), "m".into())]
        }
        fn evaluate(&self, p: &[(String, f64)]) -> Result<Vec<f64>, Error> {
            if p[0].1 < 0.0 {
                return Err(Error::Invalid("a, b: negative".into()));
            }
            Ok(vec![p[0].1 + 10.0 * p[1].1])
        }
        fn describe(&self) -> String {
            "formula".into()
        }
        fn parameter_unit(&self, path: &str) -> Result<String, Error> {
            if path.starts_with("x.") { Ok("m".into()) } else { Err(Error::Invalid(format!("no parameter {path}"))) }
        }
    }

    /// The formula computed by "FMUs" of a given build.
    struct Built(&'static str);
    impl Evaluator for Built {
        fn outputs(&self) -> Vec<(String, String)> {
            Formula.outputs()
        }
        fn evaluate(&self, p: &[(String, f64)]) -> Result<Vec<f64>, Error> {
            Formula.evaluate(p)
        }
        fn describe(&self) -> String {
            Formula.describe()
        }
        fn parameter_unit(&self, path: &str) -> Result<String, Error> {
            Formula.parameter_unit(path)
        }
        fn fmus(&self) -> Vec<(String, String)> {
            vec![("Plant.fmu".into(), self.0.into())]
        }
    }

    fn si(s: &str) -> Result<f64, Error> {
        s.parse().map_err(|_| Error::Invalid(format!("`{s}` is not a number")))
    }

    fn mc(runs: usize, seed: u64) -> Design {
        Design::new(
            vec![
                Factor { path: "x.a".into(), distribution: Distribution::parse("normal:1,2", &si).unwrap() },
                Factor { path: "x.b".into(), distribution: Distribution::parse("uniform:0..1", &si).unwrap() },
            ],
            Kind::MonteCarlo { runs, seed },
        )
        .unwrap()
    }

    #[test]
    fn grids_enumerate_every_combination() {
        let d = Design::new(
            vec![
                Factor { path: "x.a".into(), distribution: Distribution::parse("1,2", &si).unwrap() },
                Factor { path: "x.b".into(), distribution: Distribution::parse("0..1:3", &si).unwrap() },
            ],
            Kind::Grid,
        )
        .unwrap();
        assert_eq!(d.len(), 6);
        let all: Vec<Vec<f64>> = (0..6).map(|i| d.point(i)).collect();
        assert_eq!(all[0], vec![1.0, 0.0]);
        assert_eq!(all[1], vec![1.0, 0.5]);
        assert_eq!(all[5], vec![2.0, 1.0]);
    }

    #[test]
    fn monte_carlo_points_depend_on_seed_and_index_only() {
        let d = mc(1000, 7);
        assert_eq!(d.point(500), mc(10_000, 7).point(500));
        assert_ne!(d.point(500), mc(1000, 8).point(500));
        // Moments of the normal and the uniform factor.
        let pts: Vec<Vec<f64>> = (0..1000).map(|i| d.point(i)).collect();
        let mean = |k: usize| pts.iter().map(|p| p[k]).sum::<f64>() / 1000.0;
        assert!((mean(0) - 1.0).abs() < 0.2, "{}", mean(0));
        assert!((mean(1) - 0.5).abs() < 0.03, "{}", mean(1));
        assert!(pts.iter().all(|p| (0.0..1.0).contains(&p[1])));
    }

    #[test]
    fn bad_designs_are_refused() {
        assert!(Distribution::parse("uniform:2..1", &si).unwrap_err().to_string().contains("LOW < HIGH"));
        assert!(Distribution::parse("normal:1", &si).unwrap_err().to_string().contains("normal:MEAN,SD"));
        assert!(Distribution::parse("lognormal:-1,0.1", &si).unwrap_err().to_string().contains("MEDIAN > 0"));
        assert!(Distribution::parse("1,x", &si).unwrap_err().to_string().contains("`x` is not a number"));
        let f = Factor { path: "x.a".into(), distribution: Distribution::Uniform { low: 0.0, high: 1.0 } };
        assert!(Design::new(vec![f.clone()], Kind::Grid).unwrap_err().to_string().contains("a grid needs levels"));
        assert!(Design::new(vec![f.clone(), f], Kind::MonteCarlo { runs: 3, seed: 1 }).unwrap_err().to_string().contains("swept twice"));
        assert_eq!(parse_points("5..3", 10).unwrap_err().to_string(), "--points `5..3`: need FIRST < END <= 10, the number of points");
        assert_eq!(parse_points("2..4", 10).unwrap(), 2..4);
    }

    #[test]
    fn tables_are_the_same_bytes_on_any_thread_count_and_resume_finishes_a_journal() {
        let d = mc(40, 3);
        let o = |threads, out: Option<PathBuf>| Options { threads, points: None, out, progress: false, force: false };
        let one = run(&d, &Formula, &o(1, None)).unwrap().text;
        let four = run(&d, &Formula, &o(4, None)).unwrap().text;
        assert_eq!(one, four);
        // Chunks put together give the same table.
        let h = header(&d, &Formula).unwrap();
        let mut lines = Vec::new();
        for r in [0..13, 13..40] {
            let t = run(&d, &Formula, &Options { points: Some(r), ..o(2, None) }).unwrap().text;
            lines.extend(t.lines().skip(1).map(|l| (l.split(',').next().unwrap().parse::<usize>().unwrap(), format!("{l}\n"))));
        }
        assert_eq!(table_text(&h, &mut lines).unwrap(), one);
        // The rows read back; the failed points say why.
        let rows = read_rows(&one, &h, 2, "t").unwrap();
        assert_eq!(rows.len(), 40);
        for r in &rows {
            assert_eq!(r.values, d.point(r.point), "values round-trip exactly");
            if r.values[0] < 0.0 {
                assert_eq!(r.error, "a, b: negative");
                assert!(r.outputs[0].is_nan());
            } else {
                assert!((r.outputs[0] - (r.values[0] + 10.0 * r.values[1])).abs() < 1e-8);
            }
        }
        // An interrupted run: a journal with 10 rows and half a line.
        let dir = std::env::temp_dir().join(format!("cosim-sweep-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("t.csv");
        let (partial, sidecar) = journal_paths(&out);
        let fresh = run(&d, &Formula, &o(2, Some(out.clone()))).unwrap();
        assert_eq!((fresh.computed, fresh.from_journal), (40, 0));
        assert_eq!(fresh.describe(), "40 points computed");
        assert_eq!(std::fs::read_to_string(&out).unwrap(), one);
        assert!(!partial.exists() && sidecar.exists());
        // Run again: the finished table is read back, nothing recomputed.
        let again = run(&d, &Formula, &o(2, Some(out.clone()))).unwrap();
        assert_eq!((again.text.as_str(), again.computed, again.from_journal), (one.as_str(), 0, 40));
        assert!(again.describe().contains("resumed"));
        // Make the journal of a run cut short, then resume.
        let fingerprint = format!("formula\n{}\npoints 0..40\n{}\n", d.describe(), h.join(","));
        std::fs::write(&sidecar, &fingerprint).unwrap();
        let mut journal: String = one.lines().take(11).map(|l| format!("{l}\n")).collect();
        journal.push_str("17,0.5");
        std::fs::write(&partial, journal).unwrap();
        std::fs::remove_file(&out).unwrap();
        let resumed = run(&d, &Formula, &o(2, Some(out.clone()))).unwrap();
        assert_eq!((resumed.text.as_str(), resumed.computed, resumed.from_journal), (one.as_str(), 30, 10));
        assert_eq!(std::fs::read_to_string(&out).unwrap(), one);
        // A journal of another sweep is not mixed in.
        std::fs::write(&sidecar, "other").unwrap();
        std::fs::write(&partial, "x\n").unwrap();
        assert!(run(&d, &Formula, &o(2, Some(out.clone()))).unwrap_err().to_string().contains("interrupted sweep with other arguments"));
        // A journal is tied to its FMUs: after a rebuild the resume is
        // refused unless forced, the finished table too.
        std::fs::remove_file(&partial).unwrap();
        std::fs::remove_file(&sidecar).unwrap();
        std::fs::remove_file(&out).unwrap();
        run(&d, &Built("aaaa"), &o(2, Some(out.clone()))).unwrap();
        assert!(std::fs::read_to_string(&sidecar).unwrap().ends_with("fmus:\nPlant.fmu aaaa\n"));
        let e = run(&d, &Built("bbbb"), &o(2, Some(out.clone()))).unwrap_err().to_string();
        assert!(e.contains("other FMUs than these (Plant.fmu aaaa… recorded, bbbb… now)"), "{e}");
        assert!(!partial.exists(), "a refused resume leaves no journal behind");
        let forced = run(&d, &Built("bbbb"), &Options { force: true, ..o(2, Some(out.clone())) }).unwrap();
        assert_eq!((forced.computed, forced.from_journal), (0, 40));
        assert_eq!(run(&d, &Built("aaaa"), &o(2, Some(out.clone()))).unwrap().from_journal, 40);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
