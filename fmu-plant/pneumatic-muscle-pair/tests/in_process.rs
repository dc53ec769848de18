//! The plant through the C-ABI functions, in process: no allocation in
//! doStep/get/set in either valve mode and either parameter set, bit-exact
//! restore, independent instances on threads.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{CountingAllocator, Slave, allocations};
use pneumatic_muscle_pair::Plant;
use pneumatic_muscle_pair::parameter_sets::P_NOM;
use pneumatic_muscle_pair::variables::*;

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

fn nominal(s: &Slave<Plant>) {
    s.apply(&P_NOM);
}

/// A command that crosses the useful band and saturates now and then.
fn command(k: usize) -> [f64; 3] {
    let t = k as f64 * 1e-3;
    let u = 5.0 + 0.15 * (2.0 * std::f64::consts::PI * 0.8 * t).sin() + if k % 1500 < 60 { -4.0 } else { 0.0 };
    [u, 2.5e5 + 1.5e5 * (3.0 * t).sin(), 2.5e5 - 1.5e5 * (3.0 * t).sin()]
}

fn drive(s: &Slave<Plant>, from: usize, to: usize, trace: &mut Vec<u64>) {
    let outputs = [PHI, PHI_M, OMEGA, P1, P2, S, F1, F2, MDOT1, MDOT2];
    let mut out = [0.0; 10];
    for k in from..to {
        assert_eq!(s.set_real(&[U, P1_CMD, P2_CMD], &command(k)), 0);
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0, "{:?}", s.log());
        assert_eq!(s.get_real(&outputs, &mut out), 0);
        if trace.capacity() > trace.len() + out.len() {
            trace.extend(out.iter().map(|x| x.to_bits()));
        }
    }
}

#[test]
fn step_get_and_set_do_not_allocate() {
    for valve in [VALVE_MPYE, VALVE_REGULATORS] {
        for nominal_set in [false, true] {
            let s = Slave::<Plant>::new();
            assert_eq!(s.set_integer(&[VALVE], &[valve]), 0);
            if nominal_set {
                nominal(&s);
            }
            s.init();
            let mut none = Vec::new();
            drive(&s, 0, 10, &mut none); // warm up
            let before = allocations();
            drive(&s, 10, 3010, &mut none);
            assert_eq!(allocations() - before, 0, "valve {valve}, P-NOM {nominal_set}");
        }
    }
}

fn traced(s: &Slave<Plant>, from: usize, to: usize) -> Vec<u64> {
    let mut trace = Vec::with_capacity(20 * (to - from) + 32);
    drive(s, from, to, &mut trace);
    trace
}

#[test]
fn restoring_a_serialized_state_reproduces_the_run_bit_for_bit() {
    for valve in [VALVE_MPYE, VALVE_REGULATORS] {
        let s = Slave::<Plant>::new();
        assert_eq!(s.set_integer(&[VALVE], &[valve]), 0);
        s.init();
        traced(&s, 0, 700);
        let bytes = s.save();
        let first = traced(&s, 700, 1700);
        let s2 = Slave::<Plant>::new();
        assert_eq!(s2.restore(&bytes), 0, "{:?}", s2.log());
        assert_eq!(traced(&s2, 700, 1700), first, "valve {valve}");
    }
}

#[test]
fn instances_on_threads_are_independent() {
    let solo = {
        let s = Slave::<Plant>::new();
        s.init();
        traced(&s, 0, 1000)
    };
    let handles: Vec<_> = (0..6)
        .map(|i| {
            std::thread::spawn(move || {
                let s = Slave::<Plant>::new();
                if i % 2 == 1 {
                    nominal(&s);
                }
                s.init();
                (i % 2 == 0, traced(&s, 0, 1000))
            })
        })
        .collect();
    for h in handles {
        let (same, trace) = h.join().unwrap();
        assert_eq!(same, trace == solo);
    }
}
