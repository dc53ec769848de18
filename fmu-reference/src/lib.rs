//! MellerReference: the reference signals of MODEL_SPEC.md §2.5 as an FMU,
//! so that any master (libcosim, Ecos, SSP tools, FMU containers) can run
//! the paper's experiments with no signal generator of its own. Outputs the
//! reference angle and its analytic derivative at the communication points.

use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, SnapshotError, StateReader, StateWriter, Values, Variable, Vr};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

pub const THETA_REF: Vr = 0;
pub const THETA_REF_DER: Vr = 1;
pub const SHAPE: Vr = 2;
pub const OFFSET: Vr = 3;
pub const AMPLITUDE: Vr = 4;
pub const T0: Vr = 5;
pub const TAU: Vr = 6;
pub const FREQUENCY: Vr = 7;

pub const SHAPE_SMOOTH_STEP: i32 = 1;
pub const SHAPE_SINE: i32 = 2;

pub static VARIABLES: [Variable; 8] = [
    Variable::real(THETA_REF, "theta_ref").output().unit("rad").display("deg").describe("Reference angle"),
    Variable::real(THETA_REF_DER, "theta_ref_der")
        .output()
        .unit("rad/s")
        .display("deg/s")
        .describe("Time derivative of the reference angle (analytic)"),
    Variable::integer(SHAPE, "shape")
        .parameter(1.0)
        .range(1.0, 2.0)
        .describe("1 = smooth step offset + amplitude (1 + tanh((t - t0)/tau))/2 (Eq. 9), 2 = sine offset + amplitude sin(2 pi f t)")
        .source("[S0 Eq. 9, 5.1-5.2], spec 2.5"),
    Variable::real(OFFSET, "offset")
        .parameter(-15.0 * DEG)
        .unit("rad")
        .display("deg")
        .describe("Start of the step, or centre of the sine")
        .source("spec 2.5: -15 deg (step), -10 deg (sines)"),
    Variable::real(AMPLITUDE, "amplitude")
        .parameter(10.0 * DEG)
        .unit("rad")
        .display("deg")
        .describe("Height of the step, or amplitude of the sine")
        .source("spec 2.5: 10 deg (step), 5 deg (sines)"),
    Variable::real(T0, "t0").parameter(5.0).unit("s").describe("Centre of the smooth step").source("spec 2.5"),
    Variable::real(TAU, "tau").parameter(0.04).min(1e-6).unit("s").describe("Time scale of the smooth step").source("spec 2.5"),
    Variable::real(FREQUENCY, "frequency").parameter(0.25).min(0.0).unit("Hz").describe("Frequency of the sine").source("spec 2.5"),
];

pub const INFO: ModelInfo = ModelInfo {
    model_identifier: "MellerReference",
    description: "Reference signals of Meller et al. 2018: the Eq. 9 smooth step and sines, with their derivative",
    author: "McKibben muscle FMUs",
    variables: &VARIABLES,
    default_start_time: 0.0,
    default_stop_time: 20.0,
    default_step_size: 1e-3,
    can_interpolate_inputs: false,
    outputs_depend_on_inputs: false,
};

/// The signal, derived from the (fixed) parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    shape: i32,
    offset: f64,
    amplitude: f64,
    t0: f64,
    tau: f64,
    frequency: f64,
}

impl Reference {
    fn from(v: &Values) -> Reference {
        Reference {
            shape: v.integer(SHAPE),
            offset: v.real(OFFSET),
            amplitude: v.real(AMPLITUDE),
            t0: v.real(T0),
            tau: v.real(TAU),
            frequency: v.real(FREQUENCY),
        }
    }

    /// Value and derivative at t.
    pub fn at(&self, t: f64) -> (f64, f64) {
        if self.shape == SHAPE_SINE {
            let w = 2.0 * PI * self.frequency;
            (self.offset + self.amplitude * (w * t).sin(), self.amplitude * w * (w * t).cos())
        } else {
            let s = ((t - self.t0) / self.tau).clamp(-50.0, 50.0);
            let c = s.cosh();
            (self.offset + self.amplitude * 0.5 * (1.0 + s.tanh()), self.amplitude * 0.5 / (self.tau * c * c))
        }
    }

    fn write(&self, v: &mut Values, t: f64) {
        let (r, dr) = self.at(t);
        v.set_real(THETA_REF, r);
        v.set_real(THETA_REF_DER, dr);
    }
}

impl Model for Reference {
    const INFO: ModelInfo = INFO;
    fn new() -> Self {
        Reference::default()
    }
    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_initial(&mut self, v: &mut Values, time: f64) {
        *self = Reference::from(v);
        self.write(v, time);
    }
    fn initialize(&mut self, v: &mut Values, e: &Experiment) -> Result<(), ModelError> {
        self.update_initial(v, e.start_time);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        self.write(v, t + h);
        Ok(())
    }
    fn save(&self, _: &mut StateWriter<'_>) {}
    fn restore(&mut self, _: &mut StateReader<'_>, v: &Values) -> Result<(), SnapshotError> {
        *self = Reference::from(v);
        Ok(())
    }
}

/// Documentation fragment for documentation/index.html.
pub const DOCUMENTATION: &str = "<h2>Signals</h2><pre>
shape 1 (Eq. 9):  theta_ref = offset + amplitude (1 + tanh((t - t0)/tau)) / 2   (argument clipped to +-50)
shape 2 (sine):   theta_ref = offset + amplitude sin(2 pi frequency t)
theta_ref_der is the analytic time derivative.</pre>
<p>The outputs after fmi2DoStep(t, h) are the values at t + h; during and right after initialization, those
at the start time. Parameter sets for the paper's step and sine tests ship in resources/.</p>";

/// Parameter sets for the experiments of the paper.
pub const SETS: &[fmi2_slave::ParameterSet] = &[
    fmi2_slave::ParameterSet {
        name: "step",
        description: "Eq. 9: -15 deg to -5 deg, centred at t0 = 5 s, tau = 40 ms",
        values: &[("shape", 1.0), ("offset", -15.0 * DEG), ("amplitude", 10.0 * DEG), ("t0", 5.0), ("tau", 0.04)],
    },
    fmi2_slave::ParameterSet {
        name: "sine",
        description: "10 deg peak-to-peak around -10 deg at 1/4 Hz (set frequency for the others)",
        values: &[("shape", 2.0), ("offset", -10.0 * DEG), ("amplitude", 5.0 * DEG), ("frequency", 0.25)],
    },
];

fmi2_slave::export_fmu!(crate::Reference);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, fmi2_slave::units::is_known).unwrap();
    }

    #[test]
    fn eq9_and_sine_values() {
        let step = Reference { shape: 1, offset: -15.0 * DEG, amplitude: 10.0 * DEG, t0: 5.0, tau: 0.04, frequency: 0.0 };
        assert!((step.at(0.0).0 / DEG + 15.0).abs() < 1e-12);
        assert!((step.at(5.0).0 / DEG + 10.0).abs() < 1e-12);
        assert!((step.at(5.0).1 / DEG - 125.0).abs() < 1e-9);
        let sine = Reference { shape: 2, offset: -10.0 * DEG, amplitude: 5.0 * DEG, t0: 0.0, tau: 1.0, frequency: 1.0 };
        assert!((sine.at(0.25).0 / DEG + 5.0).abs() < 1e-12);
        assert!((sine.at(0.0).1 - 5.0 * DEG * 2.0 * PI).abs() < 1e-12);
    }
}
