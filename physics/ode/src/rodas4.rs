//! Rosenbrock method RODAS of Hairer & Wanner (Solving ODE II, §IV.7;
//! coefficients of rodas.f, METH = 1): 6 stages, order 4 with an embedded
//! order-3 solution, stiffly accurate and L-stable. One Jacobian and one LU
//! decomposition per step; the Jacobian is kept for a rejected step.

use super::{IntegrationError, Limits, Stats, StepControl, System, Tolerance, all_finite, next_step};
use nalgebra::{Const, DimMin, SMatrix, SVector};

pub(super) const GAMMA: f64 = 0.25;
pub(super) const A: [[f64; 5]; 5] = [
    [1.544, 0.0, 0.0, 0.0, 0.0],
    [0.946_678_528_081_582_6, 0.255_701_169_898_328_4, 0.0, 0.0, 0.0],
    [3.314_825_187_068_521, 2.896_124_015_972_201, 0.998_641_913_997_781_7, 0.0, 0.0],
    [1.221_224_509_226_641, 6.019_134_481_288_629, 12.537_083_329_320_87, -0.687_886_036_105_895, 0.0],
    // Row 6 is row 5 plus k5 (a65 = 1); the solution adds k6.
    [1.221_224_509_226_641, 6.019_134_481_288_629, 12.537_083_329_320_87, -0.687_886_036_105_895, 1.0],
];
pub(super) const C: [[f64; 5]; 5] = [
    [-5.6688, 0.0, 0.0, 0.0, 0.0],
    [-2.430_093_356_833_875, -0.206_359_915_709_191_5, 0.0, 0.0, 0.0],
    [-0.107_352_905_815_137_5, -9.594_562_251_023_355, -20.470_286_148_096_16, 0.0, 0.0],
    [7.496_443_313_967_647, -10.246_804_314_643_52, -33.999_903_528_199_05, 11.708_908_932_061_6, 0.0],
    [8.083_246_795_921_522, -7.981_132_988_064_893, -31.521_594_328_743_71, 16.319_305_431_231_36, -6.058_818_238_834_054],
];

/// One RODAS step of size h from y with Jacobian j: the new state and the
/// error estimate (k6), or `None` if the iteration matrix is singular.
pub(super) fn step<S: System<N>, const N: usize>(
    sys: &S,
    y: &[f64; N],
    f0: &[f64; N],
    j: &SMatrix<f64, N, N>,
    h: f64,
) -> Option<([f64; N], [f64; N])>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let e = SMatrix::<f64, N, N>::identity() * (1.0 / (h * GAMMA)) - j;
    let lu = e.lu();
    let mut k = [[0.0; N]; 6];
    for s in 0..6 {
        // Stage argument: y + Σ a_sj k_j.
        let mut arg = *y;
        let f = if s == 0 {
            *f0
        } else {
            for (jj, kj) in k.iter().enumerate().take(s) {
                for i in 0..N {
                    arg[i] += A[s - 1][jj] * kj[i];
                }
            }
            sys.rhs(&arg)
        };
        let mut rhs = SVector::<f64, N>::from(f);
        if s > 0 {
            for (jj, kj) in k.iter().enumerate().take(s) {
                let c = C[s - 1][jj] / h;
                for i in 0..N {
                    rhs[i] += c * kj[i];
                }
            }
        }
        if !lu.solve_mut(&mut rhs) {
            return None;
        }
        k[s] = rhs.into();
    }
    let mut y_new = *y;
    for i in 0..N {
        let mut v = y_new[i];
        for (jj, kj) in k.iter().enumerate().take(5) {
            v += A[4][jj] * kj[i];
        }
        y_new[i] = v + k[5][i];
    }
    Some((y_new, k[5]))
}

/// Integrates `y` over `span` seconds. `h` is the step proposal, updated for
/// the next call.
pub fn rodas4<S: System<N>, const N: usize>(
    sys: &S,
    y: &mut [f64; N],
    span: f64,
    h: &mut f64,
    tol: &Tolerance<N>,
    limits: Limits,
) -> Result<Stats, IntegrationError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let mut stats = Stats::default();
    let mut t = 0.0;
    let mut control = StepControl::new(4.0, 6.0);
    let mut f0 = sys.rhs(y);
    let mut jac = sys.jacobian(y);
    stats.evaluations += 1;
    while t < span {
        let (h_step, truncated) = next_step(&stats, &limits, *h, t, span)?;
        stats.evaluations += 5;
        let Some((y_new, err)) = step(sys, y, &f0, &jac, h_step) else {
            stats.rejected += 1;
            control.rejected(f64::INFINITY, h_step, h);
            continue;
        };
        let e = tol.norm(&err, y, &y_new);
        if e <= 1.0 && all_finite(&y_new) {
            t = if truncated { span } else { t + h_step };
            *y = y_new;
            sys.project(y);
            stats.accepted += 1;
            control.accepted(e, h_step, truncated, h);
            if t < span {
                f0 = sys.rhs(y);
                jac = sys.jacobian(y);
                stats.evaluations += 1;
            }
        } else {
            stats.rejected += 1;
            control.rejected(e, h_step, h);
        }
    }
    Ok(stats)
}
