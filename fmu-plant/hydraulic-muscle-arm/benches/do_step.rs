//! Cost of the plant's 1 ms doStep through the C ABI, at the accuracy of
//! the tests (default rtol), for both parameter sets and the fixed-step
//! modes, and M-CAL with the muscles' friction on. Each iteration sets u_v (a 1 Hz sine with pulses, so the valve
//! keeps moving), steps 1 ms and reads theta and p_m.
//! Run: bash build-scripts/bench.sh
#![forbid(unsafe_code)]

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_host::ffi::{Api, Instance, release_library};
use hydraulic_muscle_arm::variables::*;
use std::hint::black_box;
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let api = Arc::new(Api::load(&release_library("hydraulic_muscle_arm")).unwrap());
    let guid = fmi2_slave::guid::guid(&hydraulic_muscle_arm::INFO);
    let cases: [(&str, bool, i32, f64, bool); 5] = [
        ("M-CAL, Dormand-Prince adaptive", false, SOLVER_DOPRI5, 0.0, false),
        ("M-CAL, hysteresis on, Dormand-Prince adaptive", false, SOLVER_DOPRI5, 0.0, true),
        ("M-STIFF, RODAS adaptive", true, SOLVER_RODAS4, 0.0, false),
        ("M-CAL, RK4 fixed 0.25 ms", false, SOLVER_RK4_FIXED, 2.5e-4, false),
        ("M-STIFF, RODAS fixed 0.1 ms", true, SOLVER_RODAS4_FIXED, 1e-4, false),
    ];
    for (label, stiff, solver, h_fixed, friction) in cases {
        let mut fmu = Instance::new(Arc::clone(&api), "bench", &guid, "", false).unwrap();
        if stiff {
            for (name, value) in hydraulic_muscle_arm::parameter_sets::M_STIFF.values() {
                let v = hydraulic_muscle_arm::INFO.variable(name).unwrap();
                if v.kind == fmi2_slave::variables::Kind::Real {
                    fmu.set_real(&[v.vr], &[value]).unwrap();
                }
            }
        }
        if h_fixed > 0.0 {
            fmu.set_real(&[H_FIXED], &[h_fixed]).unwrap();
        }
        fmu.set_integer(&[SOLVER], &[solver]).unwrap();
        fmu.set_boolean(&[HYSTERESIS], &[friction]).unwrap();
        fmu.setup_experiment(0.0, None).unwrap();
        fmu.enter_initialization_mode().unwrap();
        fmu.exit_initialization_mode().unwrap();
        let mut k = 0u64;
        let mut out = [0.0; 2];
        c.bench_function(&format!("plant {label}: set u_v + doStep 1 ms + get 2"), |b| {
            b.iter(|| {
                let t = k as f64 * 1e-3;
                // Periodic every 10 s so that the arm stays in its range.
                let phase = (k % 10_000) as f64 * 1e-3;
                let u = 0.4 * (2.0 * std::f64::consts::PI * phase).sin() + if k % 2000 < 30 { 2.0 } else { 0.0 };
                fmu.set_real(&[U_V], &[u]).unwrap();
                fmu.do_step(black_box(t), 1e-3).unwrap();
                fmu.get_real(&[THETA, P_M], &mut out).unwrap();
                k += 1;
                black_box(out[0])
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
