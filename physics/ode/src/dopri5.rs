//! Dormand–Prince 5(4) with FSAL and the classical step-size controller
//! (Hairer, Nørsett, Wanner, Solving ODE I, §II.4–5).

use super::{IntegrationError, Limits, Stats, StepControl, System, Tolerance, all_finite, next_step};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

// The stage times are implied by the coefficients for an autonomous system;
// they document the tableau.
const _: [f64; 4] = [C2, C3, C4, C5];

fn combine<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (c, k) in terms {
        for i in 0..N {
            out[i] += h * c * k[i];
        }
    }
    out
}

/// Integrates `y` over `span` seconds. `h` is the step proposal, updated for
/// the next call.
pub fn dopri5<S: System<N>, const N: usize>(
    sys: &S,
    y: &mut [f64; N],
    span: f64,
    h: &mut f64,
    tol: &Tolerance<N>,
    limits: Limits,
) -> Result<Stats, IntegrationError> {
    let mut stats = Stats::default();
    let mut t = 0.0;
    let mut k1 = sys.rhs(y);
    stats.evaluations += 1;
    let mut control = StepControl::new(5.0, 10.0);
    while t < span {
        let (step, truncated) = next_step(&stats, &limits, *h, t, span)?;
        let k2 = sys.rhs(&combine(y, step, &[(A21, &k1)]));
        let k3 = sys.rhs(&combine(y, step, &[(A31, &k1), (A32, &k2)]));
        let k4 = sys.rhs(&combine(y, step, &[(A41, &k1), (A42, &k2), (A43, &k3)]));
        let k5 = sys.rhs(&combine(y, step, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]));
        let k6 = sys.rhs(&combine(y, step, &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)]));
        let y_new = combine(y, step, &[(B1, &k1), (B3, &k3), (B4, &k4), (B5, &k5), (B6, &k6)]);
        let k7 = sys.rhs(&y_new);
        stats.evaluations += 6;
        let mut err = [0.0; N];
        for i in 0..N {
            err[i] = step * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        }
        let e = tol.norm(&err, y, &y_new);
        if e <= 1.0 && all_finite(&y_new) {
            t = if truncated { span } else { t + step };
            *y = y_new;
            k1 = k7;
            if sys.project(y) {
                k1 = sys.rhs(y);
                stats.evaluations += 1;
            }
            stats.accepted += 1;
            control.accepted(e, step, truncated, h);
        } else {
            stats.rejected += 1;
            control.rejected(e, step, h);
        }
    }
    if !all_finite(y) {
        return Err(IntegrationError::NotFinite { t: span });
    }
    Ok(stats)
}
