//! The whole Meller suite (3 controllers x (step + 8 sines), 1020 s
//! simulated, about a million closed-loop steps) through the Rust master on
//! two threads, and one 40 s closed-loop run on one thread (real-time
//! factor = 40 s / its time). Needs dist/ (build-scripts/build-fmus.sh).
//! Run: cargo bench -p cosim --bench suite

use cosim::experiments::{self, Controller, Setup, Test};
use criterion::{Criterion, criterion_group, criterion_main};
use std::path::Path;

fn bench(c: &mut Criterion) {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist");
    let setup = Setup::load(&dist, "M-CAL").expect("packaged FMUs in dist/");
    let mut tests = vec![Test::Step];
    tests.extend(experiments::paper_frequencies().into_iter().map(Test::Sine));
    let mut g = c.benchmark_group("meller");
    g.sample_size(10);
    g.bench_function("suite: 27 runs, 1020 s simulated, 2 threads", |b| {
        b.iter(|| experiments::suite(&setup, &Controller::ALL, &tests, 2, &|_, _| {}).unwrap())
    });
    g.bench_function("one closed loop: PI-P+FF, 1 Hz sine, 40 s simulated, 1 thread", |b| {
        b.iter(|| experiments::run(&setup, Controller::PiPFf, Test::Sine(1.0)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
