//! The controller's default gains are the Ziegler–Nichols PID of the plant's
//! P-CAL identification (cosim::identify on the plant's model crate), and
//! with them the closed loop settles: a test of the system, with the
//! system's experiments (it drives the two model crates in process).
#![forbid(unsafe_code)]

use cosim::identify::{self, ControllerKind, Fopdt, TangentOptions, ZnForm};
use fmi2_slave::{Experiment, Model, Values};
use pneumatic_muscle_pair::Plant;
use pneumatic_muscle_pair::variables as pv;
use pneumatic_pair_controller::Controller;
use pneumatic_pair_controller::variables::*;

const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };
const H: f64 = 1e-3;

fn plant(valve: i32) -> (Plant, Values) {
    let mut v = Values::at_start(&pv::VARIABLES);
    v.set_integer(pv::VALVE, valve);
    let mut p = Plant::default();
    p.validate(&v).unwrap();
    p.initialize(&mut v, &EXP).unwrap();
    (p, v)
}

/// The open-loop step at t = 1 s of 10 s, identified on phi_m by the tangent.
fn identified(valve: i32, input: impl Fn(f64) -> f64, set: impl Fn(&mut Values, f64)) -> Fopdt {
    let (mut p, mut v) = plant(valve);
    let (mut t, mut u, mut y) = (vec![0.0], vec![input(0.0)], vec![v.real(pv::PHI_M)]);
    for k in 0..11_000 {
        let tk = k as f64 * H;
        set(&mut v, input(tk));
        p.do_step(&mut v, tk, H).unwrap();
        t.push(tk + H);
        u.push(input(tk + H));
        y.push(v.real(pv::PHI_M));
    }
    let step = identify::detect_step(&t, &u).unwrap();
    identify::tangent(&t, &u, &y, step, TangentOptions::default()).unwrap().model
}

fn valve_model() -> Fopdt {
    identified(pv::VALVE_MPYE, |t| if t >= 1.0 - 1e-9 { 4.9 } else { 5.0 }, |v, u| v.set_real(pv::U, u))
}

/// The regulators' step: the pressure difference from 0 to 0.2 bar around 2.5 bar.
fn regulator_model() -> Fopdt {
    identified(
        pv::VALVE_REGULATORS,
        |t| if t >= 1.0 - 1e-9 { 2e4 } else { 0.0 },
        |v, dp| {
            v.set_real(pv::P1_CMD, 2.5e5 + dp / 2.0);
            v.set_real(pv::P2_CMD, 2.5e5 - dp / 2.0);
        },
    )
}

#[test]
fn default_gains_are_ziegler_nichols_of_the_identified_plant() {
    let m = valve_model();
    let zn = identify::ziegler_nichols(&m, ControllerKind::Pid, ZnForm::AstromHagglund).unwrap();
    println!("valve: {m:?} -> {zn:?}");
    assert!((zn.kp - KP_DEFAULT).abs() < 0.005 * KP_DEFAULT.abs(), "{zn:?}");
    assert!((zn.ti.unwrap() - TI_DEFAULT).abs() < 0.005 * TI_DEFAULT && (zn.td.unwrap() - TD_DEFAULT).abs() < 0.005 * TD_DEFAULT);
    let start = |name: &str| pneumatic_pair_controller::INFO.variable(name).unwrap().start.unwrap();
    assert_eq!((start("kp"), start("Ti"), start("Td")), (KP_DEFAULT, TI_DEFAULT, TD_DEFAULT));
    let r = regulator_model();
    let zr = identify::ziegler_nichols(&r, ControllerKind::Pid, ZnForm::AstromHagglund).unwrap();
    println!("regulators: {r:?} -> {zr:?}");
    // Half of it: the full gain, with the shared Ti and Td or with the
    // regulators' own, makes the loop limit-cycle.
    assert!((0.5 * zr.kp - start("kp_p")).abs() < 0.005 * zr.kp, "{zr:?}");
}

/// Controller then plant every 1 ms (Gauss-Seidel), the reference stepping
/// from 0 to `target` at 1 s; returns the angle and the sensor's reading every ms.
fn closed_loop(mode: i32, target: f64, gains: &[(u32, f64)]) -> (Vec<f64>, Vec<f64>) {
    let valve = if mode == 4 { pv::VALVE_REGULATORS } else { pv::VALVE_MPYE };
    let (mut p, mut pv_) = plant(valve);
    let mut cv = Values::at_start(&VARIABLES);
    cv.set_integer(MODE, mode);
    for &(vr, x) in gains {
        cv.set_real(vr, x);
    }
    let mut c = Controller::default();
    c.validate(&cv).unwrap();
    c.initialize(&mut cv, &EXP).unwrap();
    let (mut phi, mut phi_m) = (Vec::new(), Vec::new());
    for k in 0..20_000 {
        let t = k as f64 * H;
        cv.set_real(PHI_REF, if t >= 1.0 - 1e-9 { target } else { 0.0 });
        cv.set_real(PHI, pv_.real(pv::PHI_M));
        c.do_step(&mut cv, t, H).unwrap();
        pv_.set_real(pv::U, cv.real(U));
        pv_.set_real(pv::P1_CMD, cv.real(P1_CMD));
        pv_.set_real(pv::P2_CMD, cv.real(P2_CMD));
        p.do_step(&mut pv_, t, H).unwrap();
        phi.push(pv_.real(pv::PHI));
        phi_m.push(pv_.real(pv::PHI_M));
    }
    (phi, phi_m)
}

#[test]
fn the_default_loops_settle_after_a_set_point_step() {
    let target = 5f64.to_radians();
    for (mode, gains) in [(3, vec![]), (4, Vec::<(u32, f64)>::new())] {
        let (phi, phi_m) = closed_loop(mode, target, &gains);
        let peak = phi.iter().cloned().fold(f64::MIN, f64::max);
        let peak_m = phi_m.iter().cloned().fold(f64::MIN, f64::max);
        let last = &phi[phi.len() - 2000..];
        let (lo, hi) = last.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        println!(
            "mode {mode}: overshoot {:.1} % (phi_m {:.1} %), last 2 s within [{:.3}, {:.3}] deg",
            100.0 * (peak - target) / target,
            100.0 * (peak_m - target) / target,
            lo.to_degrees(),
            hi.to_degrees()
        );
        assert!((hi - target).abs() < 0.05f64.to_radians() && (lo - target).abs() < 0.05f64.to_radians(), "mode {mode}");
    }
}
