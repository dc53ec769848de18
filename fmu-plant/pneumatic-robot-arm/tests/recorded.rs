//! The plant's outputs bit for bit as recorded before the plants moved onto
//! the layer's continuous-plant adapter (fmi2-plant): free and clamped
//! joints, valve commands and external torques, driven through the C-ABI
//! functions. The fingerprint covers every Real output after every step.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{Slave, output_fingerprint};
use pneumatic_robot_arm::Plant;
use pneumatic_robot_arm::variables::*;

#[test]
fn every_output_is_the_recorded_bits() {
    let recorded: [(bool, u64); 2] = [(false, 5655476116553613564), (true, 3524822610270639860)];
    let mut got = Vec::new();
    for (clamped, _) in recorded {
        let s = Slave::<Plant>::new();
        assert_eq!(s.set_boolean(&[CLAMP], &[clamped]), 0);
        s.init();
        let (hash, _) = output_fingerprint(&s, 1000, 1e-3, &|k, t, s| {
            let w = 2.0 * std::f64::consts::PI * t;
            let u = [0.8 * w.sin(), -0.8 * w.sin(), 0.5 * (1.5 * w).cos(), -0.5 * (1.5 * w).cos()];
            assert_eq!(s.set_real(&U, &u), 0);
            let tau = if k % 400 < 100 { [3.0, -2.0] } else { [0.0, 0.0] };
            assert_eq!(s.set_real(&TAU_EXT, &tau), 0);
        });
        got.push(hash);
    }
    let want: Vec<u64> = recorded.iter().map(|r| r.1).collect();
    assert_eq!(got, want, "the outputs moved (clamped): {:?}", recorded.iter().map(|r| r.0).collect::<Vec<_>>());
}
