use super::*;
use nalgebra::SMatrix;

/// y'' = −y as a first-order system: exact solution (cos t, −sin t).
struct Oscillator;
impl System<2> for Oscillator {
    fn rhs(&self, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -y[0]]
    }
    fn jacobian(&self, _: &[f64; 2]) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::new(0.0, 1.0, -1.0, 0.0)
    }
}

/// A stiff linear system with eigenvalues −1 and −1e6.
struct Stiff;
const LAMBDA: f64 = 1e6;
impl System<2> for Stiff {
    fn rhs(&self, y: &[f64; 2]) -> [f64; 2] {
        [-y[0] + y[1], -LAMBDA * y[1]]
    }
    fn jacobian(&self, _: &[f64; 2]) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::new(-1.0, 1.0, 0.0, -LAMBDA)
    }
}
fn stiff_exact(t: f64) -> [f64; 2] {
    let (y10, y20) = (1.0, 1.0);
    let y2 = y20 * (-LAMBDA * t).exp();
    let y1 = (-t).exp() * y10 + y20 * ((-t).exp() - (-LAMBDA * t).exp()) / (LAMBDA - 1.0);
    [y1, y2]
}

type Adaptive = fn(&Oscillator, &mut [f64; 2], f64, &mut f64, &Tolerance<2>, Limits) -> Result<Stats, IntegrationError>;
type Fixed = fn(&Oscillator, &mut [f64; 2], f64, u32) -> Result<Stats, IntegrationError>;
const ADAPTIVE: [Adaptive; 2] = [dopri5, rodas4];
const FIXED: [Fixed; 2] = [rk4, rodas4_fixed];

const TOL: Tolerance<2> = Tolerance { rtol: 1e-10, atol: [1e-12, 1e-12] };

#[test]
fn adaptive_methods_are_accurate_on_the_oscillator() {
    for method in ADAPTIVE {
        let mut y = [1.0, 0.0];
        let mut h = 1e-3;
        method(&Oscillator, &mut y, 10.0, &mut h, &TOL, Limits::default()).unwrap();
        assert!((y[0] - 10f64.cos()).abs() < 1e-8 && (y[1] + 10f64.sin()).abs() < 1e-8, "{y:?}");
    }
}

#[test]
fn splitting_the_interval_changes_the_result_within_tolerance() {
    let mut whole = [1.0, 0.0];
    let mut h = 1e-3;
    dopri5(&Oscillator, &mut whole, 10.0, &mut h, &TOL, Limits::default()).unwrap();
    let mut pieces = [1.0, 0.0];
    let mut h = 1e-3;
    for k in 0..1000 {
        // Uneven communication steps that sum to 10.
        let span = if k % 2 == 0 { 0.004 } else { 0.016 };
        dopri5(&Oscillator, &mut pieces, span, &mut h, &TOL, Limits::default()).unwrap();
    }
    assert!((whole[0] - pieces[0]).abs() < 1e-8, "{whole:?} {pieces:?}");
}

fn fixed_error(method: Fixed, n: u32) -> f64 {
    let mut y = [1.0, 0.0];
    method(&Oscillator, &mut y, 2.0, n).unwrap();
    (y[0] - 2f64.cos()).abs() + (y[1] + 2f64.sin()).abs()
}

#[test]
fn fixed_step_methods_have_order_four() {
    for method in FIXED {
        let ratio = fixed_error(method, 20) / fixed_error(method, 40);
        assert!((12.0..20.0).contains(&ratio), "error ratio {ratio} for halving h (order 4 gives 16)");
    }
}

