//! MuscleArmController as an FMI model: a sampled-data controller.
//!
//! Timing: samples are taken at t_k = t_start + k·Ts. `do_step(t, h)` takes
//! every sample with t ≤ t_k < t + h, using the inputs set for the
//! communication point t (extrapolated to t_k with the derivatives of
//! fmi2SetRealInputDerivatives, if the master gave any). The outputs after
//! the step are those of the last sample and are held until the next one, as
//! a zero-order hold. With a master that steps the controller before the
//! plant (Gauss-Seidel, controller first), the plant then sees u_k computed
//! from the measurement at t_k over [t_k, t_k + Ts): no extra delay, as in
//! docs/meller2018.md.

use crate::laws::{self, Command, Gains, Mode};
use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use hydraulics::null_flow_gain;
use mckibben::{ALPHA_NEUTRAL, Kinematics, MuscleArmGeometry};
use parameters::Declared;
use std::path::Path;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Controller {
    /// Integrator value after the last sample (V for PI, Pa for the cascade).
    integrator: f64,
    /// Index of the next sample.
    next_sample: u64,
    /// Origin of the sample grid (the time at which initialization ended).
    t_start: f64,
    /// theta_ref at the previous sample, for the backward difference.
    previous_ref: f64,
    /// Derived from the parameters when initialization ends, after tunable
    /// parameters change and after a state restore: nothing in the sample
    /// loop reads a parameter from `Values`.
    feedforward: Feedforward,
    mode: Option<Mode>,
    gains: Option<Gains>,
    ref_der_source: i32,
}

/// u_ff = Q_m(θd, θ̇d)/K_q0 [M18 Eq. 7]; zero gain in mode 1.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Feedforward {
    kinematics: Kinematics,
    /// 1/K_q0, or 0 when the mode has no feedforward.
    gain: f64,
}

impl Feedforward {
    fn from_parameters(v: &Values) -> Feedforward {
        let gain = if mode(v).uses_feedforward() { 1.0 / null_flow_gain(v.real(C_V), v.real(P_S)) } else { 0.0 };
        Feedforward { kinematics: geometry(v).kinematics(), gain }
    }

    fn voltage(&self, theta_ref: f64, theta_ref_der: f64) -> f64 {
        if self.gain == 0.0 {
            return 0.0;
        }
        self.kinematics.flow_demand(theta_ref, theta_ref_der) * self.gain
    }
}

fn mode(v: &Values) -> Mode {
    // `mode` is range-checked by the layer (1..=3) when it is set.
    Mode::from_parameter(v.integer(MODE)).unwrap_or(Mode::Pi)
}

fn gains(v: &Values) -> Gains {
    Gains {
        kp: v.real(KP),
        ki: v.real(KI),
        kp_outer: v.real(KP_OUTER),
        ki_outer: v.real(KI_OUTER),
        kp_inner: v.real(KP_INNER),
        u_min: v.real(U_MIN),
        u_max: v.real(U_MAX),
        ts: v.real(TS),
        p_s: v.real(P_S),
    }
}

fn geometry(v: &Values) -> MuscleArmGeometry {
    // Every name is declared (a test checks it), so the lookup cannot fail.
    MuscleArmGeometry::from_lookup(INFO.lookup(v)).expect("the controller declares the feedforward geometry")
}

fn write_outputs(v: &mut Values, c: Command) {
    v.set_real(U_V, c.u_v);
    v.set_real(U_FF, c.u_ff);
    v.set_real(P_REF, c.p_ref);
}

/// Samples a step takes one by one; a longer step with held inputs goes on
/// in closed form, so that every call returns in bounded time.
const LOOPED_SAMPLES: u32 = 10_000;
/// The most samples one step may hold (1e15: 30 000 years at 1 ms).
const MAX_SAMPLES_PER_STEP: f64 = 1e15;

