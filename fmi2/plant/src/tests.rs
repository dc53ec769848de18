//! The adapter on a toy plant, an oscillator x'' = -k x + u, through the
//! C-ABI functions: the master's tolerance, a step that ends outside the
//! domain, a step the solver gives up on, and snapshots.

use super::*;
use fmi2_slave::boundary::testing::Slave;
use fmi2_slave::{Variable, Vr};
use ode::Limits;

const U: Vr = 0;
const X: Vr = 1;
const K: Vr = 2;
const RTOL: Vr = 3;
const MAX_STEPS: Vr = 4;

static VARIABLES: [Variable; 5] = [
    Variable::real(U, "u").input(0.0).range(-1e3, 1e3).describe("Force"),
    Variable::real(X, "x").output().describe("Position"),
    Variable::real(K, "k").parameter(1.0).range(0.0, 1e12).describe("Stiffness"),
    Variable::real(RTOL, "rtol").parameter(1e-6).range(1e-14, 1e-2).describe("Relative tolerance"),
    Variable::integer(MAX_STEPS, "max_steps").parameter(1000.0).range(1.0, 1e6).describe("Solver steps per doStep"),
];

static INFO: ModelInfo = ModelInfo { default_stop_time: 1.0, ..ModelInfo::new("Oscillator", "A test plant", &VARIABLES, &[]) };

struct Oscillator;

struct Driven {
    k: f64,
    u: f64,
}

impl ode::System<2> for Driven {
    fn rhs(&self, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -self.k * y[0] + self.u]
    }
    fn jacobian(&self, _y: &[f64; 2]) -> nalgebra::SMatrix<f64, 2, 2> {
        nalgebra::SMatrix::<f64, 2, 2>::new(0.0, 1.0, -self.k, 0.0)
    }
}

impl ContinuousPlant<2> for Oscillator {
    type Physics = f64;
    const INFO: &'static ModelInfo = &INFO;
    const NOMINAL: [f64; 2] = [1.0, 10.0];
    const H_START: f64 = 1e-4;
    const STATE_NAMES: [&'static str; 2] = ["x", "v"];
    const ADVICE: &'static str = "; a shorter step";

    fn rtol(v: &Values) -> f64 {
        v.real(RTOL)
    }
    fn derive(v: &Values) -> f64 {
        v.real(K)
    }
    fn validate(_v: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn start(_k: &f64, _v: &Values) -> Result<[f64; 2], ModelError> {
        Ok([0.0, 0.0])
    }
    fn integrate(
        k: &f64,
        v: &Values,
        y: &mut [f64; 2],
        h: f64,
        h_next: &mut f64,
        tolerance: &Tolerance<2>,
    ) -> Result<(), IntegrationError> {
        let limits = Limits { max_steps: v.integer(MAX_STEPS) as u32, ..Limits::default() };
        ode::dopri5(&Driven { k: *k, u: v.real(U) }, y, h, h_next, tolerance, limits).map(|_| ())
    }
    fn write_outputs(_k: &f64, y: &[f64; 2], v: &mut Values) {
        v.set_real(X, y[0]);
    }
    fn outside(_k: &f64, y: &[f64; 2]) -> Option<String> {
        (y[0].abs() > 1.0).then(|| format!("x = {} left |x| <= 1", y[0]))
    }
}

type Plant = Continuous<Oscillator, 2>;

fn x(s: &Slave<Plant>) -> f64 {
    let mut out = [0.0];
    assert_eq!(s.get_real(&[X], &mut out), 0);
    out[0]
}

#[test]
fn a_step_follows_the_exact_solution_at_the_plant_s_tolerance() {
    // x'' = -x + 0.5 from rest: x = 0.5 (1 - cos t).
    let s = Slave::<Plant>::new();
    assert_eq!(s.set_real(&[U, RTOL], &[0.5, 1e-10]), 0);
    s.init();
    for k in 0..100 {
        assert_eq!(s.do_step(k as f64 * 0.01, 0.01), 0);
    }
    assert!((x(&s) - 0.5 * (1.0 - 1f64.cos())).abs() < 1e-9, "{}", x(&s));
}

#[test]
fn the_master_s_tolerance_tightens_the_plant_s_and_never_loosens_it() {
    let mut p = Plant::default();
    let mut v = Values::at_start(&VARIABLES);
    p.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: Some(1e-9) }).unwrap();
    assert_eq!(p.tolerance().rtol, 1e-9);
    assert_eq!(p.tolerance().atol, [1e-9, 1e-8]);
    p.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: Some(1e-3) }).unwrap();
    assert_eq!(p.tolerance().rtol, 1e-6);
    assert_eq!(p.h, Oscillator::H_START);
}

#[test]
fn a_step_that_fails_is_discarded_and_leaves_the_state() {
    let mut p = Plant::default();
    let mut v = Values::at_start(&VARIABLES);
    p.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: None }).unwrap();
    v.set_real(U, 0.5);
    p.do_step(&mut v, 0.0, 0.5).unwrap();
    let before = p.clone();
    // Ends outside the domain: x = 0.5 (1 - cos) with u = 1000 passes 1.
    v.set_real(U, 1000.0);
    let e = p.do_step(&mut v, 0.5, 0.5).unwrap_err();
    assert!(matches!(&e, ModelError::Discard(m) if m.starts_with("x = ")), "{e:?}");
    assert_eq!(p, before);
    // The solver gives up: one step allowed, a stiff spring.
    v.set_real(U, 0.0);
    v.set_real(K, 1e10);
    v.set_integer(MAX_STEPS, 1);
    p.parameters_changed(&v);
    let e = p.do_step(&mut v, 0.5, 0.5).unwrap_err();
    assert!(matches!(&e, ModelError::Discard(m) if m.ends_with("; a shorter step")), "{e:?}");
    assert_eq!(p, before);
}

#[test]
fn a_snapshot_restores_bit_for_bit_and_a_state_outside_is_refused() {
    let s = Slave::<Plant>::new();
    assert_eq!(s.set_real(&[U], &[0.5]), 0);
    s.init();
    for k in 0..10 {
        assert_eq!(s.do_step(k as f64 * 0.1, 0.1), 0);
    }
    let saved = s.save();
    let at_save = x(&s);
    assert_eq!(s.do_step(1.0, 0.1), 0);
    assert_ne!(x(&s), at_save);
    assert_eq!(s.restore(&saved), 0);
    assert_eq!(x(&s), at_save);
    let mut p = Plant::default();
    let mut v = Values::at_start(&VARIABLES);
    p.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: None }).unwrap();
    p.y = [2.0, 0.0];
    let mut bytes = Vec::new();
    p.save(&mut StateWriter::new(&mut bytes));
    let e = Plant::default().restore(&mut StateReader::new(&bytes), &v, Restored { time: 0.0, initialized: true }).unwrap_err();
    assert!(e.to_string().contains("x = 2 left"), "{e}");
}
