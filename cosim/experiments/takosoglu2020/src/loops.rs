//! The closed loops: the paper's black-box loop (the PID on the identified
//! model) and the physical loop (the controller on the pair), each run
//! wired from its declaration; their step metrics, the paper's indices
//! (§3, Table 3), limit cycles, and the detuning that removes a cycle.

use crate::Error;
use cosim::metrics::{self, Indices, Oscillation, StepMetrics};
use cosim::{Setup, Trace};
use signals::Shape;

/// One closed-loop run.
#[derive(Clone, Debug)]
pub struct LoopRun {
    /// The plant's parameter set ("" for the black-box loop).
    pub set: String,
    pub variant: String,
    pub experiment: String,
    /// The controller parameters set on top of the variant's.
    pub gains: Vec<(String, f64)>,
    /// The reference's shape.
    pub shape: Shape,
    pub trace: Trace,
}

/// The window over which a hold is judged for a limit cycle (s), and the
/// half peak-to-peak below which an oscillation does not count (rad):
/// 0.05 deg, ten times the sensor's quantisation of a typical rig.
pub const CYCLE_WINDOW: f64 = 4.0;
pub const CYCLE_THRESHOLD: f64 = 0.05 * std::f64::consts::PI / 180.0;

fn gains_of(gains: &[(String, f64)]) -> Vec<(String, f64)> {
    gains.to_vec()
}

/// The physical loop: `experiment` (step or ramp) with `variant`, the gains
/// set on the controller.
pub fn physical(setup: &Setup, experiment: &str, variant: &str, gains: &[(String, f64)]) -> Result<LoopRun, Error> {
    let mut run = setup.run(experiment)?.variant(variant)?;
    for (name, value) in gains {
        run = run.set(&format!("controller.{name}"), *value);
    }
    let shape = run.shape_of("phi_ref").cloned().ok_or_else(|| Error::Invalid("the experiment shapes no phi_ref".into()))?;
    let trace = run
        .log("phi_ref", "phi_ref")
        .log("plant.phi", "phi")
        .log("plant.phi_m", "phi_m")
        .log("controller.u", "u")
        .log("plant.p1", "p1")
        .log("plant.p2", "p2")
        .execute()?;
    let set = setup.set("plant").map_or(String::new(), |(n, _)| n.clone());
    Ok(LoopRun { set, variant: variant.to_owned(), experiment: experiment.to_owned(), gains: gains_of(gains), shape, trace })
}

/// The black-box loop with `variant` and the gains.
pub fn blackbox(setup: &Setup, variant: &str, gains: &[(String, f64)]) -> Result<LoopRun, Error> {
    let mut run = setup.run("step")?.variant(variant)?;
    for (name, value) in gains {
        run = run.set(&format!("controller.{name}"), *value);
    }
    let shape = run.shape_of("y_ref").cloned().ok_or_else(|| Error::Invalid("the experiment shapes no y_ref".into()))?;
    let trace = run.log("y_ref", "phi_ref").log("plant.y", "phi_m").log("controller.u", "u").execute()?;
    Ok(LoopRun { set: String::new(), variant: variant.to_owned(), experiment: "step".into(), gains: gains_of(gains), shape, trace })
}

impl LoopRun {
    /// The tracking error the controller sees: reference minus measured.
    pub fn error(&self) -> Vec<f64> {
        self.error_of("phi_m")
    }

    /// The reference minus the logged angle `column` (`phi_m` measured,
    /// `phi` the true angle).
    fn error_of(&self, column: &str) -> Vec<f64> {
        self.trace.column("phi_ref").iter().zip(self.trace.column(column)).map(|(r, y)| r - y).collect()
    }

    /// The start of the reference's change (step time or ramp start).
    pub fn t0(&self) -> f64 {
        match self.shape {
            Shape::Step { t0, .. } | Shape::SmoothStep { t0, .. } | Shape::Ramp { t0, .. } => t0,
            _ => 0.0,
        }
    }

    /// The paper's indices from the reference's change on; ISC about the
    /// valve at rest (5 V) for the MPYE.
    pub fn indices(&self, band: f64) -> Indices {
        metrics::indices(&self.trace.time, &self.error(), self.trace.column("u"), 5.0, self.t0(), band, 1.0)
    }

