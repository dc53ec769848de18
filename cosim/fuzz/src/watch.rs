//! What the fuzzers check around every call: that it returns within the
//! time limit (a watchdog thread ends the process with the replay command
//! if a call does not return at all), that its status is one of FMI 2.0's
//! five, and what was found.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The case a call belongs to, for the replay command.
#[derive(Clone, Debug)]
pub struct CaseId {
    pub fmu: String,
    pub mode: &'static str,
    pub seed: u64,
    pub case: u64,
}

impl CaseId {
    /// The command that replays this case alone with a trace of its calls,
    /// runnable as printed from the folder the fuzzer was started in (the
    /// program as it was invoked, e.g. `target/release/fmu-fuzz`).
    pub fn replay(&self) -> String {
        let program = std::env::args().next().unwrap_or_else(|| "target/release/fmu-fuzz".into());
        format!("{program} --fmu {} --mode {} --seed {} --case {}", self.fmu, self.mode, self.seed, self.case)
    }
}

/// One defect: which case, which call, what was wrong.
#[derive(Clone, Debug)]
pub struct Finding {
    pub case: Arc<CaseId>,
    pub kind: &'static str,
    pub detail: String,
}

struct Running {
    case: Arc<CaseId>,
    call: &'static str,
    since: Instant,
}

static RUNNING: Mutex<Option<Running>> = Mutex::new(None);

/// Starts the watchdog: a call that has not returned after `hang` ends the
/// process (exit code 3) with the case's replay command.
pub fn start_watchdog(hang: Duration) {
    std::thread::spawn(move || {
        loop {
            std::thread::sleep(Duration::from_millis(50));
            let guard = RUNNING.lock().unwrap_or_else(|p| p.into_inner());
            if let Some(r) = guard.as_ref() {
                if r.since.elapsed() > hang {
                    eprintln!(
                        "fmu-fuzz: HANG: {} has not returned after {:.1} s; replay with: {}",
                        r.call,
                        r.since.elapsed().as_secs_f64(),
                        r.case.replay()
                    );
                    std::process::exit(3);
                }
            }
        }
    });
}

/// Counts and findings of a run, with the per-call checks.
pub struct Watch {
    pub case: Arc<CaseId>,
    pub limit: Duration,
    pub trace: bool,
    pub calls: u64,
    pub statuses: [u64; 5],
    pub slowest: (Duration, &'static str),
    pub findings: Vec<Finding>,
    pub counters: BTreeMap<&'static str, u64>,
}

impl Watch {
    pub fn new(limit: Duration, trace: bool) -> Watch {
        Watch {
            case: Arc::new(CaseId { fmu: String::new(), mode: "", seed: 0, case: 0 }),
            limit,
            trace,
            calls: 0,
            statuses: [0; 5],
            slowest: (Duration::ZERO, ""),
            findings: Vec::new(),
            counters: BTreeMap::new(),
        }
    }

    pub fn count(&mut self, what: &'static str) {
        *self.counters.entry(what).or_default() += 1;
    }

    pub fn find(&mut self, kind: &'static str, detail: String) {
        if self.trace {
            eprintln!("  FINDING {kind}: {detail}");
        }
        self.findings.push(Finding { case: self.case.clone(), kind, detail });
    }

    /// Runs one FMI call that returns a status, timed and checked.
    pub fn call(&mut self, name: &'static str, args: impl FnOnce() -> String, f: impl FnOnce() -> u32) -> u32 {
        self.timed(name, args, f, |s| *s)
    }

    /// Runs one FMI call whose result holds a status (`status_of`).
    pub fn timed<T>(
        &mut self,
        name: &'static str,
        args: impl FnOnce() -> String,
        f: impl FnOnce() -> T,
        status_of: impl Fn(&T) -> u32,
    ) -> T {
        let shown = if self.trace { args() } else { String::new() };
        *RUNNING.lock().unwrap_or_else(|p| p.into_inner()) = Some(Running { case: self.case.clone(), call: name, since: Instant::now() });
        let start = Instant::now();
        let out = f();
        let took = start.elapsed();
        *RUNNING.lock().unwrap_or_else(|p| p.into_inner()) = None;
        let status = status_of(&out);
        self.calls += 1;
        if self.trace {
            eprintln!("  {name}({shown}) -> {status} [{:.1} us]", took.as_secs_f64() * 1e6);
        }
        if took > self.slowest.0 {
            self.slowest = (took, name);
        }
        if took > self.limit {
            self.find("slow call", format!("{name} took {:.3} s (limit {:.3} s)", took.as_secs_f64(), self.limit.as_secs_f64()));
        }
        match usize::try_from(status).ok().filter(|s| *s < 5) {
            Some(s) => {
                self.statuses[s] += 1;
                if s == 4 {
                    self.find("fmi2Fatal", format!("{name} returned fmi2Fatal"));
                }
            }
            None => self.find("status", format!("{name} returned {status}, not an fmi2Status")),
        }
        out
    }
}
