//! The stiffness of the drive under each mean-pressure choice: an external
//! torque on one joint at the neutral pose, the references held at 0.
//! Computed torque settles every mode at the same M^-1 tau_ext / K_P, so
//! the mean pressure shows only where the position loop has not acted yet,
//! or where it is opened:
//! - early: the deflection EARLY after a step of TAU (the loop's
//!   omega_n = 2 pi 3 rad/s has barely answered), read in the settled run;
//! - pulse: the peak deflection under TAU for PULSE;
//! - static: K = TAU/dq with the pressure references frozen at the step
//!   (`freeze_at`), the joint damping raised to B_FROZEN so that it settles;
//! - settled: the deflection with the loop closed, which K_P sets (reported,
//!   the same in every mode).

use crate::Error;
use cosim::{Setup, Trace};
use signals::{Pulse, Shape};
use std::sync::Arc;

/// The external torque (N m), its instant (s), the early instant after it
/// (s), the pulse's width (s).
pub const TAU: f64 = 5.0;
pub const T_STEP: f64 = 0.5;
pub const EARLY: f64 = 0.05;
pub const PULSE: f64 = 0.02;
/// The fixed mean pressures of mode 2 (Pa).
pub const MEANS: [f64; 4] = [1e5, 2e5, 3e5, 4e5];
/// The joint damping of the frozen runs (N m s/rad; H-SPEC's 0.5 leaves
/// the opened loop ringing for seconds).
pub const B_FROZEN: f64 = 5.0;

/// The mean-pressure choice: mode 1 or mode 2 at a mean pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mean {
    MaxStiffness,
    Fixed(f64),
}

impl Mean {
    pub fn label(self) -> String {
        match self {
            Mean::MaxStiffness => "max. stiffness (mode 1)".into(),
            Mean::Fixed(p) => format!("fixed {} bar (mode 2)", cosim::format::sig(p * 1e-5, 3)),
        }
    }
    /// Every choice of the study, mode 1 first.
    pub fn all() -> Vec<Mean> {
        std::iter::once(Mean::MaxStiffness).chain(MEANS.iter().map(|p| Mean::Fixed(*p))).collect()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    Pulse,
    Static,
    Settled,
}

impl Measure {
    pub const ALL: [Measure; 3] = [Measure::Pulse, Measure::Static, Measure::Settled];
}

/// The traces of one joint and choice, by measure.
pub type Runs = Vec<(Measure, Trace)>;

/// One run's trace (time, q1, q2, p_mean1, p_mean2).
pub fn run(setup: &Setup, joint: usize, mean: Mean, measure: Measure) -> Result<Trace, Error> {
    let mut r = match mean {
        Mean::MaxStiffness => setup.run("stiffness")?.variant("max_stiffness")?,
        Mean::Fixed(p) => setup.run("stiffness")?.variant("fixed_mean")?.set("controller.p_mean", p),
    };
    let (on, off) = if joint == 1 { ("tau_ext1", "tau_ext2") } else { ("tau_ext2", "tau_ext1") };
    r = r.shape(off, Shape::Constant { value: 0.0 }).shape(on, Shape::Step { from: 0.0, to: TAU, t0: T_STEP });
    r = match measure {
        Measure::Pulse => r.signal(on, Arc::new(Pulse { height: TAU, t0: T_STEP, width: PULSE })).stop_time(T_STEP + 0.4),
        Measure::Static => r.set("controller.freeze_at", T_STEP).set("plant.b_j", B_FROZEN).stop_time(T_STEP + 2.5),
        Measure::Settled => r.stop_time(T_STEP + 1.5),
    };
    r.log("plant.q1", "q1").log("plant.q2", "q2").log("controller.p_mean1", "p_mean1").log("controller.p_mean2", "p_mean2").execute()
}

/// One joint, one mean-pressure choice, every measure.
#[derive(Clone, Debug)]
pub struct Stiffness {
    pub joint: usize,
    pub mean: Mean,
    /// The mean pressure of the loaded joint's pair at the step (Pa).
    pub p_mean: f64,
    /// Deflection EARLY after the step (rad).
    pub early: f64,
    /// Peak deflection under the pulse (rad).
    pub pulse_peak: f64,
    /// Static deflection with the position loop opened (rad), the mean of the last 0.5 s.
    pub frozen: f64,
    /// Settled deflection with the position loop closed (rad), the last sample.
    pub settled: f64,
    /// Both joints' angles at the end of the settled run (rad).
    pub settled_q: [f64; 2],
    pub traces: Runs,
}

impl Stiffness {
    /// The three stiffness measures as TAU over the deflection (N m/rad).
    pub fn k_early(&self) -> f64 {
        TAU / self.early
    }
    pub fn k_pulse(&self) -> f64 {
        TAU / self.pulse_peak
    }
    pub fn k_static(&self) -> f64 {
        TAU / self.frozen
    }
}

/// The deflection of `joint` from its value at the step.
fn deflection(trace: &Trace, joint: usize) -> Vec<f64> {
    let q = trace.column(&format!("q{joint}"));
    let k0 = trace.time.partition_point(|&t| t < T_STEP - 1e-9);
    q.iter().map(|v| v - q[k0]).collect()
}

/// Evaluates the three runs of one joint and choice.
pub fn measure(joint: usize, mean: Mean, traces: Runs) -> Result<Stiffness, Error> {
    let get = |m: Measure| traces.iter().find(|(x, _)| *x == m).map(|(_, t)| t).ok_or_else(|| Error::Invalid(format!("no {m:?} run")));
    let pulse_peak = deflection(get(Measure::Pulse)?, joint).iter().fold(0.0f64, |m, v| m.max(*v));
    let frozen_trace = get(Measure::Static)?;
    let d = deflection(frozen_trace, joint);
    let tail = frozen_trace.time.partition_point(|&t| t < frozen_trace.time.last().copied().unwrap_or(0.0) - 0.5);
    let frozen = d[tail..].iter().sum::<f64>() / (d.len() - tail).max(1) as f64;
    let s = get(Measure::Settled)?;
    let d = deflection(s, joint);
    let settled = *d.last().ok_or_else(|| Error::Invalid("an empty run".into()))?;
    let early = d[s.time.partition_point(|&t| t < T_STEP + EARLY - 1e-9)];
    let last = |n: &str| s.column(n).last().copied().unwrap_or(f64::NAN);
    let settled_q = [last("q1"), last("q2")];
    let k0 = s.time.partition_point(|&t| t < T_STEP - 1e-9);
    let p_mean = s.column(&format!("p_mean{joint}"))[k0];
    Ok(Stiffness { joint, mean, p_mean, early, pulse_peak, frozen, settled, settled_q, traces })
}

/// The settled deflection computed torque predicts at the settled pose q:
/// (M(q)^-1 tau_ext)_j / K_P (at rest M K_P e = -tau_ext).
pub fn settled_prediction(joint: usize, k_p: f64, q: [f64; 2]) -> f64 {
    let m = two_link::Dynamics::new(&crate::H.links).mass_matrix(q);
    let mut tau = [0.0; 2];
    tau[joint - 1] = TAU;
    two_link::dynamics::solve(&m, tau)[joint - 1] / k_p
}
