//! The Meller 2018 experiment suite on the two packaged FMUs: the Eq. 9
//! step and the sines of 1/8 … 1 Hz, for the three controllers.

use crate::fmu::Fmu;
use crate::metrics::{self, FrequencyPoint, StepMetrics};
use crate::signals::{Signal, Sine, SmoothStep};
use crate::ssv::{self, ParameterValue};
use crate::system::{System, Trace};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The paper's three control laws (the controller FMU's `mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Controller {
    Pi,
    PiFf,
    PiPFf,
}

impl Controller {
    pub const ALL: [Controller; 3] = [Controller::Pi, Controller::PiFf, Controller::PiPFf];
    pub fn mode(self) -> i32 {
        match self {
            Controller::Pi => 1,
            Controller::PiFf => 2,
            Controller::PiPFf => 3,
        }
    }
    pub fn label(self) -> &'static str {
        match self {
            Controller::Pi => "PI",
            Controller::PiFf => "PI+FF",
            Controller::PiPFf => "PI-P+FF",
        }
    }
    pub fn key(self) -> &'static str {
        match self {
            Controller::Pi => "pi",
            Controller::PiFf => "piff",
            Controller::PiPFf => "pipff",
        }
    }
    pub fn index(self) -> usize {
        self.mode() as usize - 1
    }
    pub fn parse(s: &str) -> Result<Controller, String> {
        Controller::ALL.into_iter().find(|c| c.key() == s).ok_or(format!("unknown controller `{s}` (pi, piff, pipff)"))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Test {
    /// Eq. 9 smooth step, 20 s.
    Step,
    /// 10° peak-to-peak sine around −10° at this frequency, 40 s.
    Sine(f64),
}

impl Test {
    pub fn duration(self) -> f64 {
        match self {
            Test::Step => 20.0,
            Test::Sine(_) => 40.0,
        }
    }
    pub fn reference(self) -> Arc<dyn Signal> {
        match self {
            Test::Step => Arc::new(SmoothStep::meller_eq9()),
            Test::Sine(f) => Arc::new(Sine { offset: -10f64.to_radians(), amplitude: 5f64.to_radians(), frequency: f }),
        }
    }
    pub fn key(self) -> String {
        match self {
            Test::Step => "step".into(),
            Test::Sine(f) => format!("sine_{f}Hz"),
        }
    }
}

/// The two FMUs, loaded once, and the parameters to apply.
pub struct Setup {
    pub controller: Fmu,
    pub plant: Fmu,
    /// Plant parameters (from an .ssv file), SI.
    pub plant_parameters: Vec<(String, ParameterValue)>,
    /// Controller parameters, SI.
    pub controller_parameters: Vec<(String, f64)>,
    pub step_size: f64,
}

impl Setup {
    /// Loads dist/MuscleArmController.fmu and dist/HydraulicMuscleArm.fmu
    /// and the plant parameter set `set` (M-CAL or M-STIFF) from dist/.
    pub fn load(dist: &Path, set: &str) -> Result<Setup, String> {
        let controller = Fmu::load(&dist.join("MuscleArmController.fmu"))?;
        let plant = Fmu::load(&dist.join("HydraulicMuscleArm.fmu"))?;
        let ssv_path = dist.join(format!("HydraulicMuscleArm.{set}.ssv"));
        let text = std::fs::read_to_string(&ssv_path).map_err(|e| format!("{}: {e}", ssv_path.display()))?;
        Ok(Setup { controller, plant, plant_parameters: ssv::read(&text)?, controller_parameters: Vec::new(), step_size: 1e-3 })
    }
}

/// One closed-loop run and its metrics.
pub struct RunResult {
    pub controller: Controller,
    pub test: Test,
    pub trace: Trace,
}

impl RunResult {
    pub fn step_metrics(&self) -> StepMetrics {
        let s = SmoothStep::meller_eq9();
        metrics::step_metrics(&self.trace.time, self.trace.column("theta"), s.from, s.to, s.t0, 0.05)
    }
    pub fn frequency_point(&self) -> Option<FrequencyPoint> {
        match self.test {
            Test::Sine(f) => Some(metrics::frequency_point(
                &self.trace.time,
                self.trace.column("theta_ref"),
                self.trace.column("theta"),
                f,
                self.test.duration(),
            )),
            Test::Step => None,
        }
    }
    /// max |u_v| over the analysis window (sines) or after t0 (step).
    pub fn max_u(&self) -> f64 {
        let from = match self.test {
            Test::Step => 5.0,
            Test::Sine(_) => self.test.duration() - 16.0,
        };
        metrics::max_abs_from(&self.trace.time, self.trace.column("u_v"), from)
    }
}

/// The closed loop: controller first, then plant (see `system`).
pub fn run(setup: &Setup, controller: Controller, test: Test) -> Result<RunResult, String> {
    run_for(setup, controller, test, test.duration(), 1)
}

/// As `run`, for `duration` seconds, logging every `every`-th step.
pub fn run_for(setup: &Setup, controller: Controller, test: Test, duration: f64, every: usize) -> Result<RunResult, String> {
    let reference = test.reference();
    let mut sys = System::new();
    sys.add("controller", &setup.controller)?;
    sys.add("plant", &setup.plant)?;
    for (name, value) in &setup.plant_parameters {
        match value {
            ParameterValue::Real(v) => sys.parameter(&format!("plant.{name}"), *v, "")?,
            ParameterValue::Integer(v) => sys.parameter(&format!("plant.{name}"), *v as f64, "")?,
        }
    }
    // The arm starts at rest where the reference starts (bumpless).
    sys.parameter("plant.theta_start", reference.value(0.0), "")?;
    sys.parameter("controller.mode", controller.mode() as f64, "")?;
    for (name, value) in &setup.controller_parameters {
        sys.parameter(&format!("controller.{name}"), *value, "")?;
    }
    sys.drive("controller.theta_ref", Arc::clone(&reference), false)?;
    sys.drive("controller.theta_ref_der", Arc::clone(&reference), true)?;
    sys.connect("plant.theta_enc", "controller.theta")?;
    sys.connect("plant.p_m", "controller.p_m")?;
    sys.connect("controller.u_v", "plant.u_v")?;
    sys.log_signal(reference, "theta_ref");
    sys.log("plant.theta", "theta")?;
    sys.log("controller.u_v", "u_v")?;
    sys.log("controller.u_ff", "u_ff")?;
    sys.log("controller.p_ref", "p_ref")?;
    sys.log("plant.p_m", "p_m")?;
    let trace = sys.run_logging_every(0.0, duration, setup.step_size, every)?;
    Ok(RunResult { controller, test, trace })
}

/// Runs every (controller, test) pair on `threads` threads, in a fixed
/// order of results. `progress(done, total)` is called after each run.
pub fn suite(
    setup: &Setup,
    controllers: &[Controller],
    tests: &[Test],
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<RunResult>, String> {
    let jobs: Vec<(Controller, Test)> =
        controllers.iter().flat_map(|&c| tests.iter().map(move |&t| (c, t))).collect();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<RunResult, String>>>> =
        jobs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(c, t)) = jobs.get(i) else { break };
                    let r = run(setup, c, t);
                    if let Ok(mut slot) = results[i].lock() {
                        *slot = Some(r);
                    }
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1, jobs.len());
                }
            });
        }
    });
    results
        .into_iter()
        .map(|m| m.into_inner().map_err(|_| "a worker thread panicked".to_string())?.ok_or("a run did not finish".to_string())?)
        .collect()
}

/// The frequencies of the paper: 1/8 … 1 Hz in steps of 1/8 Hz.
pub fn paper_frequencies() -> Vec<f64> {
    (1..=8).map(|k| k as f64 / 8.0).collect()
}
