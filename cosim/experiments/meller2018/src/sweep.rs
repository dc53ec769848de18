//! Meller 2018 as a sweep's system (`cosim::sweep::Evaluator`): at each
//! point, for each chosen controller, the suite's Eq. 9 step (20 s) and its
//! 1 Hz sine (40 s) with the point's parameters set (or one of the two),
//! measured by the suite's own metrics (`suite::RunResult`, on
//! `cosim::metrics`).

use crate::Error;
use crate::suite::{self, Test};
use cosim::Setup;
use cosim::sweep::Evaluator;

/// The metrics per controller: (name, unit); the first three from the
/// step, the others from the 1 Hz sine.
pub const METRICS: [(&str, &str); 6] =
    [("rise", "s"), ("settling", "s"), ("overshoot", "%"), ("magnitude_1Hz", "dB"), ("phase_1Hz", "deg"), ("rms_1Hz", "rad")];
const STEP_METRICS: usize = 3;

pub struct MellerSweep<'a> {
    pub setup: &'a Setup,
    /// Keys of the declaration's variants.
    pub controllers: Vec<String>,
    /// Controller gains set on every run (empty: the FMU's defaults).
    pub gains: Vec<(String, f64)>,
    /// Which experiments each controller runs.
    pub step: bool,
    pub sine: bool,
}

impl<'a> MellerSweep<'a> {
    pub fn new(setup: &'a Setup, controllers: Vec<String>, gains: Vec<(String, f64)>) -> Result<MellerSweep<'a>, Error> {
        if controllers.is_empty() {
            return Err(Error::Invalid("--controllers: name at least one (pi, piff, pipff)".into()));
        }
        for c in &controllers {
            setup.spec.variant(c).map_err(|e| Error::Invalid(format!("--controllers {c}: {e}")))?;
        }
        Ok(MellerSweep { setup, controllers, gains, step: true, sine: true })
    }

    /// Only some experiments: `step`, `sine1` (comma-separated).
    pub fn experiments(mut self, list: &[String]) -> Result<Self, Error> {
        if list.is_empty() {
            return Err(Error::Invalid("--experiments: name at least one of step, sine1".into()));
        }
        for e in list {
            if !matches!(e.as_str(), "step" | "sine1") {
                return Err(Error::Invalid(format!("--experiments {e}: no such experiment (step: the Eq. 9 step, sine1: the 1 Hz sine)")));
            }
        }
        self.step = list.iter().any(|e| e == "step");
        self.sine = list.iter().any(|e| e == "sine1");
        Ok(self)
    }

    /// The experiments each controller runs at a point, in the table's
    /// order: the Eq. 9 step, then the 1 Hz sine.
    pub fn tests(&self) -> Vec<Test> {
        [(self.step, Test::Step), (self.sine, Test::Sine(1.0))].into_iter().filter(|(on, _)| *on).map(|(_, t)| t).collect()
    }

    /// Every setting of a point's runs: the gains, then the point's
    /// parameters (instance.variable, SI).
    pub fn settings(&self, parameters: &[(String, f64)]) -> Vec<(String, f64)> {
        let mut settings: Vec<(String, f64)> = self.gains.iter().map(|(n, v)| (format!("controller.{n}"), *v)).collect();
        settings.extend(parameters.iter().cloned());
        settings
    }

    fn metrics(&self) -> impl Iterator<Item = &(&'static str, &'static str)> {
        let (step, sine) = (self.step, self.sine);
        METRICS.iter().enumerate().filter(move |(k, _)| if *k < STEP_METRICS { step } else { sine }).map(|(_, m)| m)
    }
}

impl Evaluator for MellerSweep<'_> {
    fn fmus(&self) -> Vec<(String, String)> {
        self.setup.fmu_digests()
    }

    fn outputs(&self) -> Vec<(String, String)> {
        self.controllers.iter().flat_map(|c| self.metrics().map(move |(m, u)| (format!("{c}.{m}"), (*u).to_owned()))).collect()
    }

    fn evaluate(&self, parameters: &[(String, f64)]) -> Result<Vec<f64>, cosim::Error> {
        let settings = self.settings(parameters);
        let mut out = Vec::new();
        let nan = f64::NAN;
        for c in &self.controllers {
            for test in self.tests() {
                let what = if test == Test::Step { "step" } else { "sine 1 Hz" };
                let run = suite::run_with(self.setup, c, test, &settings, None, 1).map_err(|e| e.within(format!("{c} {what}")))?;
                if test == Test::Step {
                    let m = run.step_metrics();
                    out.extend([m.rise.unwrap_or(nan), m.settling.unwrap_or(nan), m.overshoot]);
                } else {
                    let f = run.frequency_point().ok_or_else(|| cosim::Error::Invalid("a sine without a frequency point".into()))?;
                    out.extend([f.magnitude_db, f.phase_deg, f.rms_error]);
                }
            }
        }
        Ok(out)
    }

    fn describe(&self) -> String {
        let set = self.setup.set("plant").map_or("defaults".to_owned(), |(n, _)| n.clone());
        let gains: Vec<String> = self.gains.iter().map(|(n, v)| format!("{n}={v:?}")).collect();
        format!(
            "{} (systems/meller2018.toml), plant set {set}, controllers {}, {}, gains [{}]",
            self.setup.spec.name,
            self.controllers.join(","),
            match (self.step, self.sine) {
                (true, true) => "Eq. 9 step 20 s and 1 Hz sine 40 s",
                (true, false) => "Eq. 9 step 20 s",
                _ => "1 Hz sine 40 s",
            },
            gains.join(",")
        )
    }

    fn parameter_unit(&self, path: &str) -> Result<String, cosim::Error> {
        let (_, v) = self.setup.parameter(path)?;
        Ok(v.unit().unwrap_or("").to_owned())
    }

    fn to_si(&self, path: &str, value: f64, unit: &str) -> Result<f64, cosim::Error> {
        let (md, v) = self.setup.parameter(path)?;
        md.to_si(v, value, unit).map_err(cosim::Error::Invalid)
    }
}