    /// The same indices of the true angle `phi` (the physical loops log it;
    /// the black-box loop has none): what the arm really did, whatever the
    /// sensor showed the controller.
    pub fn true_indices(&self, band: f64) -> Option<Indices> {
        self.trace.get("phi")?;
        Some(metrics::indices(&self.trace.time, &self.error_of("phi"), self.trace.column("u"), 5.0, self.t0(), band, 1.0))
    }

    /// Step metrics of the measured angle (steps only).
    pub fn step_metrics(&self) -> Option<StepMetrics> {
        self.step_metrics_of("phi_m")
    }

    /// Step metrics of the logged angle `column` (`phi_m`, or `phi` where
    /// the run logs the true angle).
    pub fn step_metrics_of(&self, column: &str) -> Option<StepMetrics> {
        let y = self.trace.get(column)?;
        match self.shape {
            Shape::Step { from, to, t0 } => Some(metrics::step_metrics(&self.trace.time, y, from, to, t0, 0.05)),
            _ => None,
        }
    }

    /// The decay ratio of a step response.
    pub fn decay_ratio(&self) -> Option<f64> {
        self.decay_ratio_of("phi_m")
    }

    /// The decay ratio of the logged angle `column`.
    pub fn decay_ratio_of(&self, column: &str) -> Option<f64> {
        let y = self.trace.get(column)?;
        match self.shape {
            Shape::Step { to, t0, .. } => metrics::decay_ratio(&self.trace.time, y, t0, to),
            _ => None,
        }
    }

    /// A limit cycle of the measured angle over the last seconds.
    pub fn cycle(&self) -> Option<Oscillation> {
        metrics::oscillation(&self.trace.time, self.trace.column("phi_m"), CYCLE_WINDOW, CYCLE_THRESHOLD)
    }

    /// Half the peak-to-peak of the measured angle over the last seconds
    /// (the hold's oscillation, cycle or not).
    pub fn hold_amplitude(&self) -> f64 {
        let end = self.trace.time.last().copied().unwrap_or(0.0);
        let s = self.trace.time.partition_point(|&x| x < end - CYCLE_WINDOW);
        let y = &self.trace.column("phi_m")[s..];
        let (lo, hi) = y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        (hi - lo) / 2.0
    }

    /// min and max of the valve command.
    pub fn u_range(&self) -> (f64, f64) {
        self.trace.column("u").iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)))
    }
}

/// The detuning a practitioner finds: kp scaled by 0.9 at a time until the
/// loop holds without a limit cycle (at most 40 times).
#[derive(Clone, Debug)]
pub struct Detuning {
    /// The first factor without a cycle (1 if the gains hold as they are).
    pub factor: Option<f64>,
    /// The cycle at the full gains, if there is one.
    pub cycle: Option<Oscillation>,
    /// The run at the full gains.
    pub first: LoopRun,
    /// The run at the factor found (or the last one tried).
    pub run: LoopRun,
    pub tries: usize,
}

pub fn detune(setup: &Setup, experiment: &str, variant: &str, gains: &[(String, f64)]) -> Result<Detuning, Error> {
    // The proportional gain: kp on the valve voltage, kp_p on the pressure difference.
    let scaled = |f: f64| -> Vec<(String, f64)> {
        gains.iter().map(|(n, v)| (n.clone(), if n == "kp" || n == "kp_p" { v * f } else { *v })).collect()
    };
    let first = physical(setup, experiment, variant, gains)?;
    let cycle = first.cycle();
    if cycle.is_none() {
        return Ok(Detuning { factor: Some(1.0), cycle, run: first.clone(), first, tries: 1 });
    }
    let mut f = 1.0;
    let mut last = first.clone();
    for tries in 2..=41 {
        f *= 0.9;
        last = physical(setup, experiment, variant, &scaled(f))?;
        if last.cycle().is_none() {
            return Ok(Detuning { factor: Some(f), cycle, first, run: last, tries });
        }
    }
    Ok(Detuning { factor: None, cycle, first, run: last, tries: 41 })
}
