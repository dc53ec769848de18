//! The torque loop's frequency response: a sine on one joint's reference
//! makes a sinusoidal torque demand tau_d (computed torque at rest:
//! tau_d = M (q_ref'' + K_D q_ref' + K_P q_ref)), and the torque of the
//! muscles, r (F_a - F_b), follows it through allocation, pressure loops,
//! valves and air. Clamped joints (the plant's `clamp`) measure it as a
//! torque sensor on a blocked joint would; free joints with the position
//! loop closed. tau/tau_d from sine fits over whole periods after a settling
//! time; the -3 dB bandwidth against the paper's 20 Hz and the valve's 100 Hz.

use crate::Error;
use cosim::metrics::{self, FrequencyPoint};
use cosim::{Setup, Trace};
use signals::Shape;
use two_link::Dynamics;

/// The test frequencies (Hz).
pub const FREQUENCIES: [f64; 12] = [1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 70.0, 100.0];
/// The torque demand's amplitude (N m): small against what the pressure
/// bounds allow (about 80 N m at the neutral pose), so that the loop stays linear.
pub const TAU_AMPLITUDE: f64 = 2.0;
/// Settling before the analysis window (s): free joints, several time
/// constants of the position loop (omega_n = 2 pi 3 rad/s, critically
/// damped); clamped ones, the pressure loops' fill from the plant's 3 bar
/// start to the maximum-stiffness pressures.
pub const SETTLE_FREE: f64 = 0.5;
pub const SETTLE_CLAMPED: f64 = 0.25;
/// A spool time constant small enough to stand for no valve dynamics (s; 1.6 kHz, the FMU's lowest).
pub const IDEAL_SPOOL: f64 = 1e-4;

/// What the joints do during a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Condition {
    /// Both joints clamped at 0, the spool's first-order 100 Hz lag.
    Clamped,
    /// Both joints free, the position loop closed.
    Free,
    /// Clamped, the spool's lag removed (what the paper's controller assumes).
    ClampedIdealValve,
}

impl Condition {
    pub const ALL: [Condition; 3] = [Condition::Clamped, Condition::Free, Condition::ClampedIdealValve];
    pub fn label(self) -> &'static str {
        match self {
            Condition::Clamped => "clamped",
            Condition::Free => "free",
            Condition::ClampedIdealValve => "clamped, ideal valve",
        }
    }
    pub fn key(self) -> &'static str {
        match self {
            Condition::Clamped => "clamped",
            Condition::Free => "free",
            Condition::ClampedIdealValve => "clamped_ideal_valve",
        }
    }
}

/// The analysis window at `f`: whole periods, at least two and 0.2 s.
pub fn window(f: f64) -> f64 {
    (0.2 * f).ceil().max(2.0) / f
}

/// The gains of the computed-torque law, K_P and K_D, from the controller FMU's defaults.
pub fn gains(setup: &Setup) -> Result<(f64, f64), Error> {
    let md = &setup.fmu("controller")?.md;
    let start = |n: &str| {
        md.variable(n).and_then(|v| v.numeric_start()).ok_or_else(|| Error::Invalid(format!("the controller has no start value of `{n}`")))
    };
    let (w, zeta) = (start("omega_n")?, start("zeta")?);
    Ok((w * w, 2.0 * zeta * w))
}

/// The reference amplitude (rad) whose torque demand at rest has
/// TAU_AMPLITUDE at `f` on `joint` (1 or 2).
pub fn amplitude(joint: usize, f: f64, k_p: f64, k_d: f64) -> f64 {
    let m = Dynamics::new(&crate::H.links).mass_matrix([0.0, 0.0]);
    let w = 2.0 * std::f64::consts::PI * f;
    TAU_AMPLITUDE / (m[joint - 1][joint - 1] * (k_p - w * w).hypot(k_d * w))
}

/// One sine run's point of tau_j against tau_d,j.
pub fn point(setup: &Setup, joint: usize, condition: Condition, f: f64) -> Result<FrequencyPoint, Error> {
    let (k_p, k_d) = gains(setup)?;
    let settle = if condition == Condition::Free { SETTLE_FREE } else { SETTLE_CLAMPED };
    let stop = settle + window(f);
    let sine = Shape::Sine { offset: 0.0, amplitude: amplitude(joint, f, k_p, k_d), frequency: f, phase: 0.0 };
    let other = if joint == 1 { "q2_ref" } else { "q1_ref" };
    let mut run = setup
        .run("torque_sine")?
        .variant("max_stiffness")?
        .shape(&format!("q{joint}_ref"), sine)
        .shape(other, Shape::Constant { value: 0.0 })
        .set_value("plant.clamp", cosim::Value::Boolean(condition != Condition::Free))
        .stop_time(stop)
        .log(&format!("controller.tau{joint}_d"), "tau_d")
        .log(&format!("plant.tau{joint}"), "tau");
    if condition == Condition::ClampedIdealValve {
        run = run.set("plant.tau_v", IDEAL_SPOOL);
    }
    let trace: Trace = run.execute()?;
    Ok(metrics::frequency_point(&trace.time, trace.column("tau_d"), trace.column("tau"), f, stop, window(f)))
}

/// A sweep: one joint under one condition over FREQUENCIES.
#[derive(Clone, Debug)]
pub struct Sweep {
    pub joint: usize,
    pub condition: Condition,
    pub points: Vec<FrequencyPoint>,
}

impl Sweep {
    /// The -3 dB bandwidth (Hz) (None: above the highest test frequency).
    pub fn bandwidth(&self) -> Option<f64> {
        metrics::bandwidth(&self.points, 3.0)
    }

    /// The point at a test frequency.
    pub fn at(&self, f: f64) -> Option<&FrequencyPoint> {
        self.points.iter().find(|p| (p.frequency - f).abs() < 1e-9)
    }
}
