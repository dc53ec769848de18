//! The calibration target of P-CAL (docs/takosoglu2020.md §4): the paper's
//! identification of an open-loop valve step 5.0 → 4.9 V by the tangent at
//! the inflection point gives T = 0.64 s and T0 = 0.11 s. The plant is
//! stepped through its model crate and the record identified with
//! `cosim::identify`.
//!
//! The experiment: at rest at 5.0 V, the step at t = 1 s, 10 s recorded
//! after it at 1 ms; the identified signal is the sensor's reading phi_m.
//! `cargo test -p pneumatic-muscle-pair --test calibration -- --ignored
//! --nocapture` reruns the calibration and prints the sensitivities.
#![forbid(unsafe_code)]

use cosim::identify::{self, Fopdt, LeastSquares, Tangent, TangentOptions};
use fmi2_slave::{Experiment, Model, ParameterSet, Values};
use pneumatic_muscle_pair::Plant;
use pneumatic_muscle_pair::parameter_sets::{P_CAL, P_NOM};
use pneumatic_muscle_pair::variables::*;

const T_STEP: f64 = 1.0;
const RECORD: f64 = 10.0;
const H: f64 = 1e-3;

/// The value reference of a physical parameter (numbered by its table).
fn vr(name: &str) -> u32 {
    pneumatic_muscle_pair::INFO.variable(name).map(|v| v.vr).unwrap()
}

/// The record (t, u, phi_m) of the step with `set` and then `overrides`.
fn step_record(set: &ParameterSet, overrides: &[(u32, f64)]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut v = Values::at_start(&VARIABLES);
    for (name, value) in set.values() {
        v.set_number(pneumatic_muscle_pair::INFO.variable(name).unwrap(), value);
    }
    for &(vr, x) in overrides {
        v.set_real(vr, x);
    }
    let mut plant = Plant::default();
    plant.validate(&v).unwrap();
    plant.initialize(&mut v, &Experiment { start_time: 0.0, stop_time: None, tolerance: None }).unwrap();
    let n = ((T_STEP + RECORD) / H).round() as usize;
    let (mut t, mut u, mut y) = (vec![0.0], vec![5.0], vec![v.real(PHI_M)]);
    for k in 0..n {
        let tk = k as f64 * H;
        let uk = if tk >= T_STEP - 1e-9 { 4.9 } else { 5.0 };
        v.set_real(U, uk);
        plant.do_step(&mut v, tk, H).unwrap();
        t.push((k + 1) as f64 * H);
        // The input held over [t_k, t_k+1) is the one that led to y(t_k+1):
        // the record's u at t is the value applied from t on.
        u.push(if (k + 1) as f64 * H >= T_STEP - 1e-9 { 4.9 } else { 5.0 });
        y.push(v.real(PHI_M));
    }
    (t, u, y)
}

fn identify(set: &ParameterSet, overrides: &[(u32, f64)]) -> (Tangent, LeastSquares) {
    let (t, u, y) = step_record(set, overrides);
    let step = identify::detect_step(&t, &u).unwrap();
    assert!((step.time - T_STEP).abs() < 1e-9 && (step.size + 0.1).abs() < 1e-12, "{step:?}");
    let tg = identify::tangent(&t, &u, &y, step, TangentOptions::default()).unwrap();
    let ls = identify::least_squares(&t, &u, &y, step, tg.model).unwrap();
    (tg, ls)
}

fn show(label: &str, tg: &Tangent, ls: &LeastSquares) {
    let (a, b) = (tg.model, ls.model);
    println!(
        "{label}: tangent k = {:.4} rad/V, T = {:.4} s, T0 = {:.4} s | least squares k = {:.4}, T = {:.4} s, T0 = {:.4} s, rms {:.2e} rad",
        a.k, a.t, a.t0, b.k, b.t, b.t0, ls.rms
    );
}

