//! The plant through the C-ABI functions, in process: no allocation in
//! doStep/get/set for every solver, bit-exact restore, thread independence.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{CountingAllocator, Slave, allocations};
use hydraulic_muscle_arm::Plant;
use hydraulic_muscle_arm::variables::*;

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

/// Applies the M-STIFF set (its Real values; the solver is set by each test).
fn stiff(s: &Slave<Plant>) {
    for (name, value) in hydraulic_muscle_arm::parameter_sets::M_STIFF.values() {
        let v = hydraulic_muscle_arm::INFO.variable(name).unwrap();
        if v.kind == fmi2_slave::variables::Kind::Real {
            assert_eq!(s.set_real(&[v.vr], &[value]), 0);
        }
    }
}

fn drive(s: &Slave<Plant>, from: usize, to: usize) -> Vec<u64> {
    let outputs = [THETA, THETA_ENC, OMEGA, P_M, Q_V, X_V, V_M, F_M, V_IN];
    let mut out = [0.0; 9];
    let mut trace = Vec::new();
    for k in from..to {
        let t = k as f64 * 1e-3;
        let u = 0.5 * (2.0 * std::f64::consts::PI * t).sin() + if k % 700 < 50 { 3.0 } else { 0.0 };
        assert_eq!(s.set_real(&[U_V], &[u]), 0);
        assert_eq!(s.do_step(t, 1e-3), 0, "{:?}", s.log());
        assert_eq!(s.get_real(&outputs, &mut out), 0);
        trace.extend(out.iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn step_get_and_set_do_not_allocate_with_any_solver() {
    for solver in [SOLVER_DOPRI5, SOLVER_RODAS4, SOLVER_RK4_FIXED, SOLVER_RODAS4_FIXED] {
        for stiff_set in [false, true] {
            let s = Slave::<Plant>::new();
            assert_eq!(s.set_integer(&[SOLVER], &[solver]), 0);
            if stiff_set {
                stiff(&s);
                assert_eq!(s.set_real(&[H_FIXED], &[1e-4]), 0);
            }
            s.init();
            drive(&s, 0, 10); // warm up
            let before = allocations();
            drive_no_trace(&s, 10, 2010);
            assert_eq!(allocations() - before, 0, "solver {solver}, stiff {stiff_set}");
        }
    }
}

fn drive_no_trace(s: &Slave<Plant>, from: usize, to: usize) {
    let mut out = [0.0; 2];
    for k in from..to {
        let t = k as f64 * 1e-3;
        let u = 0.5 * (2.0 * std::f64::consts::PI * t).sin() + if k % 700 < 50 { 3.0 } else { 0.0 };
        assert_eq!(s.set_real(&[U_V], &[u]), 0);
        assert_eq!(s.do_step(t, 1e-3), 0);
        assert_eq!(s.get_real(&[THETA, P_M], &mut out), 0);
    }
}

#[test]
fn restoring_a_serialized_state_reproduces_the_run_bit_for_bit() {
    for solver in [SOLVER_DOPRI5, SOLVER_RODAS4] {
        let s = Slave::<Plant>::new();
        assert_eq!(s.set_integer(&[SOLVER], &[solver]), 0);
        s.init();
        drive(&s, 0, 500);
        let bytes = s.save();
        let first = drive(&s, 500, 1500);
        let s2 = Slave::<Plant>::new();
        assert_eq!(s2.set_integer(&[SOLVER], &[solver]), 0);
        assert_eq!(s2.restore(&bytes), 0, "{:?}", s2.log());
        assert_eq!(drive(&s2, 500, 1500), first, "solver {solver}");
    }
}

#[test]
fn instances_on_threads_are_independent() {
    let solo = {
        let s = Slave::<Plant>::new();
        s.init();
        drive(&s, 0, 1000)
    };
    let handles: Vec<_> = (0..6)
        .map(|i| {
            std::thread::spawn(move || {
                let s = Slave::<Plant>::new();
                if i % 2 == 1 {
                    stiff(&s);
                    assert_eq!(s.set_integer(&[SOLVER], &[SOLVER_RODAS4]), 0);
                }
                s.init();
                (i % 2 == 0, drive(&s, 0, 1000))
            })
        })
        .collect();
    for h in handles {
        let (same, trace) = h.join().unwrap();
        assert_eq!(same, trace == solo);
    }
}

#[test]
fn declaration_follows_the_rules_and_holds_every_parameter_of_the_physics() {
    fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    let values = fmi2_slave::Values::at_start(&VARIABLES);
    let p = <hydraulics::PlantParameters as parameters::Declared>::from_lookup(hydraulic_muscle_arm::INFO.lookup(&values)).unwrap();
    // The defaults are the M-CAL set, bit for bit.
    assert_eq!(p, hydraulics::PlantParameters::M_CAL);
}
