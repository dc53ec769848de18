//! Cost of the plant's 1 ms doStep through the C ABI, at the accuracy of
//! the tests (default rtol), for both parameter sets and the fixed-step
//! modes. Each iteration sets u_v (a 1 Hz sine with pulses, so the valve
//! keeps moving), steps 1 ms and reads theta and p_m.
//! Run: bash build-scripts/bench.sh

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_slave::abi::testing::{Loaded, release_library};
use hydraulic_muscle_arm::Plant;
use hydraulic_muscle_arm::variables::*;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let path = release_library(env!("CARGO_MANIFEST_DIR"), "hydraulic_muscle_arm");
    let cases: [(&str, bool, i32, f64); 4] = [
        ("M-CAL, Dormand-Prince adaptive", false, SOLVER_DOPRI5, 0.0),
        ("M-STIFF, RODAS adaptive", true, SOLVER_RODAS4, 0.0),
        ("M-CAL, RK4 fixed 0.25 ms", false, SOLVER_RK4_FIXED, 2.5e-4),
        ("M-STIFF, RODAS fixed 0.1 ms", true, SOLVER_RODAS4_FIXED, 1e-4),
    ];
    for (label, stiff, solver, h_fixed) in cases {
        let fmu = Loaded::new::<Plant>(&path);
        if stiff {
            assert_eq!(fmu.set_real(&[BETA_E, B_V, Q_SAT, TAU_C], &[1e9, 0.5, 15.1 / 6e4, 0.0]), 0);
        }
        if h_fixed > 0.0 {
            assert_eq!(fmu.set_real(&[H_FIXED], &[h_fixed]), 0);
        }
        assert_eq!(fmu.set_integer(&[SOLVER], &[solver]), 0);
        fmu.init();
        let mut k = 0u64;
        let mut out = [0.0; 2];
        c.bench_function(&format!("plant {label}: set u_v + doStep 1 ms + get 2"), |b| {
            b.iter(|| {
                let t = k as f64 * 1e-3;
                // Periodic every 10 s so that the arm stays in its range.
                let phase = (k % 10_000) as f64 * 1e-3;
                let u = 0.4 * (2.0 * std::f64::consts::PI * phase).sin() + if k % 2000 < 30 { 2.0 } else { 0.0 };
                fmu.set_real(&[U_V], &[u]);
                let st = fmu.do_step(black_box(t), 1e-3);
                fmu.get_real(&[THETA, P_M], &mut out);
                k += 1;
                assert_eq!(st, 0);
                black_box(out[0])
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
