use super::*;
use fmi2_slave::variables::check_declaration;
use fmi2_slave::{Experiment, Model, Restored, StateReader, StateWriter};

const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };
const BAR: f64 = 1e5;

/// The value reference of a physical parameter (numbered by its table).
fn vr(name: &str) -> u32 {
    crate::INFO.variable(name).map(|v| v.vr).unwrap()
}

fn values() -> Values {
    Values::at_start(&VARIABLES)
}

fn started(v: &mut Values) -> Plant {
    let mut p = Plant::default();
    p.validate(v).unwrap();
    p.initialize(v, &EXP).unwrap();
    p
}

fn apply(v: &mut Values, set: &fmi2_slave::ParameterSet) {
    for (name, value) in set.values() {
        v.set_number(INFO.variable(name).unwrap(), value);
    }
}

#[test]
fn declaration_follows_the_rules_and_the_defaults_are_p_cal() {
    check_declaration(&VARIABLES, UNITS).unwrap();
    assert_eq!(parameters(&values()), PairParameters::P_CAL);
    let mut v = values();
    apply(&mut v, &crate::parameter_sets::P_NOM);
    assert_eq!(parameters(&v), PairParameters::P_NOM);
    apply(&mut v, &crate::parameter_sets::P_CAL);
    assert_eq!(parameters(&v), PairParameters::P_CAL);
}

#[test]
fn it_starts_at_rest_and_stays_there() {
    for set in [crate::parameter_sets::P_NOM, crate::parameter_sets::P_CAL] {
        let mut v = values();
        apply(&mut v, &set);
        let mut p = started(&mut v);
        assert_eq!(v.real(PHI), 0.0);
        assert!((v.real(P1) / BAR - 3.563).abs() < 1e-3, "{}", v.real(P1));
        assert_eq!(v.real(P1), v.real(P2));
        let y0 = p.y;
        let mut t = 0.0;
        for _ in 0..1000 {
            p.do_step(&mut v, t, 1e-3).unwrap();
            t += 1e-3;
        }
        assert!((p.y[pair::PHI] - y0[pair::PHI]).abs() < 1e-12);
        assert!((p.y[pair::P1] - y0[pair::P1]).abs() < 1e-6, "{} {}", set.name, p.y[pair::P1] - y0[pair::P1]);
    }
}

#[test]
fn below_five_volt_muscle_1_fills_and_phi_grows() {
    let mut v = values();
    let mut p = started(&mut v);
    v.set_real(U, 4.9);
    let mut t = 0.0;
    for _ in 0..500 {
        p.do_step(&mut v, t, 1e-3).unwrap();
        t += 1e-3;
    }
    assert!(v.real(P1) > v.real(P2) && v.real(PHI) > 0.01 && v.real(PHI_M) > 0.0 && v.real(S) < 0.0);
    assert!(v.real(MDOT1) > 0.0 && v.real(MDOT2) < 0.0);
}

#[test]
fn regulators_follow_their_commands() {
    let mut v = values();
    v.set_integer(VALVE, VALVE_REGULATORS);
    let mut p = started(&mut v);
    assert_eq!(v.real(P1), 2.5e5);
    assert_eq!((v.real(PHI), v.real(S)), (0.0, 0.0));
    v.set_real(P1_CMD, 3.0e5);
    v.set_real(P2_CMD, 2.0e5);
    v.set_real(U, 0.0); // ignored with regulators
    let mut t = 0.0;
    for _ in 0..3000 {
        p.do_step(&mut v, t, 1e-3).unwrap();
        t += 1e-3;
    }
    assert!((v.real(P1) - 3.0e5).abs() < 100.0 && (v.real(P2) - 2.0e5).abs() < 100.0, "{} {}", v.real(P1), v.real(P2));
    assert!(v.real(PHI) > 0.05);
    let pair = MusclePair::new(&parameters(&v));
    let balance = muscle_pair::steady::balance_angle(&pair, pair.p_atm + 3.0e5, pair.p_atm + 2.0e5).unwrap();
    assert!((v.real(PHI) - balance).abs() < 1e-4, "{} {balance}", v.real(PHI));
}

#[test]
fn degenerate_parameters_are_refused_by_name() {
    let cases: [(u32, f64, &str); 6] = [
        (vr("r_a"), 0.3, "`r_a` = 0.3"),
        (vr("l_c"), 0.45, "`r_a` = 0.1"),
        (TAU_F, 1e-6, "`tau_f` = 0.000001"),
        (V_LINE, 1e-9, "`V_line` = 0.000000001"),
        (vr("L_n"), 0.5, "`L_n` = 0.5"),
        (vr("alpha0"), ALPHA_NEUTRAL, "`alpha0`"),
    ];
    for (vr, x, want) in cases {
        let mut v = values();
        v.set_real(vr, x);
        let e = Plant::default().validate(&v).unwrap_err();
        let ModelError::Error(msg) = e else { panic!("{e:?}") };
        assert!(msg.contains(want), "{msg}");
    }
    let mut v = values();
    v.set_integer(VALVE, VALVE_REGULATORS);
    v.set_real(vr("p_s"), 3e5);
    v.set_real(P_START, 4e5);
    assert!(matches!(Plant::default().validate(&v), Err(ModelError::Error(m)) if m.contains("`p_start` = 400000")));
}

#[test]
fn any_step_returns_in_bounded_time() {
    let mut v = values();
    let mut p = started(&mut v);
    v.set_real(U, 0.0);
    let t0 = std::time::Instant::now();
    // A huge step either ends at rest or is discarded by the step budget.
    match p.do_step(&mut v, 0.0, 1e9) {
        Ok(()) => assert!(v.real(PHI) > 0.3),
        Err(ModelError::Discard(m)) => assert!(m.contains("steps"), "{m}"),
        Err(e) => panic!("{e:?}"),
    }
    assert!(t0.elapsed().as_secs_f64() < 1.0);
}

#[test]
fn a_restored_state_is_checked_field_by_field() {
    let mut v = values();
    let p = started(&mut v);
    let restored = Restored { time: 0.0, initialized: true };
    let bytes = |plant: &Plant| {
        let mut buf = Vec::new();
        plant.save(&mut StateWriter::new(&mut buf));
        buf
    };
    let good = bytes(&p);
    let mut q = Plant::default();
    q.restore(&mut StateReader::new(&good), &v, restored).unwrap();
    assert_eq!(q, p);
    let cases: [(usize, f64, &str); 4] = [
        (pair::P2, -1.0, "state p2 = -1 Pa is not a positive absolute pressure"),
        (pair::S, 1.5, "spool position s = 1.5"),
        (pair::F2, f64::NAN, "state phi_m = NaN"),
        (pair::PR1, 0.0, "regulator pressure 1 = 0 Pa"),
    ];
    for (k, x, want) in cases {
        let mut bad = p.clone();
        bad.y[k] = x;
        let e = Plant::default().restore(&mut StateReader::new(&bytes(&bad)), &v, restored).unwrap_err();
        assert!(e.to_string().contains(want), "{e}");
    }
    let mut bad = p.clone();
    bad.h = 0.0;
    assert!(Plant::default().restore(&mut StateReader::new(&bytes(&bad)), &v, restored).is_err());
}
