//! ODE steppers for small autonomous systems of fixed size, without heap
//! allocation (stack arrays and nalgebra's fixed-size LU).
//!
//! Written here rather than taken from a crate: `ode_solvers` stores the
//! whole trajectory in vectors (allocation in every doStep) and `diffsol` is
//! built for large, heap-allocated systems. A doStep must not allocate and
//! must carry the step-size proposal from one communication step to the next
//! as part of the FMU state; for a dozen states a few hundred lines do that.
//!
//! - [`dopri5`]: Dormand–Prince 5(4), explicit, adaptive (non-stiff sets)
//! - [`rodas4`]: Rosenbrock RODAS 4(3) of Hairer & Wanner, L-stable,
//!   adaptive, with the analytic Jacobian (stiff sets)
//! - [`rk4`] and [`rodas4_fixed`]: fixed step, bounded cost (real time)

#![forbid(unsafe_code)]

mod dopri5;
mod fixed;
mod rodas4;

pub use dopri5::dopri5;
pub use fixed::{rk4, rodas4_fixed};
pub use rodas4::rodas4;

use nalgebra::SMatrix;
use std::fmt;

/// An autonomous system dy/dt = f(y).
pub trait System<const N: usize> {
    fn rhs(&self, y: &[f64; N]) -> [f64; N];
    fn jacobian(&self, y: &[f64; N]) -> SMatrix<f64, N, N>;
    /// Maps a state back into the model's domain after a step (for example
    /// a pressure floor). Returns whether it changed anything.
    fn project(&self, _y: &mut [f64; N]) -> bool {
        false
    }
}

/// Error tolerances: component i is controlled to `atol[i] + rtol·|y_i|`.
/// An infinite `atol[i]` leaves component i out of the error norm (a state
/// that a configuration holds constant), so that a model with such a state
/// steps exactly as the model without it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance<const N: usize> {
    pub rtol: f64,
    pub atol: [f64; N],
}

impl<const N: usize> Tolerance<N> {
    /// Hairer's RMS norm of `err` scaled by the tolerance at y and y_new,
    /// over the components with a finite `atol`.
    fn norm(&self, err: &[f64; N], y: &[f64; N], y_new: &[f64; N]) -> f64 {
        let (mut sum, mut count) = (0.0, 0u32);
        for i in 0..N {
            if self.atol[i].is_finite() {
                let sc = self.atol[i] + self.rtol * y[i].abs().max(y_new[i].abs());
                let e = err[i] / sc;
                sum += e * e;
                count += 1;
            }
        }
        if count == 0 { 0.0 } else { (sum / f64::from(count)).sqrt() }
    }
}

/// Work done by one call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: u32,
    pub rejected: u32,
    pub evaluations: u32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegrationError {
    /// More than the allowed number of steps for one call.
    TooManySteps { t: f64, steps: u32 },
    /// The step size fell below what the time resolution allows.
    StepTooSmall { t: f64, h: f64 },
    /// The state became NaN or infinite.
    NotFinite { t: f64 },
}

impl fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrationError::TooManySteps { t, steps } => {
                write!(f, "the integrator needed more than {steps} steps (at {t} s into the step)")
            }
            IntegrationError::StepTooSmall { t, h } => {
                write!(f, "the integrator step size fell to {h:e} s (at {t} s into the step)")
            }
            IntegrationError::NotFinite { t } => write!(f, "the state became NaN or infinite (at {t} s into the step)"),
        }
    }
}

/// Limits of the adaptive steppers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub max_steps: u32,
    pub h_min: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_steps: 100_000, h_min: 1e-12 }
    }
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// Step-size control shared by the adaptive methods (Hairer's classical
/// controller): grow or shrink by safety·err^(−1/order), within limits;
/// no growth right after a rejection.
struct StepControl {
    exponent: f64,
    max_growth: f64,
    last_rejected: bool,
}

impl StepControl {
    fn new(order: f64, max_growth: f64) -> StepControl {
        StepControl { exponent: -1.0 / order, max_growth, last_rejected: false }
    }

    fn factor(&self, err: f64) -> f64 {
        if err == 0.0 { self.max_growth } else { (0.9 * err.powf(self.exponent)).clamp(0.2, self.max_growth) }
    }

    /// New proposal after an accepted step of `step` (cut short to land on
    /// the end of the interval if `truncated`; such a step says little about
    /// the step the dynamics allow, so it never shrinks the proposal).
    fn accepted(&mut self, err: f64, step: f64, truncated: bool, h: &mut f64) {
        let f = self.factor(err);
        let grown = step * if self.last_rejected { f.min(1.0) } else { f };
        *h = if truncated { grown.max(*h) } else { grown };
        self.last_rejected = false;
    }

    fn rejected(&mut self, err: f64, step: f64, h: &mut f64) {
        *h = step * if err.is_finite() { self.factor(err).min(1.0) } else { 0.2 };
        self.last_rejected = true;
    }
}

/// The next step to try at `t` of `span`: the proposal, or exactly the rest
/// if that would (nearly) reach the end (then `true`). Fails when the step
/// budget is used up or the step has become too small.
fn next_step(stats: &Stats, limits: &Limits, h_proposal: f64, t: f64, span: f64) -> Result<(f64, bool), IntegrationError> {
    if stats.accepted + stats.rejected >= limits.max_steps {
        return Err(IntegrationError::TooManySteps { t, steps: limits.max_steps });
    }
    let remaining = span - t;
    let (h, truncated) = if h_proposal >= remaining * (1.0 - 1e-12) { (remaining, true) } else { (h_proposal, false) };
    if h < limits.h_min {
        return Err(IntegrationError::StepTooSmall { t, h });
    }
    Ok((h, truncated))
}

#[cfg(test)]
mod tests;
