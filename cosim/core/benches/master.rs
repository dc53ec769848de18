//! What the master costs per closed-loop step, against the raw sum of its
//! FMUs' calls, for each system's default .ssp in dist/ (build first:
//! build-scripts/bench.sh does). One logged output, the plant's true
//! angle. Per system and repetition, in alternation so that the machine's
//! load falls on both alike:
//! - master: `System::run` with the output logged, and the trace written
//!   as CSV (`Trace::to_csv`), as `cosim run --log` does;
//! - bare: the same instances stepped by [`cosim::bare::Bare`], the FMUs'
//!   own calls only.
//!
//! Prints the medians per step and their ratio. Options (after `--`):
//! `--system NAME` (one of the table below), `--only master|bare` and
//! `--repeats N`; build-scripts/bench-master.sh runs it under callgrind
//! with them, for instruction counts that no load changes.
#![forbid(unsafe_code)]

use cosim::System;
use cosim::bare::Bare;
use cosim::ssp::Ssp;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

/// (system, .ssp in dist/, the output logged).
const SYSTEMS: [(&str, &str, &str); 3] = [
    ("meller2018", "MuscleArmClosedLoop.ssp", "plant.theta"),
    ("takosoglu2020", "PneumaticMusclePair.ssp", "plant.phi"),
    ("hildebrandt2005", "PneumaticRobotArm.ssp", "plant.q1"),
];

/// The system of the .ssp, instantiated and wired, `log` logged.
fn wired(ssp: &Ssp, log: &str) -> System {
    let mut sys = ssp.system().expect("the system");
    sys.log(log, log).expect("the logged output");
    sys
}

/// One master run of a wired system, as `cosim run SSP --log OUTPUT` does
/// it; returns the CSV's length so that nothing is elided. Not inlined, so
/// that callgrind can collect this function alone.
#[inline(never)]
fn measured_master(sys: System, stop: f64, h: f64) -> usize {
    let trace = sys.run(0.0, stop, h).expect("the run");
    trace.to_csv().len()
}

/// The same co-simulation stepped bare (signals tabulated before).
#[inline(never)]
fn measured_bare(bare: Bare) -> usize {
    bare.run().expect("the bare run").len()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let option = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let only = option("--only");
    let repeats: usize = option("--repeats").map_or(7, |r| r.parse().expect("--repeats N"));
    let wanted = option("--system");
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist");
    println!("master cost per 1 ms closed-loop step, medians of {repeats} runs in alternation (bare = the FMUs' calls alone)");
    println!("{:<16} {:>6} {:>12} {:>12} {:>8}", "system", "steps", "bare [ns]", "master [ns]", "ratio");
    for (system, file, log) in SYSTEMS {
        if wanted.as_deref().is_some_and(|w| w != system) {
            continue;
        }
        let ssp = Ssp::load(&dist.join(file)).unwrap_or_else(|e| panic!("{e} (build-scripts/build-fmus.sh first)"));
        let (stop, h) = (ssp.stop_time().unwrap_or(10.0), 1e-3);
        let steps = (stop / h).round();
        let (mut master, mut bare) = (Vec::new(), Vec::new());
        for _ in 0..repeats {
            if only.as_deref() != Some("bare") {
                let sys = wired(&ssp, log);
                let start = Instant::now();
                black_box(measured_master(sys, stop, h));
                master.push(start.elapsed().as_secs_f64() / steps * 1e9);
            }
            if only.as_deref() != Some("master") {
                let prepared = Bare::new(wired(&ssp, log), 0.0, stop, h);
                let start = Instant::now();
                black_box(measured_bare(prepared));
                bare.push(start.elapsed().as_secs_f64() / steps * 1e9);
            }
        }
        let show = |v: &Vec<f64>| if v.is_empty() { f64::NAN } else { median(v.clone()) };
        if only.is_some() {
            // For build-scripts/bench-master.sh, which divides callgrind's
            // instruction counts by it.
            println!("steps {steps}");
        }
        let (b, m) = (show(&bare), show(&master));
        println!("{system:<16} {steps:>6} {b:>12.1} {m:>12.1} {:>8.3}", m / b);
    }
}
