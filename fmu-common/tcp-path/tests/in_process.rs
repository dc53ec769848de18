//! TcpPath through the C-ABI functions, in process: doStep and get do not
//! allocate, and a step of any length costs the same (closed forms only).
#![forbid(unsafe_code)]

use fmi2_slave::boundary::testing::{CountingAllocator, Slave, allocations};
use std::time::{Duration, Instant};
use tcp_path::TcpPathModel;
use tcp_path::variables::*;

#[global_allocator]
static A: CountingAllocator = CountingAllocator;

#[test]
fn step_and_get_do_not_allocate_and_long_steps_cost_nothing_more() {
    let s = Slave::<TcpPathModel>::new();
    assert_eq!(s.set_integer(&[PATH], &[CIRCLE]), 0);
    s.init();
    let mut out = [0.0; 8];
    let vrs = [Q_REF[0], Q_REF[1], DQ_REF[0], DQ_REF[1], DDQ_REF[0], DDQ_REF[1], X_REF, Y_REF];
    assert_eq!(s.do_step(0.0, 1e-3), 0);
    let before = allocations();
    for k in 1..2001 {
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), 0);
        assert_eq!(s.get_real(&vrs, &mut out), 0);
    }
    assert_eq!(allocations() - before, 0);
    let start = Instant::now();
    assert_eq!(s.do_step(2.001, 1e8), 0, "{:?}", s.log());
    assert!(start.elapsed() < Duration::from_millis(50));
    assert_eq!(s.get_real(&vrs, &mut out), 0);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
}
