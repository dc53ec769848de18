//! The controller through the C-ABI functions, in process: no allocation
//! in doStep/get/set, bounded long steps, bit-exact restore.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{CountingAllocator, Slave, allocations};
use pneumatic_robot_controller::Controller;
use pneumatic_robot_controller::variables::*;
use std::time::{Duration, Instant};

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

const INPUTS: [u32; 12] = [Q_REF[0], Q_REF[1], DQ_REF[0], DQ_REF[1], DDQ_REF[0], DDQ_REF[1], Q[0], Q[1], P[0], P[1], P[2], P[3]];

fn inputs(k: usize) -> [f64; 12] {
    let w = 2.0 * std::f64::consts::PI * 0.5 * k as f64 * 1e-3;
    let (s, c) = w.sin_cos();
    [0.1 * s, 0.05 * c, 0.31 * c, -0.16 * s, -s, -0.5 * c, 0.099 * s, 0.05 * c, 3e5 + 1e5 * s, 3e5 - 1e5 * s, 2.5e5, 3.5e5]
}

fn drive(s: &Slave<Controller>, from: usize, to: usize) -> Vec<u64> {
    let outputs =
        [U[0], U[1], U[2], U[3], TAU_D[0], TAU_D[1], P_D[0], P_D[1], P_D[2], P_D[3], P_MEAN_OUT[0], P_MEAN_OUT[1], DQ_EST[0], DQ_EST[1]];
    let mut out = [0.0; 14];
    let mut trace = Vec::new();
    for k in from..to {
        assert_eq!(s.set_real(&INPUTS, &inputs(k)), 0);
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0, "{:?}", s.log());
        assert_eq!(s.get_real(&outputs, &mut out), 0);
        trace.extend(out.iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn step_get_and_set_do_not_allocate_in_any_mode() {
    for mode in 1..=3 {
        let s = Slave::<Controller>::new();
        assert_eq!(s.set_integer(&[MODE], &[mode]), 0);
        s.init();
        drive(&s, 0, 10);
        let before = allocations();
        let mut out = [0.0; 4];
        for k in 10..2010 {
            assert_eq!(s.set_real(&INPUTS, &inputs(k)), 0);
            assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0);
            assert_eq!(s.get_real(&U, &mut out), 0);
        }
        assert_eq!(allocations() - before, 0, "mode {mode}");
    }
}

#[test]
fn long_steps_run_their_samples_or_are_discarded_at_once() {
    let s = Slave::<Controller>::new();
    s.init();
    assert_eq!(s.set_real(&INPUTS, &inputs(100)), 0);
    // 100 s: 1e5 samples, taken.
    let start = Instant::now();
    assert_eq!(s.do_step(0.0, 100.0), 0);
    assert!(start.elapsed() < Duration::from_secs(1), "{:?}", start.elapsed());
    // 1e6 s: beyond the limit, refused without work and named.
    let start = Instant::now();
    assert_eq!(s.do_step(100.0, 1e6), 2);
    assert!(start.elapsed() < Duration::from_millis(50));
    assert!(s.log().iter().any(|m| m.contains("at most 2e5 per step")), "{:?}", s.log());
}

#[test]
fn restoring_a_serialized_state_reproduces_the_run_bit_for_bit() {
    for mode in 1..=3 {
        let s = Slave::<Controller>::new();
        assert_eq!(s.set_integer(&[MODE], &[mode]), 0);
        s.init();
        drive(&s, 0, 300);
        let bytes = s.save();
        let first = drive(&s, 300, 900);
        let s2 = Slave::<Controller>::new();
        assert_eq!(s2.set_integer(&[MODE], &[mode]), 0);
        assert_eq!(s2.restore(&bytes), 0, "{:?}", s2.log());
        assert_eq!(drive(&s2, 300, 900), first, "mode {mode}");
    }
}
