//! PneumaticPairController as an FMI model: a sampled-data controller.
//!
//! Timing: samples are taken at t_k = t_start + k·Ts. `do_step(t, h)` takes
//! every sample with t ≤ t_k < t + h, using the inputs set for the
//! communication point t; the reference is extrapolated to t_k with the
//! input `phi_ref_der`, the measurement is held. The outputs after the step
//! are those of the last sample, held until the next one (zero-order hold).
//! A master that steps the controller before the plant (Gauss-Seidel) gives
//! the plant u_k, computed from the measurement at t_k, over [t_k, t_k + Ts).

use crate::feedforward::StaticTorque;
use crate::laws::{self, Law, Memory, Mode};
use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use mckibben::ALPHA_NEUTRAL;
use mckibben::tondu::TonduLopez;
use std::path::Path;

pub static INFO: ModelInfo = ModelInfo {
    default_stop_time: 20.0,
    ..ModelInfo::new(
        "PneumaticPairController",
        "Angle controller of the antagonistic pneumatic muscle pair (Takosoglu 2020): P, PI, PID on the 5/3 \
         valve's voltage, or PID on the pressure difference of two regulators with a static feedforward; \
         sampled-data, zero-order hold",
        &VARIABLES,
        UNITS,
    )
};

/// Samples one call takes one by one before it tries the closed form.
const LOOPED_SAMPLES: u64 = 10_000;
/// Samples one call takes one by one at most (about 0.1 s of work); a longer
/// step whose inputs are not held, or whose derivative term is still at
/// work after them, is discarded.
const LOOP_LIMIT: u64 = 10_000_000;
/// The most samples one step may hold at all (1e15: 30 000 years at 1 ms).
const MAX_SAMPLES_PER_STEP: f64 = 1e15;

fn mode(v: &Values) -> Mode {
    // `mode` is range-checked by the layer (1..=4) when it is set.
    Mode::from_parameter(v.integer(MODE)).unwrap_or(Mode::Pid)
}

fn muscle(v: &Values) -> TonduLopez {
    TonduLopez { r0: v.real(R0), alpha0: v.real(ALPHA0), k: v.real(K_TL), l_max: v.real(L_MAX), l_n: v.real(L_N), k_el: v.real(K_EL) }
}

/// What the sample loop needs, derived from the parameters when
/// initialization ends, after tunable parameters change and after a
/// restore: nothing in the loop reads a parameter from `Values`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Derived {
    mode: Option<Mode>,
    law: Law,
    ts: f64,
    u_bias: f64,
    p_mean: f64,
    feedforward: StaticTorque,
}

impl Derived {
    fn new(v: &Values) -> Derived {
        let m = mode(v);
        let (kp, lo, hi) = match m {
            Mode::PressurePid => {
                let p_mean = v.real(P_MEAN);
                let reach = 2.0 * (v.real(P_MAX) - p_mean).min(p_mean);
                (v.real(KP_P), -reach, reach)
            }
            _ => (v.real(KP), v.real(U_MIN), v.real(U_MAX)),
        };
        let law = Law::new(m, kp, v.real(TI), v.real(TD), v.real(N), v.real(TS), v.boolean(D_ON_ERROR), lo, hi);
        Derived {
            mode: Some(m),
            law,
            ts: v.real(TS),
            u_bias: v.real(U_BIAS),
            p_mean: v.real(P_MEAN),
            feedforward: StaticTorque::new(&muscle(v), v.real(L_C), v.real(R_A)),
        }
    }

    /// The bias of a sample: the valve's centre, or the feedforward pressure
    /// difference at the reference.
    fn bias(&self, phi_ref: f64) -> f64 {
        match self.mode {
            Some(Mode::PressurePid) => self.feedforward.pressure_difference(phi_ref, self.p_mean),
            _ => self.u_bias,
        }
    }