impl Controller {
    /// The samples from `next_sample` up to `end` with the inputs held at
    /// their values (no input derivatives: checked by the caller), in
    /// closed form.
    fn fast_forward(&mut self, v: &mut Values, m: Mode, g: &Gains, end: f64) {
        let t_k = self.t_start + self.next_sample as f64 * g.ts;
        let count = ((end - t_k) / g.ts).ceil().max(1.0) as u64;
        let theta_ref = v.real(THETA_REF);
        // After the samples looped so far the backward difference is 0.
        let der = self.reference_derivative(v, g, theta_ref, 0.0, false);
        let u_ff = self.feedforward.voltage(theta_ref, der);
        let (c, i) = laws::fast_forward(m, g, self.integrator, theta_ref - v.real(THETA), v.real(P_M), u_ff, count);
        self.integrator = i;
        self.previous_ref = theta_ref;
        self.next_sample += count;
        write_outputs(v, c);
    }

    fn derive_from_parameters(&mut self, v: &Values) {
        self.feedforward = Feedforward::from_parameters(v);
        self.mode = Some(mode(v));
        self.gains = Some(gains(v));
        self.ref_der_source = v.integer(REF_DER_SOURCE);
    }

    /// The reference derivative at a sample, from the selected source.
    fn reference_derivative(&self, v: &Values, g: &Gains, theta_ref: f64, dt: f64, first: bool) -> f64 {
        match self.ref_der_source {
            DER_FROM_INPUT_DERIVATIVES => v.input_derivative(THETA_REF, 1) + v.input_derivative(THETA_REF, 2) * dt,
            DER_BACKWARD_DIFFERENCE if !first => (theta_ref - self.previous_ref) / g.ts,
            DER_BACKWARD_DIFFERENCE => 0.0,
            _ => v.real_extrapolated(THETA_REF_DER, dt),
        }
    }

    /// The command at the start of the sample grid, without taking the
    /// sample: what the outputs show after initialization.
    fn preview(&self, v: &mut Values) {
        let g = gains(v);
        let theta_ref = v.real(THETA_REF);
        let der = self.reference_derivative(v, &g, theta_ref, 0.0, true);
        let u_ff = self.feedforward.voltage(theta_ref, der);
        let (c, _) = laws::sample(mode(v), &g, self.integrator, theta_ref - v.real(THETA), v.real(P_M), u_ff);
        write_outputs(v, c);
    }
}

pub static INFO: ModelInfo = ModelInfo {
    default_stop_time: 20.0,
    can_interpolate_inputs: true,
    ..ModelInfo::new(
        "MuscleArmController",
        "Angle controllers of the hydraulic McKibben muscle arm (Meller et al. 2018): PI, PI + model-based \
         feedforward, cascaded PI-P + feedforward; sampled-data, zero-order hold",
        &VARIABLES,
        UNITS,
    )
};

