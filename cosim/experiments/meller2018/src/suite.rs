//! The Meller 2018 experiment suite on the two packaged FMUs: the Eq. 9
//! step, the sines of 1/8 … 1 Hz and the load-torque step (Table 2's
//! disturbance rejection), for the three controllers. The runs
//! are wired from the system declaration; this module only says which
//! runs, what to log, and how to measure them (metrics of `cosim`).

use crate::Error;
use cosim::metrics::{self, FrequencyPoint, StepMetrics};
use cosim::{Setup, Trace};
use signals::Shape;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Test {
    /// Eq. 9 smooth step (the declaration's `step` experiment), 20 s.
    Step,
    /// The `sine` experiment at this frequency, 40 s.
    Sine(f64),
    /// The `disturbance` experiment: holding −10°, a load-torque step, 20 s.
    Disturbance,
}

/// The band the arm must return to after the load step: 0.1°, three
/// encoder counts.
pub const RECOVERY_BAND: f64 = 0.1 * std::f64::consts::PI / 180.0;

/// How a controller rejects the load step, measured on the true angle
/// from the step's centre t0 on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rejection {
    /// The largest |θ − θ_ref|, rad.
    pub peak: f64,
    /// ∫|θ − θ_ref| dt, rad s.
    pub iae: f64,
    /// Time from t0 after which |θ − θ_ref| stays within [`RECOVERY_BAND`]
    /// (None: not within the run).
    pub recovery: Option<f64>,
}

/// The analysis window of a sine test: the last 16 s (whole periods of
/// every test frequency).
pub const WINDOW: f64 = 16.0;

impl Test {
    pub fn experiment(self) -> &'static str {
        match self {
            Test::Step => "step",
            Test::Sine(_) => "sine",
            Test::Disturbance => "disturbance",
        }
    }
    pub fn key(self) -> String {
        match self {
            Test::Step => "step".into(),
            Test::Sine(f) => format!("sine_{f}Hz"),
            Test::Disturbance => "disturbance".into(),
        }
    }
}

/// One closed-loop run and its metrics.
pub struct RunResult {
    /// The controller: the key of a variant of the declaration.
    pub controller: String,
    pub test: Test,
    /// The run's reference shape and duration.
    pub shape: Shape,
    pub duration: f64,
    /// The centre of the load step (the disturbance experiment).
    pub load_t0: Option<f64>,
    pub trace: Trace,
}

impl RunResult {
    /// The time of the step (its centre).
    pub fn step_t0(&self) -> f64 {
        match self.shape {
            Shape::SmoothStep { t0, .. } => t0,
            _ => 0.0,
        }
    }
    pub fn step_metrics(&self) -> StepMetrics {
        let Shape::SmoothStep { from, to, t0, .. } = self.shape else {
            panic!("step metrics of a run without a step");
        };
        metrics::step_metrics(&self.trace.time, self.trace.column("theta"), from, to, t0, 0.05)
    }
    /// How far the first swing of the step response gets, in % of the
    /// step: the first local maximum of the true angle after t0 past half
    /// the step. Below 100 % the 0-100 % rise time is reached on a later
    /// swing, and a match of that rise time with the paper's says little.
    pub fn first_swing_peak(&self) -> Option<f64> {
        let Shape::SmoothStep { from, to, t0, .. } = self.shape else {
            return None;
        };
        let (t, y) = (&self.trace.time, self.trace.column("theta"));
        let s = t.partition_point(|&x| x < t0);
        let frac = |v: f64| (v - from) / (to - from);
        (s.max(1)..y.len().saturating_sub(1)).find(|&k| frac(y[k]) > 0.5 && y[k] >= y[k - 1] && y[k] > y[k + 1]).map(|k| 100.0 * frac(y[k]))
    }

    pub fn frequency_point(&self) -> Option<FrequencyPoint> {
        match self.test {
            Test::Sine(f) => Some(metrics::frequency_point(
                &self.trace.time,
                self.trace.column("theta_ref"),
                self.trace.column("theta"),
                f,
                self.duration,
                WINDOW,
            )),
            Test::Step | Test::Disturbance => None,
        }
    }
    /// max |u_v| from `from` on.
    pub fn max_u_from(&self, from: f64) -> f64 {
        metrics::max_abs_from(&self.trace.time, self.trace.column("u_v"), from)
    }
    /// The load-step rejection (the disturbance experiment only).
    pub fn rejection(&self) -> Option<Rejection> {
        let t0 = self.load_t0?;
        let t = &self.trace.time;
        let e: Vec<f64> = self.trace.column("theta").iter().zip(self.trace.column("theta_ref")).map(|(y, r)| y - r).collect();
        let u = self.trace.column("u_v");
        let ix = metrics::indices(t, &e, u, 0.0, t0, RECOVERY_BAND, 1.0);
        Some(Rejection { peak: metrics::max_abs_from(t, &e, t0), iae: ix.iae, recovery: ix.settling })
    }
    /// max |u_v| over the analysis window (sines) or after t0 (step).
    pub fn max_u(&self) -> f64 {
        let from = match self.shape {
            Shape::SmoothStep { t0, .. } => t0,
            _ => self.duration - WINDOW,
        };
        metrics::max_abs_from(&self.trace.time, self.trace.column("u_v"), from)
    }
}

