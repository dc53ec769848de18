//! Fixed-step integration with a bounded cost: n equal substeps.

use super::rodas4;
use super::{IntegrationError, Stats, System};
use nalgebra::{Const, DimMin};

/// Classical RK4 with `n` equal substeps over `span`.
pub fn rk4<S: System<N>, const N: usize>(sys: &S, y: &mut [f64; N], span: f64, n: u32) -> Result<Stats, IntegrationError> {
    let h = span / n as f64;
    let add = |y: &[f64; N], c: f64, k: &[f64; N]| {
        let mut o = *y;
        for i in 0..N {
            o[i] += c * k[i];
        }
        o
    };
    for _ in 0..n {
        let k1 = sys.rhs(y);
        let k2 = sys.rhs(&add(y, 0.5 * h, &k1));
        let k3 = sys.rhs(&add(y, 0.5 * h, &k2));
        let k4 = sys.rhs(&add(y, h, &k3));
        for i in 0..N {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        sys.project(y);
    }
    if !y.iter().all(|v| v.is_finite()) {
        return Err(IntegrationError::NotFinite { t: span });
    }
    Ok(Stats { accepted: n, rejected: 0, evaluations: 4 * n })
}

/// RODAS with `n` equal substeps and no error control: L-stable, so it
/// stays stable on stiff sets at any substep size.
pub fn rodas4_fixed<S: System<N>, const N: usize>(sys: &S, y: &mut [f64; N], span: f64, n: u32) -> Result<Stats, IntegrationError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let h = span / n as f64;
    for k in 0..n {
        let f0 = sys.rhs(y);
        let jac = sys.jacobian(y);
        match rodas4::step(sys, y, &f0, &jac, h) {
            Some((y_new, _)) => *y = y_new,
            None => return Err(IntegrationError::NotFinite { t: k as f64 * h }),
        }
        sys.project(y);
    }
    if !y.iter().all(|v| v.is_finite()) {
        return Err(IntegrationError::NotFinite { t: span });
    }
    Ok(Stats { accepted: n, rejected: 0, evaluations: 6 * n })
}