#[test]
fn embedded_estimates_shrink_with_the_order_of_the_methods() {
    // Global error of the adaptive methods scales with the tolerance.
    for method in ADAPTIVE {
        let mut errors = Vec::new();
        for rtol in [1e-6, 1e-9] {
            let mut y = [1.0, 0.0];
            let mut h = 1e-2;
            let tol = Tolerance { rtol, atol: [rtol, rtol] };
            method(&Oscillator, &mut y, 5.0, &mut h, &tol, Limits::default()).unwrap();
            errors.push((y[0] - 5f64.cos()).abs());
        }
        assert!(errors[1] < errors[0] / 50.0, "{errors:?}");
        assert!(errors[1] < 1e-7, "{errors:?}");
    }
}

#[test]
fn rodas_solves_the_stiff_system_in_few_steps_where_dopri5_cannot() {
    let tol = Tolerance { rtol: 1e-8, atol: [1e-10, 1e-10] };
    let mut y = [1.0, 1.0];
    let mut h = 1e-3;
    let stats = rodas4(&Stiff, &mut y, 1.0, &mut h, &tol, Limits::default()).unwrap();
    let exact = stiff_exact(1.0);
    assert!((y[0] - exact[0]).abs() < 1e-8 && y[1].abs() < 1e-10, "{y:?} vs {exact:?}");
    assert!(stats.accepted < 300, "{stats:?}");
    // An explicit method is limited by stability to h < 3.3/1e6.
    let mut y = [1.0, 1.0];
    let mut h = 1e-3;
    let r = dopri5(&Stiff, &mut y, 1.0, &mut h, &tol, Limits { max_steps: 10_000, h_min: 1e-14 });
    assert!(matches!(r, Err(IntegrationError::TooManySteps { .. })), "{r:?}");
}

#[test]
fn fixed_rodas_is_stable_on_the_stiff_system_at_large_steps() {
    let mut y = [1.0, 1.0];
    rodas4_fixed(&Stiff, &mut y, 1.0, 10).unwrap();
    assert!((y[0] - stiff_exact(1.0)[0]).abs() < 1e-4 && y[1].abs() < 1e-6, "{y:?}");
}

/// The oscillator with a third state that stays constant.
struct WithIdle;
impl System<3> for WithIdle {
    fn rhs(&self, y: &[f64; 3]) -> [f64; 3] {
        [y[1], -y[0], 0.0]
    }
    fn jacobian(&self, _: &[f64; 3]) -> SMatrix<f64, 3, 3> {
        SMatrix::<f64, 3, 3>::new(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    }
}

#[test]
fn a_state_with_infinite_atol_leaves_the_steps_exactly_as_without_it() {
    type Three = fn(&WithIdle, &mut [f64; 3], f64, &mut f64, &Tolerance<3>, Limits) -> Result<Stats, IntegrationError>;
    let three: [Three; 2] = [dopri5, rodas4];
    for (two, three) in ADAPTIVE.into_iter().zip(three) {
        let (mut y2, mut h2) = ([1.0, 0.0], 1e-3);
        let s2 = two(&Oscillator, &mut y2, 10.0, &mut h2, &TOL, Limits::default()).unwrap();
        let tol3 = Tolerance { rtol: TOL.rtol, atol: [1e-12, 1e-12, f64::INFINITY] };
        let (mut y3, mut h3) = ([1.0, 0.0, 0.0], 1e-3);
        let s3 = three(&WithIdle, &mut y3, 10.0, &mut h3, &tol3, Limits::default()).unwrap();
        assert_eq!((s2, h2.to_bits(), y2[0].to_bits(), y2[1].to_bits()), (s3, h3.to_bits(), y3[0].to_bits(), y3[1].to_bits()));
        assert_eq!(y3[2], 0.0);
        // With a finite atol the third state counts: the norm is over three.
        let (mut y4, mut h4) = ([1.0, 0.0, 0.0], 1e-3);
        let tol4 = Tolerance { rtol: TOL.rtol, atol: [1e-12; 3] };
        three(&WithIdle, &mut y4, 10.0, &mut h4, &tol4, Limits::default()).unwrap();
        assert_ne!(h4.to_bits(), h2.to_bits());
    }
}
