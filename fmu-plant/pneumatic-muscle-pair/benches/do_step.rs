//! Cost of the plant's 1 ms doStep through the C ABI, at the accuracy of
//! the tests (default rtol), for both parameter sets and both valve modes.
//! Each iteration sets the input (the valve voltage crosses the useful band
//! and saturates now and then, so the pair keeps moving), steps 1 ms and
//! reads phi and p1.
//! Run: bash build-scripts/bench.sh
#![forbid(unsafe_code)]

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_host::ffi::{Api, Instance, release_library};
use pneumatic_muscle_pair::parameter_sets::{P_CAL, P_NOM};
use pneumatic_muscle_pair::variables::*;
use std::hint::black_box;
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let api = Arc::new(Api::load(&release_library("pneumatic_muscle_pair")).unwrap());
    let guid = fmi2_slave::guid::guid(&pneumatic_muscle_pair::INFO);
    for (label, set, valve, friction) in [
        ("P-CAL", &P_CAL, VALVE_MPYE, false),
        ("P-CAL, hysteresis on", &P_CAL, VALVE_MPYE, true),
        ("P-NOM", &P_NOM, VALVE_MPYE, false),
        ("P-CAL, regulators", &P_CAL, VALVE_REGULATORS, false),
    ] {
        let mut fmu = Instance::new(Arc::clone(&api), "bench", &guid, "", false).unwrap();
        for (name, value) in set.values() {
            let v = pneumatic_muscle_pair::INFO.variable(name).unwrap();
            if v.kind == fmi2_slave::variables::Kind::Real {
                fmu.set_real(&[v.vr], &[value]).unwrap();
            }
        }
        fmu.set_integer(&[VALVE], &[valve]).unwrap();
        fmu.set_boolean(&[HYSTERESIS], &[friction]).unwrap();
        fmu.setup_experiment(0.0, None).unwrap();
        fmu.enter_initialization_mode().unwrap();
        fmu.exit_initialization_mode().unwrap();
        let mut k = 0u64;
        let mut out = [0.0; 2];
        c.bench_function(&format!("plant {label}: set input + doStep 1 ms + get 2"), |b| {
            b.iter(|| {
                let t = k as f64 * 1e-3;
                // Periodic every 10 s.
                let phase = (k % 10_000) as f64 * 1e-3;
                let wave = (2.0 * std::f64::consts::PI * 0.5 * phase).sin();
                if valve == VALVE_MPYE {
                    let u = 5.0 + 0.15 * wave + if k % 2000 < 30 { -3.0 } else { 0.0 };
                    fmu.set_real(&[U], &[u]).unwrap();
                } else {
                    fmu.set_real(&[P1_CMD, P2_CMD], &[2.5e5 + 1.5e5 * wave, 2.5e5 - 1.5e5 * wave]).unwrap();
                }
                fmu.do_step(black_box(t), 1e-3).unwrap();
                fmu.get_real(&[PHI, P1], &mut out).unwrap();
                k += 1;
                black_box(out[0])
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