/// The closed loop for the whole duration of the test, logged every step.
pub fn run(setup: &Setup, controller: &str, test: Test, gains: &[(String, f64)]) -> Result<RunResult, Error> {
    run_for(setup, controller, test, gains, None, 1)
}

/// As [`run`], for `duration` seconds (default: the experiment's), logging
/// every `every`-th step.
pub fn run_for(
    setup: &Setup,
    controller: &str,
    test: Test,
    gains: &[(String, f64)],
    duration: Option<f64>,
    every: usize,
) -> Result<RunResult, Error> {
    let settings: Vec<(String, f64)> = gains.iter().map(|(n, v)| (format!("controller.{n}"), *v)).collect();
    run_with(setup, controller, test, &settings, duration, every)
}

/// As [`run_for`], with any parameters set (`instance.variable`, SI) on
/// top of the set, the experiment and the variant: a sweep's point.
pub fn run_with(
    setup: &Setup,
    controller: &str,
    test: Test,
    settings: &[(String, f64)],
    duration: Option<f64>,
    every: usize,
) -> Result<RunResult, Error> {
    let (run, shape, duration) = prepare(setup, controller, test, settings, duration, every)?;
    let load_t0 = match (test, run.shape_of("tau_load")) {
        (Test::Disturbance, Some(&Shape::SmoothStep { t0, .. })) => Some(t0),
        (Test::Disturbance, _) => return Err(Error::Invalid("the disturbance experiment must shape tau_load as a smooth step".into())),
        _ => None,
    };
    let trace = run.execute()?;
    Ok(RunResult { controller: controller.to_owned(), test, shape, duration, load_t0, trace })
}

/// The run of [`run_with`], configured and not yet executed (a benchmark
/// steps its system bare), with the reference's shape and the duration.
pub fn prepare<'a>(
    setup: &'a Setup,
    controller: &str,
    test: Test,
    settings: &[(String, f64)],
    duration: Option<f64>,
    every: usize,
) -> Result<(cosim::Run<'a>, Shape, f64), Error> {
    let mut run = setup.run(test.experiment())?.variant(controller)?;
    if let Test::Sine(f) = test {
        let Some(&Shape::Sine { offset, amplitude, phase, .. }) = run.shape_of("theta_ref") else {
            return Err(Error::Invalid("the sine experiment must shape theta_ref as a sine".into()));
        };
        run = run.shape("theta_ref", Shape::Sine { offset, amplitude, frequency: f, phase });
    }
    for (path, value) in settings {
        run = run.set(path, *value);
    }
    let shape = run.shape_of("theta_ref").cloned().ok_or_else(|| Error::Invalid("no theta_ref signal".into()))?;
    let duration = duration.unwrap_or(setup.spec.experiment(test.experiment())?.stop_time);
    let run = run
        .stop_time(duration)
        .log_every(every)
        .log("theta_ref", "theta_ref")
        .log("plant.theta", "theta")
        .log("controller.u_v", "u_v")
        .log("controller.u_ff", "u_ff")
        .log("controller.p_ref", "p_ref")
        .log("plant.p_m", "p_m");
    let run = if test == Test::Disturbance { run.log("tau_load", "tau_load") } else { run };
    Ok((run, shape, duration))
}

/// Runs every (controller, test) pair on `threads` threads, in a fixed
/// order of results. `progress(done, name)` is called after each run.
pub fn suite(
    setup: &Setup,
    controllers: &[String],
    tests: &[Test],
    gains: &[(String, f64)],
    threads: usize,
    progress: &(dyn Fn(usize, &str) + Sync),
) -> Result<Vec<RunResult>, Error> {
    let jobs: Vec<(&str, Test)> = controllers.iter().flat_map(|c| tests.iter().map(move |&t| (c.as_str(), t))).collect();
    let results = cosim::parallel::map(&jobs, threads, &|&(c, t)| run(setup, c, t, gains), &|done, &(c, t), _| {
        progress(done, &format!("{c} {}", t.key()))
    });
    results.into_iter().collect()
}

/// The frequencies of the paper: 1/8 … 1 Hz in steps of 1/8 Hz.
pub fn paper_frequencies() -> Vec<f64> {
    (1..=8).map(|k| k as f64 / 8.0).collect()
}
