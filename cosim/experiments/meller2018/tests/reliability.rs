//! Reliability under real use, through the Rust master and the packaged
//! FMUs in dist/: many instances on several threads give the same results
//! as one; an hour of simulated time at 1 kHz runs without drift, memory
//! growth or error.
#![forbid(unsafe_code)]

use cosim::{Setup, metrics};
use meller2018::suite::{self, Test};
use std::path::Path;
use std::sync::{Barrier, Mutex};

/// The memory measurement must not overlap the 16-thread test.
static SERIAL: Mutex<()> = Mutex::new(());

fn setup() -> Setup {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../dist");
    assert!(dist.join("HydraulicMuscleArm.fmu").exists(), "run build-scripts/build-fmus.sh first");
    meller2018::setup(&dist, "M-CAL").unwrap()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn sixteen_closed_loops_at_once_on_threads_equal_one() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let s = setup();
    let cases = [("pi", Test::Step), ("piff", Test::Sine(1.0)), ("pipff", Test::Sine(0.25))];
    let solo: Vec<Vec<u64>> =
        cases.iter().map(|&(c, t)| bits(suite::run_for(&s, c, t, &[], Some(6.0), 1).unwrap().trace.column("theta"))).collect();
    // 16 controller and 16 plant instances alive at the same time: each
    // thread creates its pair, waits for all others, then runs.
    let barrier = Barrier::new(16);
    let results: Vec<(usize, Vec<u64>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..16)
            .map(|i| {
                let (s, barrier) = (&s, &barrier);
                scope.spawn(move || {
                    let (c, t) = cases[i % cases.len()];
                    barrier.wait();
                    (i % cases.len(), bits(suite::run_for(s, c, t, &[], Some(6.0), 1).unwrap().trace.column("theta")))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, trace) in results {
        assert!(trace == solo[k], "case {k} differs from its single run");
    }
}

fn rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .unwrap()
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap()
}

#[test]
fn one_hour_at_1khz_without_drift_or_growth() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let s = setup();
    let test = Test::Sine(0.25);
    // Warm-up run so that allocator pools and caches are in place.
    suite::run_for(&s, "pipff", test, &[], Some(360.0), 1000).unwrap();
    let before = rss_kib();
    let short = suite::run_for(&s, "pipff", test, &[], Some(360.0), 1).unwrap();
    let after_short = rss_kib();
    let long = suite::run_for(&s, "pipff", test, &[], Some(3600.0), 1000).unwrap();
    let after_long = rss_kib();
    // The log of the long run holds 3601 samples; 3.6 million steps must not
    // leave more memory behind than the short run's full log did.
    assert!(after_long <= after_short.max(before) + 2048, "RSS {before} -> {after_short} -> {after_long} KiB");
    assert_eq!(*long.trace.time.last().unwrap(), 3600.0);
    // No drift: the last 16 s of the hour are the periodic steady state of
    // the last 16 s of the first six minutes, to the tolerance of the plant.
    let n = short.trace.time.len();
    let (t, r, y) =
        (&short.trace.time[n - 16001..], &short.trace.column("theta_ref")[n - 16001..], &short.trace.column("theta")[n - 16001..]);
    let p_short = metrics::frequency_point(t, r, y, 0.25, 360.0, 16.0);
    let m = long.trace.time.len();
    let (tl, rl, yl) = (&long.trace.time[m - 17..], &long.trace.column("theta_ref")[m - 17..], &long.trace.column("theta")[m - 17..]);
    // The long run is logged every second: compare the samples themselves.
    for ((a, b), c) in tl.iter().zip(yl).zip(rl) {
        let k = short.trace.time.iter().position(|x| (x - (a - 3240.0)).abs() < 1e-9).unwrap();
        assert!((b - short.trace.column("theta")[k]).abs() < 1e-6, "theta drifted at t = {a}");
        assert!((c - short.trace.column("theta_ref")[k]).abs() < 1e-12);
    }
    assert!(p_short.magnitude_db.abs() < 1.0);
}