#[test]
fn p_cal_identifies_as_the_paper_s_fopdt() {
    let (tg, ls) = identify(&P_CAL, &[]);
    show("P-CAL", &tg, &ls);
    let Fopdt { k, t, t0 } = tg.model;
    assert!((t - 0.64).abs() <= 0.10 * 0.64, "T = {t}");
    assert!((t0 - 0.11).abs() <= 0.15 * 0.11, "T0 = {t0}");
    // Below 5 V muscle 1 fills and phi grows: the valve-to-angle gain is negative.
    assert!(k < 0.0);
    // The paper's FOPDT fits its record closely (Pearson 0.9991); so does the
    // least-squares FOPDT here, and it lies near the tangent's.
    assert!(ls.rms < 0.02 * (tg.y_final - tg.y0).abs(), "{}", ls.rms);
    assert!((ls.model.k - k).abs() < 0.01 * k.abs());
}

#[test]
fn p_nom_identifies_as_the_nominal_model_does() {
    // The spec's figures for the nominal model: k = -2.23 rad/V, T = 0.93 s,
    // T0 = 0.030 s by the tangent (T0/T outside the rule's 0.15..0.6).
    let (tg, ls) = identify(&P_NOM, &[]);
    show("P-NOM", &tg, &ls);
    let m = tg.model;
    assert!((m.k + 2.23).abs() < 0.02 && (m.t - 0.93).abs() < 0.03 && (m.t0 - 0.030).abs() < 0.003, "{m:?}");
    assert!(ls.model.t > 1.4, "{:?}", ls.model);
}

/// How P-CAL was found: Newton's method on (g_v, tau_f) for the two targets,
/// the other elements fixed at their estimated values; then what each element
/// does on its own.
#[test]
#[ignore]
fn calibrate_and_show_the_sensitivities() {
    let target = |g: f64, tf: f64| {
        let (tg, _) = identify(&P_CAL, &[(G_V, g), (TAU_F, tf)]);
        [tg.model.t - 0.64, tg.model.t0 - 0.11]
    };
    let (mut g, mut tf) = (
        pneumatic_muscle_pair::variables::VARIABLES[G_V as usize].start.unwrap(),
        P_CAL.values().into_iter().find(|v| v.0 == "tau_f").unwrap().1,
    );
    for it in 0..6 {
        let r = target(g, tf);
        println!("iteration {it}: g_v = {g:.5}, tau_f = {tf:.5} s: T - 0.64 = {:+.5}, T0 - 0.11 = {:+.5}", r[0], r[1]);
        let (dg, dt) = (1e-3 * g, 1e-3 * tf);
        let rg = target(g + dg, tf);
        let rt = target(g, tf + dt);
        let j = [[(rg[0] - r[0]) / dg, (rt[0] - r[0]) / dt], [(rg[1] - r[1]) / dg, (rt[1] - r[1]) / dt]];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        g -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
        tf -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det;
    }
    let nominal: Vec<(&str, Vec<(u32, f64)>)> = vec![
        ("P-NOM", vec![]),
        ("P-NOM + line (12.57 ml, 1e-8), V_d 5 ml", vec![(V_LINE, 12.57e-6), (vr("V_d"), 5e-6)]),
        ("P-NOM + g_v", vec![(G_V, g)]),
        ("P-NOM + sensor filter", vec![(TAU_F, tf)]),
        ("P-NOM + dead band 0.02 V", vec![(vr("u_db"), 0.02)]),
        ("P-NOM, J = 0.2", vec![(vr("J"), 0.2)]),
        ("P-NOM, b_v = 2", vec![(vr("b_v"), 2.0)]),
    ];
    for (label, o) in nominal {
        let (tg, ls) = identify(&P_NOM, &o);
        show(label, &tg, &ls);
    }
    for (label, o) in [
        ("P-CAL, J = 0.2", vec![(vr("J"), 0.2)]),
        ("P-CAL, b_v = 2", vec![(vr("b_v"), 2.0)]),
        ("P-CAL, no line", vec![(V_LINE, 0.0), (vr("V_d"), 20e-6)]),
    ] {
        let (tg, ls) = identify(&P_CAL, &o);
        show(label, &tg, &ls);
    }
}
