//! The plant through the C-ABI functions, in process: no allocation in
//! doStep/get/set (free and clamped), bit-exact restore, bounded long
//! steps, parameter errors that name the parameter.
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{CountingAllocator, Slave, allocations};
use fmi2_slave::{Experiment, Model, Values};
use pneumatic_robot_arm::Plant;
use pneumatic_robot_arm::variables::*;
use std::time::{Duration, Instant};

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

/// Valve commands that keep valves, pressures and joints moving.
fn commands(k: usize) -> [f64; 4] {
    let w = 2.0 * std::f64::consts::PI * k as f64 * 1e-3;
    let pulse = if k % 700 < 60 { 0.6 } else { 0.0 };
    [0.5 * w.sin() + pulse, -0.5 * w.sin(), 0.7 * (0.3 * w).cos(), -0.2 - pulse]
}

fn drive(s: &Slave<Plant>, from: usize, to: usize) -> Vec<u64> {
    let outputs =
        [Q[0], Q[1], DQ[0], DQ[1], Q_ENC[0], Q_ENC[1], P[0], P[1], P[2], P[3], F[0], F[1], F[2], F[3], X_TCP, Y_TCP, TAU[0], TAU[1]];
    let mut out = [0.0; 18];
    let mut trace = Vec::new();
    for k in from..to {
        assert_eq!(s.set_real(&U, &commands(k)), 0);
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0, "{:?}", s.log());
        assert_eq!(s.get_real(&outputs, &mut out), 0);
        trace.extend(out.iter().map(|x| x.to_bits()));
    }
    trace
}

#[test]
fn step_get_and_set_do_not_allocate() {
    let s = Slave::<Plant>::new();
    s.init();
    drive(&s, 0, 10); // warm up
    let before = allocations();
    let mut out = [0.0; 2];
    for k in 10..2010 {
        assert_eq!(s.set_real(&U, &commands(k)), 0);
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0);
        assert_eq!(s.get_real(&[Q[0], P[0]], &mut out), 0);
    }
    assert_eq!(allocations() - before, 0);
}

#[test]
fn the_clamped_model_step_does_not_allocate() {
    // The test driver has no Boolean setter: the model directly.
    let mut v = Values::at_start(&VARIABLES);
    v.set_boolean(CLAMP, true);
    let mut plant = Plant::new(&pneumatic_robot_arm::INFO, None);
    plant.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: None }).unwrap();
    let before = allocations();
    for k in 0..2000 {
        for (vr, u) in U.iter().zip(commands(k)) {
            v.set_real(*vr, u);
        }
        plant.do_step(&mut v, k as f64 * 1e-3, 1e-3).unwrap();
    }
    assert_eq!(allocations() - before, 0);
    assert_eq!((v.real(Q[0]), v.real(DQ[1])), (0.0, 0.0), "clamped joints stay");
}

#[test]
fn restoring_a_serialized_state_reproduces_the_run_bit_for_bit() {
    let s = Slave::<Plant>::new();
    s.init();
    drive(&s, 0, 500);
    let bytes = s.save();
    let first = drive(&s, 500, 1500);
    let s2 = Slave::<Plant>::new();
    assert_eq!(s2.restore(&bytes), 0, "{:?}", s2.log());
    assert_eq!(drive(&s2, 500, 1500), first);
}

#[test]
fn a_long_step_returns_in_bounded_time() {
    // Full valve commands for 1e5 s: either done or discarded, naming the
    // limit, within a fraction of a second; then the state is as before.
    let s = Slave::<Plant>::with_logging(false);
    s.init();
    assert_eq!(s.set_real(&U, &[1.0, -1.0, -1.0, 1.0]), 0);
    let start = Instant::now();
    let st = s.do_step(0.0, 1e5);
    assert!(start.elapsed() < Duration::from_secs(2), "{:?}", start.elapsed());
    assert!(st == 0 || st == 2, "status {st}");
    if st == 2 {
        assert!(s.log().iter().any(|m| m.contains("20000 steps")), "{:?}", s.log());
        assert_eq!(s.last_successful_time().1, 0.0);
    }
    // Steps of 100 ms at full commands work and drive joint 1 to its upper stop.
    let s = Slave::<Plant>::new();
    s.init();
    assert_eq!(s.set_real(&U, &[1.0, -1.0, -1.0, 1.0]), 0);
    for k in 0..20 {
        assert_eq!(s.do_step(k as f64 * 0.1, 0.1), 0, "{:?}", s.log());
    }
    let mut q = [0.0; 2];
    assert_eq!(s.get_real(&Q, &mut q), 0);
    let q_max = 15f64.to_radians();
    assert!(q[0] > q_max && q[0] < q_max + 0.03 && q[1] < -q_max && q[1] > -q_max - 0.03, "{q:?}");
}

#[test]
fn parameter_errors_name_the_parameter_and_its_limit() {
    let vr = |n: &str| pneumatic_robot_arm::INFO.variable(n).unwrap().vr;
    let cases: [(&str, f64, &str); 5] = [
        ("q1_start", 20f64.to_radians(), "within the stops"),
        ("p_mean_start", 7e5, "must not exceed p_s"),
        ("lc1", 0.6, "must not exceed l1"),
        ("c0", 1e-6, "the volume V(z)"),
        ("A0", 1e-4, "the area A(z)"),
    ];
    for (name, value, words) in cases {
        let s = Slave::<Plant>::new();
        assert_eq!(s.set_real(&[vr(name)], &[value]), 0);
        assert!(!s.try_init(), "{name} = {value} accepted");
        let log = s.log();
        assert!(log.iter().any(|m| m.contains(&format!("`{name}`")) && m.contains(words)), "{name}: {log:?}");
    }
    // A start the muscles cannot hold: at 0.2 bar the membrane force exceeds
    // the pressure's pull (slack muscles) at +5 deg, where muscle b would have
    // to hold against a.
    let s = Slave::<Plant>::new();
    assert_eq!(s.set_real(&[vr("p_mean_start"), vr("q1_start")], &[0.2e5, 5f64.to_radians()]), 0);
    assert!(!s.try_init());
    assert!(s.log().iter().any(|m| m.contains("`p_mean_start`") && m.contains("joint 1 cannot be held")), "{:?}", s.log());
}

#[test]
fn instances_on_threads_are_independent() {
    let solo = {
        let s = Slave::<Plant>::new();
        s.init();
        drive(&s, 0, 500)
    };
    let handles: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(|| {
                let s = Slave::<Plant>::new();
                s.init();
                drive(&s, 0, 500)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), solo);
    }
}
