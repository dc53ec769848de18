//! The plant's outputs bit for bit as recorded before the plants moved onto
//! the layer's continuous-plant adapter (fmi2-plant): each solver on both
//! parameter sets, driven through the C-ABI functions with the same valve
//! command. The fingerprint covers every Real output after every step.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{Slave, output_fingerprint};
use hydraulic_muscle_arm::Plant;
use hydraulic_muscle_arm::variables::*;

#[test]
fn every_output_is_the_recorded_bits() {
    let recorded: [(i32, &str, u64); 8] = [
        (SOLVER_DOPRI5, "M-CAL", 15331072319319511710),
        (SOLVER_RODAS4, "M-CAL", 3069088726426050155),
        (SOLVER_RK4_FIXED, "M-CAL", 16460385536196201766),
        (SOLVER_RODAS4_FIXED, "M-CAL", 7062833954452412862),
        (SOLVER_DOPRI5, "M-STIFF", 7972047429344658527),
        (SOLVER_RODAS4, "M-STIFF", 182256588377077063),
        (SOLVER_RK4_FIXED, "M-STIFF", 10542728287120397131),
        (SOLVER_RODAS4_FIXED, "M-STIFF", 27108710773691794),
    ];
    let mut got = Vec::new();
    for (solver, set, _) in recorded {
        let s = Slave::<Plant>::new();
        s.apply(if set == "M-CAL" { &hydraulic_muscle_arm::parameter_sets::M_CAL } else { &hydraulic_muscle_arm::parameter_sets::M_STIFF });
        assert_eq!(s.set_integer(&[SOLVER], &[solver]), 0);
        assert_eq!(s.set_real(&[H_FIXED], &[1e-4]), 0);
        s.init();
        let (hash, _) = output_fingerprint(&s, 1500, 1e-3, &|k, t, s| {
            let u = 0.5 * (2.0 * std::f64::consts::PI * t).sin() + if k % 700 < 50 { 3.0 } else { 0.0 };
            assert_eq!(s.set_real(&[U_V], &[u]), 0);
        });
        got.push(hash);
    }
    let want: Vec<u64> = recorded.iter().map(|r| r.2).collect();
    assert_eq!(got, want, "the outputs moved (solver, set): {:?}", recorded.iter().map(|r| (r.0, r.1)).collect::<Vec<_>>());
}
