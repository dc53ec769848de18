//! A Meller sweep's throughput against what the same co-simulations cost
//! with no master at all. The sweep: `--points N` (200 by default) Monte
//! Carlo points of β_e and m_load, each running the three controllers on
//! the Eq. 9 step (20 s) and the 1 Hz sine (40 s), as `cosim sweep
//! --system meller2018` does. Printed, from one run, in alternation:
//! - points/s on one thread and on two (and their ratio);
//! - the bare bound: the same six co-simulations per point stepped by
//!   `cosim::bare::Bare` (signals tabulated before, nothing logged, no
//!   metrics), i.e. the FMUs' calls alone, as points/s.
//!
//! Needs dist/ (build-scripts/build-fmus.sh). Run:
//! cargo bench -p meller2018 --bench sweep [-- --points N]
#![forbid(unsafe_code)]

use cosim::bare::Bare;
use cosim::sweep::{Design, Distribution, Factor, Kind, Options};
use meller2018::suite;
use meller2018::sweep::MellerSweep;
use std::path::Path;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let points: usize =
        args.iter().position(|a| a == "--points").and_then(|i| args.get(i + 1)).map_or(200, |n| n.parse().expect("--points N"));
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../dist");
    let setup = meller2018::setup(&dist, "M-CAL").unwrap_or_else(|e| panic!("{e} (build-scripts/build-fmus.sh first)"));
    let controllers: Vec<String> = setup.spec.variants.iter().map(|v| v.key.clone()).collect();
    let sweep = MellerSweep::new(&setup, controllers.clone(), Vec::new()).expect("the sweep");
    let design = Design::new(
        vec![
            Factor { path: "plant.beta_e".into(), distribution: Distribution::Uniform { low: 1.0e9, high: 1.6e9 } },
            Factor { path: "plant.m_load".into(), distribution: Distribution::Uniform { low: 0.0, high: 9.07 } },
        ],
        Kind::MonteCarlo { runs: points, seed: 1 },
    )
    .expect("the design");
    let swept = |threads: usize| {
        let options = Options { threads, points: None, out: None, progress: false, force: false };
        let start = Instant::now();
        let table = cosim::sweep::run(&design, &sweep, &options).expect("the sweep").text;
        (points as f64 / start.elapsed().as_secs_f64(), table)
    };
    let bare = || {
        let mut seconds = 0.0;
        for i in 0..points {
            let parameters: Vec<(String, f64)> = design.factors.iter().map(|f| f.path.clone()).zip(design.point(i)).collect();
            let settings = sweep.settings(&parameters);
            for c in &controllers {
                for test in sweep.tests() {
                    let (run, _, _) = suite::prepare(&setup, c, test, &settings, None, 1).expect("the run");
                    let (sys, stop) = run.build().expect("the system");
                    let prepared = Bare::new(sys, 0.0, stop, setup.step_size);
                    let start = Instant::now();
                    std::hint::black_box(prepared.run().expect("the bare run"));
                    seconds += start.elapsed().as_secs_f64();
                }
            }
        }
        points as f64 / seconds
    };
    let (one, table_one) = swept(1);
    let bound = bare();
    let (two, table_two) = swept(2);
    assert_eq!(table_one, table_two, "the table depends on the thread count");
    println!("Meller sweep, {points} points x 3 controllers x (20 s step + 40 s sine), 1 ms steps");
    println!("  1 thread:   {one:.2} points/s");
    println!("  2 threads:  {two:.2} points/s ({:.2}x one thread)", two / one);
    println!("  bare bound: {bound:.2} points/s (the FMUs' calls alone, one thread); the sweep reaches {:.0} % of it", 100.0 * one / bound);
}