impl Model for Controller {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Controller::default()
    }

    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        let g = geometry(v);
        g.check()?;
        if !(g.alpha0 > 0.0 && g.alpha0 < ALPHA_NEUTRAL) {
            return Err(ModelError::parameter("alpha0", g.alpha0, "must lie in (0, 54.7356 deg) = (0, 0.955317 rad)"));
        }
        if v.real(U_MIN) >= v.real(U_MAX) {
            return Err(ModelError::parameter("u_min", v.real(U_MIN), &format!("must be below u_max = {}", v.real(U_MAX))));
        }
        Ok(())
    }

    fn parameters_changed(&mut self, v: &Values) {
        self.derive_from_parameters(v);
    }

    fn update_initial(&mut self, v: &mut Values, _time: f64) {
        self.derive_from_parameters(v);
        self.integrator = laws::bumpless_integrator(mode(v), v.real(P_M), v.real(P_S));
        self.previous_ref = v.real(THETA_REF);
        self.preview(v);
    }

    fn initialize(&mut self, v: &mut Values, experiment: &Experiment) -> Result<(), ModelError> {
        self.t_start = experiment.start_time;
        self.next_sample = 0;
        self.update_initial(v, experiment.start_time);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let (Some(m), Some(g)) = (self.mode, self.gains) else {
            return Err(ModelError::Error("controller stepped before initialization".into()));
        };
        let ts = g.ts;
        let end = t + h - 1e-6 * ts;
        // The samples of this step, one by one up to a budget; the rest, if
        // the inputs are held, in closed form (see `laws::fast_forward`).
        let remaining = ((end - (self.t_start + self.next_sample as f64 * ts)) / ts).ceil().max(0.0);
        if remaining > MAX_SAMPLES_PER_STEP {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s; at most {MAX_SAMPLES_PER_STEP:e} per step"
            )));
        }
        if remaining > LOOPED_SAMPLES as f64 && v.has_input_derivatives() {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s; with input derivatives at most \
                 {LOOPED_SAMPLES} per step"
            )));
        }
        let mut looped = 0;
        loop {
            let t_k = self.t_start + self.next_sample as f64 * ts;
            if t_k >= end {
                break;
            }
            if looped == LOOPED_SAMPLES {
                self.fast_forward(v, m, &g, end);
                break;
            }
            looped += 1;
            let dt = (t_k - t).max(0.0);
            let theta_ref = v.real_extrapolated(THETA_REF, dt);
            let der = self.reference_derivative(v, &g, theta_ref, dt, self.next_sample == 0);
            let u_ff = self.feedforward.voltage(theta_ref, der);
            let e = theta_ref - v.real_extrapolated(THETA, dt);
            let (c, i) = laws::sample(m, &g, self.integrator, e, v.real_extrapolated(P_M, dt), u_ff);
            self.integrator = i;
            self.previous_ref = theta_ref;
            self.next_sample += 1;
            write_outputs(v, c);
        }
        Ok(())
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        w.f64(self.integrator);
        w.u64(self.next_sample);
        w.f64(self.t_start);
        w.f64(self.previous_ref);
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        self.integrator = r.f64()?;
        self.next_sample = r.u64()?;
        self.t_start = r.f64()?;
        self.previous_ref = r.f64()?;
        if !restored.initialized {
            return Ok(()); // initialization sets all of it again
        }
        let time = restored.time;
        for (name, x) in [("integrator", self.integrator), ("t_start", self.t_start), ("previous theta_ref", self.previous_ref)] {
            if !x.is_finite() {
                return Err(SnapshotError::Rejected(format!("{name} = {x} is not a finite number")));
            }
        }
        // The last sample taken lies within one sample period before the
        // instance time (the sample grid and the time agree).
        let ts = v.real(TS);
        if self.next_sample > 0 {
            let last = self.t_start + (self.next_sample - 1) as f64 * ts;
            let slack = 1e-6 * ts + 1e-9 * time.abs();
            if !(last <= time + slack && last + ts > time - slack) {
                return Err(SnapshotError::Rejected(format!(
                    "sample {} at t = {last} does not fit the instance time {time} with Ts = {ts}",
                    self.next_sample - 1
                )));
            }
        }
        self.derive_from_parameters(v);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    const DEG: f64 = PI / 180.0;

    const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    fn values(mode: i32) -> Values {
        let mut v = Values::at_start(&VARIABLES);
        v.set_integer(MODE, mode);
        v
    }

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    }

    #[test]
    fn feedforward_of_the_1hz_sine_is_1_15_volt() {
        // theta_d = -10 deg + 5 deg sin(2 pi t): peak |u_ff| = 1.15 V [docs/meller2018.md].
        let v = values(2);
        let peak = (0..4000)
            .map(|k| {
                let t = k as f64 / 4000.0;
                let th = -10.0 * DEG + 5.0 * DEG * (2.0 * PI * t).sin();
                let dth = 5.0 * DEG * 2.0 * PI * (2.0 * PI * t).cos();
                Feedforward::from_parameters(&v).voltage(th, dth).abs()
            })
            .fold(0.0, f64::max);
        assert!((peak - 1.15).abs() <= 0.01 * 1.15, "peak u_ff = {peak}");
        for (f, expect) in [(0.125, 0.14), (0.25, 0.29), (0.5, 0.57)] {
            let dth = 5.0 * DEG * 2.0 * PI * f;
            let u = Feedforward::from_parameters(&v).voltage(-10.0 * DEG, dth);
            assert!((u - expect).abs() <= 0.02 * expect + 0.005, "f = {f}: {u}");
        }
    }

    #[test]
    fn feedforward_of_the_eq9_step_peaks_at_4_55_volt() {
        // theta_d = 5 deg tanh((t-5)/0.04) - 10 deg [docs/meller2018.md]: peak u_ff = 4.55 V [docs/meller2018.md].
        let v = values(3);
        let peak = (0..20000)
            .map(|k| {
                let t = 4.9 + k as f64 * 1e-5;
                let s = (t - 5.0) / 0.04;
                let th = 5.0 * DEG * s.tanh() - 10.0 * DEG;
                let dth = 5.0 * DEG / 0.04 / s.cosh().powi(2);
                Feedforward::from_parameters(&v).voltage(th, dth)
            })
            .fold(0.0, f64::max);
        assert!((peak - 4.55).abs() <= 0.01 * 4.55, "peak u_ff = {peak}");
    }

    #[test]
    fn no_feedforward_in_pi_mode() {
        assert_eq!(Feedforward::from_parameters(&values(1)).voltage(-0.1, 1.0), 0.0);
    }

    fn run(mode: i32, steps: &[f64]) -> (Controller, Values) {
        let mut v = values(mode);
        let mut c = Controller::default();
        c.initialize(&mut v, &EXP).unwrap();
        v.set_real(THETA_REF, -9.0 * DEG);
        let mut t = 0.0;
        for &h in steps {
            c.do_step(&mut v, t, h).unwrap();
            t += h;
        }
        (c, v)
    }

    #[test]
    fn long_steps_run_every_sample_and_match_short_ones() {
        for mode in 1..=3 {
            let (c1, v1) = run(mode, &[1e-3; 10]);
            let (c2, v2) = run(mode, &[2.5e-3, 2.5e-3, 5e-3]);
            let (c3, v3) = run(mode, &[0.4e-3; 25]);
            assert_eq!(c1.next_sample, 10);
            assert_eq!((c2.next_sample, c3.next_sample), (10, 10));
            assert_eq!(c1.integrator, c2.integrator);
            assert_eq!(c1.integrator, c3.integrator);
            assert_eq!(v1.real(U_V), v2.real(U_V));
            assert_eq!(v1.real(U_V), v3.real(U_V));
        }
    }

    #[test]
    fn bumpless_start_outputs_zero_at_equilibrium() {
        for mode in 1..=3 {
            let mut v = values(mode);
            let mut c = Controller::default();
            c.initialize(&mut v, &EXP).unwrap();
            assert_eq!(v.real(U_V), 0.0, "mode {mode}");
            c.do_step(&mut v, 0.0, 1e-3).unwrap();
            assert_eq!(v.real(U_V), 0.0, "mode {mode}");
        }
        let mut v = values(3);
        Controller::default().initialize(&mut v, &EXP).unwrap();
        assert_eq!(v.real(P_REF), 2.13e5);
    }

    #[test]
    fn backward_difference_estimates_the_reference_speed() {
        let mut v = values(2);
        v.set_integer(REF_DER_SOURCE, DER_BACKWARD_DIFFERENCE);
        let mut c = Controller::default();
        c.initialize(&mut v, &EXP).unwrap();
        let mut t = 0.0;
        for k in 0..5 {
            // A ramp of 0.1 rad/s sampled every ms.
            v.set_real(THETA_REF, -10.0 * DEG + 0.1 * (k as f64) * 1e-3);
            v.set_real(THETA, v.real(THETA_REF));
            c.do_step(&mut v, t, 1e-3).unwrap();
            t += 1e-3;
        }
        let expect = Feedforward::from_parameters(&v).voltage(v.real(THETA_REF), 0.1);
        assert!((v.real(U_FF) - expect).abs() < 1e-9 * expect.abs(), "{} vs {expect}", v.real(U_FF));
    }
}