    fn write(&self, v: &mut Values, out: f64) {
        match self.mode {
            Some(Mode::PressurePid) => {
                v.set_real(U, self.u_bias);
                v.set_real(P1_CMD, self.p_mean + 0.5 * out);
                v.set_real(P2_CMD, self.p_mean - 0.5 * out);
            }
            _ => {
                v.set_real(U, out);
                v.set_real(P1_CMD, self.p_mean);
                v.set_real(P2_CMD, self.p_mean);
            }
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Controller {
    memory: Memory,
    /// Index of the next sample.
    next_sample: u64,
    /// Origin of the sample grid (the time at which initialization ended).
    t_start: f64,
    d: Derived,
}

impl Controller {
    /// The command at the start of the sample grid without taking the sample:
    /// what the outputs show in and right after initialization.
    fn preview(&self, v: &mut Values) {
        let (phi_ref, phi) = (v.real(PHI_REF), v.real(PHI));
        let (out, _) = laws::sample(&self.d.law, &self.memory, phi_ref - phi, phi, self.d.bias(phi_ref));
        self.d.write(v, out);
    }

    fn start(&mut self, v: &mut Values) {
        self.d = Derived::new(v);
        let (phi_ref, phi) = (v.real(PHI_REF), v.real(PHI));
        self.memory = Memory::at_start(&self.d.law, phi_ref - phi, phi);
        self.preview(v);
    }
}

fn positive(v: &Values, checks: &[(u32, &str)]) -> Result<(), ModelError> {
    for &(vr, name) in checks {
        if v.real(vr) <= 0.0 {
            return Err(ModelError::parameter(name, v.real(vr), "must be > 0"));
        }
    }
    Ok(())
}

impl Model for Controller {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Controller::default()
    }

    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        positive(v, &[(TI, "Ti"), (TS, "Ts")])?;
        if v.real(U_MIN) >= v.real(U_MAX) {
            return Err(ModelError::parameter("u_min", v.real(U_MIN), &format!("must be below u_max = {}", v.real(U_MAX))));
        }
        if mode(v) == Mode::PressurePid {
            let (p_mean, p_max) = (v.real(P_MEAN), v.real(P_MAX));
            if !(p_mean > 0.0 && p_mean < p_max) {
                return Err(ModelError::parameter("p_mean", p_mean, &format!("must lie strictly between 0 and p_max = {p_max} (mode 4)")));
            }
        }
        let alpha0 = v.real(ALPHA0);
        if !(alpha0 > 0.0 && alpha0 < ALPHA_NEUTRAL) {
            return Err(ModelError::parameter("alpha0", alpha0, "must lie in (0, 54.7356 deg) = (0, 0.955317 rad)"));
        }
        Ok(())
    }

    fn parameters_changed(&mut self, v: &Values) {
        self.d = Derived::new(v);
    }

    fn update_initial(&mut self, v: &mut Values, _time: f64) {
        self.start(v);
    }

    fn initialize(&mut self, v: &mut Values, experiment: &Experiment) -> Result<(), ModelError> {
        self.t_start = experiment.start_time;
        self.next_sample = 0;
        self.start(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let Some(_) = self.d.mode else {
            return Err(ModelError::Error("controller stepped before initialization".into()));
        };
        let d = self.d;
        let ts = d.ts;
        let end = t + h - 1e-6 * ts;
        let remaining = ((end - (self.t_start + self.next_sample as f64 * ts)) / ts).ceil().max(0.0);
        if remaining > MAX_SAMPLES_PER_STEP {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s; at most {MAX_SAMPLES_PER_STEP:e} per step"
            )));
        }
        let (phi_ref, phi_ref_der, phi) = (v.real(PHI_REF), v.real(PHI_REF_DER), v.real(PHI));
        if remaining > LOOP_LIMIT as f64 && phi_ref_der != 0.0 {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s; with a moving reference \
                 (phi_ref_der = {phi_ref_der}) at most {LOOP_LIMIT} per step"
            )));
        }
        let (memory, next_sample) = (self.memory, self.next_sample);
        let mut out = None;
        let mut looped = 0;
        loop {
            let t_k = self.t_start + self.next_sample as f64 * ts;
            if t_k >= end {
                break;
            }
            if looped > 0 && looped % LOOPED_SAMPLES == 0 && phi_ref_der == 0.0 {
                // Inputs held: the rest in closed form, once the derivative has died out.
                let count = ((end - t_k) / ts).ceil().max(1.0) as u64;
                let e = phi_ref - phi;
                if let Some((o, m)) = laws::fast_forward(&d.law, &self.memory, e, phi, d.bias(phi_ref), count) {
                    self.memory = m;
                    self.next_sample += count;
                    out = Some(o);
                    break;
                }
            }
            if looped == LOOP_LIMIT {
                (self.memory, self.next_sample) = (memory, next_sample);
                return Err(ModelError::Discard(format!(
                    "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s and the derivative filter (Td/N = {} s) \
                     is still at work after {LOOP_LIMIT} of them; take shorter steps",
                    v.real(TD) / v.real(N)
                )));
            }
            looped += 1;
            let r = phi_ref + phi_ref_der * (t_k - t).max(0.0);
            let (o, m) = laws::sample(&d.law, &self.memory, r - phi, phi, d.bias(r));
            self.memory = m;
            self.next_sample += 1;
            out = Some(o);
        }
        if let Some(o) = out {
            d.write(v, o);
        }
        Ok(())
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        w.f64(self.memory.integrator);
        w.f64(self.memory.derivative);
        w.f64(self.memory.previous);
        w.u64(self.next_sample);
        w.f64(self.t_start);
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        self.memory = Memory { integrator: r.f64()?, derivative: r.f64()?, previous: r.f64()? };
        self.next_sample = r.u64()?;
        self.t_start = r.f64()?;
        if !restored.initialized {
            return Ok(()); // initialization sets all of it again
        }
        let m = self.memory;
        for (name, x) in [
            ("integrator", m.integrator),
            ("derivative", m.derivative),
            ("previous derivative input", m.previous),
            ("t_start", self.t_start),
        ] {
            if !x.is_finite() {
                return Err(SnapshotError::Rejected(format!("{name} = {x} is not a finite number")));
            }
        }
        // The last sample taken lies within one sample period before the
        // instance time (the sample grid and the time agree).
        let (ts, time) = (v.real(TS), restored.time);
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
        self.d = Derived::new(v);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
