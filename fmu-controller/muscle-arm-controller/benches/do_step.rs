//! Cost of the controller's 1 ms doStep through the C ABI: the built shared
//! library is loaded with libloading and called like a master would.
//! Run: bash build-scripts/bench.sh
#![forbid(unsafe_code)]

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_host::ffi::{Api, Instance, release_library};
use muscle_arm_controller::variables::*;
use std::hint::black_box;
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let api = Arc::new(Api::load(&release_library("muscle_arm_controller")).unwrap());
    let guid = fmi2_slave::guid::guid(&muscle_arm_controller::INFO);
    for mode in [1, 3] {
        let mut fmu = Instance::new(Arc::clone(&api), "bench", &guid, "", false).unwrap();
        fmu.set_integer(&[MODE], &[mode]).unwrap();
        fmu.setup_experiment(0.0, None).unwrap();
        fmu.enter_initialization_mode().unwrap();
        fmu.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        c.bench_function(&format!("controller mode {mode}: doStep 1 ms"), |b| {
            b.iter(|| {
                let st = fmu.do_step(black_box(t), black_box(1e-3)).is_ok();
                t += 1e-3;
                st
            })
        });
        let inputs = [THETA_REF, THETA_REF_DER, THETA, P_M];
        let outputs = [U_V, U_FF, P_REF];
        let mut vals = [-0.17, 0.3, -0.171, 2.1e5];
        let mut out = [0.0; 3];
        let mut k = 0u32;
        c.bench_function(&format!("controller mode {mode}: set 4 inputs + doStep + get 3 outputs"), |b| {
            b.iter(|| {
                // A measurement that moves but stays inside its declared range
                // however many iterations criterion runs.
                k = (k + 1) % 1000;
                vals[0] = -0.17 + 1e-7 * k as f64;
                fmu.set_real(&inputs, &vals).unwrap();
                let st = fmu.do_step(black_box(t), black_box(1e-3)).is_ok();
                fmu.get_real(&outputs, &mut out).unwrap();
                t += 1e-3;
                black_box(out[0]);
                st
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
