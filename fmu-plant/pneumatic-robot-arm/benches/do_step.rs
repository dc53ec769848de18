//! Cost of the plant's 1 ms doStep through the C ABI at the default
//! tolerance (the accuracy of the oracle test). Each iteration sets the four
//! valve commands (slow sines and short pulses, so that valves, pressures
//! and joints keep moving), steps 1 ms and reads q1, q2 and the pressures.
//! Run: bash build-scripts/bench.sh
#![forbid(unsafe_code)]

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_host::ffi::{Api, Instance, release_library};
use pneumatic_robot_arm::variables::*;
use std::hint::black_box;
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let api = Arc::new(Api::load(&release_library("pneumatic_robot_arm")).unwrap());
    let guid = fmi2_slave::guid::guid(&pneumatic_robot_arm::INFO);
    for (clamped, friction) in [(false, false), (false, true), (true, false)] {
        let mut fmu = Instance::new(Arc::clone(&api), "bench", &guid, "", false).unwrap();
        fmu.set_boolean(&[CLAMP], &[clamped]).unwrap();
        fmu.set_boolean(&[HYSTERESIS], &[friction]).unwrap();
        fmu.setup_experiment(0.0, None).unwrap();
        fmu.enter_initialization_mode().unwrap();
        fmu.exit_initialization_mode().unwrap();
        let mut k = 0u64;
        let mut out = [0.0; 6];
        let outputs = [Q[0], Q[1], P[0], P[1], P[2], P[3]];
        let label = match (clamped, friction) {
            (true, _) => "joints clamped",
            (false, true) => "free, hysteresis on",
            (false, false) => "free",
        };
        c.bench_function(&format!("plant ({label}): set u1..u4 + doStep 1 ms + get 6"), |b| {
            b.iter(|| {
                let t = k as f64 * 1e-3;
                // Periodic every 10 s, so that the arm stays in its range.
                let phase = 2.0 * std::f64::consts::PI * (k % 10_000) as f64 * 1e-3;
                let pulse = if k % 2000 < 40 { 0.5 } else { 0.0 };
                let u = [0.3 * phase.sin() + pulse, -0.3 * phase.sin(), 0.4 * (0.5 * phase).cos(), -0.4 * (0.5 * phase).cos() + pulse];
                fmu.set_real(&U, &u).unwrap();
                fmu.do_step(black_box(t), 1e-3).unwrap();
                fmu.get_real(&outputs, &mut out).unwrap();
                k += 1;
                black_box(out[0])
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
