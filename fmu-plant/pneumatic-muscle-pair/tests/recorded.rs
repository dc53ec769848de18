//! The plant's outputs bit for bit as recorded before the plants moved onto
//! the layer's continuous-plant adapter (fmi2-plant): both parameter sets
//! with the 5/3 valve and with the two regulators, driven through the C-ABI
//! functions. The fingerprint covers every Real output after every step.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{Slave, output_fingerprint};
use pneumatic_muscle_pair::Plant;
use pneumatic_muscle_pair::parameter_sets::{P_CAL, P_NOM};
use pneumatic_muscle_pair::variables::*;

#[test]
fn every_output_is_the_recorded_bits() {
    let recorded: [(&str, i32, u64); 4] = [
        ("P-NOM", VALVE_MPYE, 14358055032433810060),
        ("P-CAL", VALVE_MPYE, 7689579034738483009),
        ("P-NOM", VALVE_REGULATORS, 8883121815893674876),
        ("P-CAL", VALVE_REGULATORS, 548787438617510696),
    ];
    let mut got = Vec::new();
    for (set, valve, _) in recorded {
        let s = Slave::<Plant>::new();
        s.apply(if set == "P-NOM" { &P_NOM } else { &P_CAL });
        assert_eq!(s.set_integer(&[VALVE], &[valve]), 0);
        s.init();
        let (hash, _) = output_fingerprint(&s, 1500, 1e-3, &|k, t, s| {
            let u = 5.0 + 0.3 * (2.0 * std::f64::consts::PI * t).sin() + if k % 600 < 60 { 0.4 } else { 0.0 };
            let p = 3.5e5 + 1e5 * (2.0 * std::f64::consts::PI * 0.7 * t).sin();
            assert_eq!(s.set_real(&[U, P1_CMD, P2_CMD], &[u, p, 7e5 - p]), 0);
        });
        got.push(hash);
    }
    let want: Vec<u64> = recorded.iter().map(|r| r.2).collect();
    assert_eq!(got, want, "the outputs moved (set, valve): {:?}", recorded.iter().map(|r| (r.0, r.1)).collect::<Vec<_>>());
}
