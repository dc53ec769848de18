//! PneumaticRobotController as an FMI model: a sampled-data controller.
//!
//! Timing: samples are taken at t_k = t_start + k·Ts (t_start = the time at
//! which initialization ended). `do_step(t, h)` takes every sample with
//! t ≤ t_k < t + h, with the inputs set for the communication point t. The
//! outputs after the step are those of the last sample, held (zero-order
//! hold). Outputs do not depend on inputs set at the same communication
//! point: step the controller before the plant and the plant applies u_k,
//! computed from the measurement at t_k, over [t_k, t_k + Ts).

use crate::laws::{Command, Law, Measurement, Memory, Mode};
use crate::variables::*;
use fmi2_slave::{Experiment, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values, Vr};
use parameters::Declared;
use pneumatic_robot::Drive;
use pneumatic_robot::allocation::PressureRange;
use pneumatic_robot::two_link::{Dynamics, Links};
use std::path::Path;

/// The most samples one doStep takes (about 0.1 s of work); a longer step
/// gives fmi2Discard, so that every call returns in bounded time.
const MAX_SAMPLES_PER_STEP: f64 = 2e5;
/// The muscle model is evaluated within this multiple of q_max (as the plant checks it).
const RANGE_FACTOR: f64 = 2.0;

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "PneumaticRobotController",
        "Cascaded control of the two-axis pneumatic-muscle robot (Hildebrandt et al. 2005): computed torque (or PD \
         with gravity compensation), pressure references of maximum joint stiffness, feedback-linearised pressure \
         loops through the inverted valve flow; sampled-data, zero-order hold",
        &VARIABLES,
        UNITS,
    )
};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Controller {
    memory: Memory,
    /// Index of the next sample.
    next_sample: u64,
    /// Origin of the sample grid.
    t_start: f64,
    /// Derived from the parameters when initialization ends, after tunable
    /// parameters change and after a restore.
    law: Option<Law>,
    freeze_at: f64,
}

fn lookup_err(e: String) -> ModelError {
    ModelError::Error(e)
}

fn law(v: &Values) -> Result<Law, ModelError> {
    let get = INFO.lookup(v);
    let links = Links::from_lookup(&get).map_err(lookup_err)?;
    let drive = Drive::from_lookup(&get).map_err(lookup_err)?;
    let mode = Mode::from_parameter(v.integer(MODE))
        .ok_or_else(|| ModelError::parameter("mode", f64::from(v.integer(MODE)), "must be 1, 2 or 3"))?;
    let (w, zeta, ts) = (v.real(OMEGA), v.real(ZETA), v.real(TS));
    let pole = |tau: f64| if tau > 0.0 { (-ts / tau).exp() } else { 0.0 };
    Ok(Law {
        mode,
        dynamics: Dynamics::new(&links),
        drive,
        k_p: w * w,
        k_d: 2.0 * zeta * w,
        kp_pd: [v.real(KP_PD[0]), v.real(KP_PD[1])],
        kd_pd: [v.real(KD_PD[0]), v.real(KD_PD[1])],
        range: PressureRange { p_min: v.real(P_MIN), p_max: v.real(P_MAX) },
        p_mean: v.real(P_MEAN),
        k_pressure: v.real(K_P),
        ts,
        filter: pole(v.real(TAU_DQ)),
        dp_filter: pole(v.real(TAU_DP)),
        q_lim: RANGE_FACTOR * v.real(Q_MAX),
    })
}

fn by_name(name: &str) -> Vr {
    INFO.variable(name).map(|v| v.vr).expect("a declared parameter")
}

fn check(v: &Values) -> Result<(), ModelError> {
    for (c, l) in [("lc1", "l1"), ("lc2", "l2")] {
        if v.real(by_name(c)) > v.real(by_name(l)) {
            return Err(ModelError::parameter(c, v.real(by_name(c)), &format!("must not exceed {l} = {}", v.real(by_name(l)))));
        }
    }
    let (p_min, p_max, p_mean, p_s) = (v.real(P_MIN), v.real(P_MAX), v.real(P_MEAN), v.real(by_name("p_s")));
    if p_min >= p_max {
        return Err(ModelError::parameter("p_min", p_min, &format!("must be below p_max = {p_max}")));
    }
    if p_max > p_s {
        return Err(ModelError::parameter("p_max", p_max, &format!("must not exceed the supply pressure p_s = {p_s}")));
    }
    if !(p_min..=p_max).contains(&p_mean) {
        return Err(ModelError::parameter("p_mean", p_mean, &format!("must lie in [p_min, p_max] = [{p_min}, {p_max}]")));
    }
    let l = law(v)?;
    let d = &l.drive;
    let reach = d.pair.r * l.q_lim / d.pair.l_n;
    let (lo, hi) = (d.pair.z0 - reach, d.pair.z0 + reach);
    let span = format!("over the contractions [{lo}, {hi}] of joint angles within +-{RANGE_FACTOR} q_max");
    let (z, a) = d.muscle.min_area(lo, hi);
    if a.is_nan() || a <= 0.0 {
        return Err(ModelError::parameter("A0", d.muscle.a[0], &format!("the area A(z) = {a} m2 at z = {z} must be positive {span}")));
    }
    let (z, vol) = d.muscle.min_volume(lo, hi);
    if vol.is_nan() || vol <= 0.0 {
        return Err(ModelError::parameter("c0", d.muscle.c[0], &format!("the volume V(z) = {vol} m3 at z = {z} must be positive {span}")));
    }
    Ok(())
}

fn measurement(v: &Values) -> Measurement {
    Measurement {
        q_ref: Q_REF.map(|vr| v.real(vr)),
        dq_ref: DQ_REF.map(|vr| v.real(vr)),
        ddq_ref: DDQ_REF.map(|vr| v.real(vr)),
        q: Q.map(|vr| v.real(vr)),
        p: P.map(|vr| v.real(vr)),
    }
}

fn write_outputs(v: &mut Values, c: &Command) {
    for i in 0..4 {
        v.set_real(U[i], c.u[i]);
        v.set_real(P_D[i], c.p_d[i]);
    }
    for j in 0..2 {
        v.set_real(TAU_D[j], c.tau_d[j]);
        v.set_real(P_MEAN_OUT[j], c.p_mean[j]);
        v.set_real(DQ_EST[j], c.v[j]);
    }
}

impl Controller {
    fn derive(&mut self, v: &Values) {
        // Called with validated parameters only.
        self.law = law(v).ok();
        self.freeze_at = v.real(FREEZE_AT);
    }

    fn frozen(&self, t_k: f64, ts: f64) -> bool {
        t_k >= self.freeze_at - 1e-6 * ts
    }

    /// The command of the first sample, without taking it: what the
    /// outputs show in and right after initialization.
    fn preview(&self, v: &mut Values) {
        if let Some(law) = &self.law {
            let mut memory = self.memory;
            let c = law.sample(&mut memory, &measurement(v), self.frozen(self.t_start, law.ts));
            write_outputs(v, &c);
        }
    }
}

impl Model for Controller {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Controller::default()
    }

    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        check(v)
    }

    fn parameters_changed(&mut self, v: &Values) {
        self.derive(v);
    }

    fn update_initial(&mut self, v: &mut Values, time: f64) {
        self.derive(v);
        self.memory = Memory::default();
        self.t_start = time;
        self.preview(v);
    }

    fn initialize(&mut self, v: &mut Values, experiment: &Experiment) -> Result<(), ModelError> {
        self.next_sample = 0;
        self.update_initial(v, experiment.start_time);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let Some(law) = self.law else {
            return Err(ModelError::Error("controller stepped before initialization".into()));
        };
        let ts = law.ts;
        let end = t + h - 1e-6 * ts;
        let remaining = ((end - (self.t_start + self.next_sample as f64 * ts)) / ts).ceil().max(0.0);
        if remaining > MAX_SAMPLES_PER_STEP {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s holds {remaining:e} samples of Ts = {ts} s; at most {MAX_SAMPLES_PER_STEP:e} per step"
            )));
        }
        let m = measurement(v);
        let mut last = None;
        loop {
            let t_k = self.t_start + self.next_sample as f64 * ts;
            if t_k >= end {
                break;
            }
            let frozen = self.frozen(t_k, ts);
            last = Some(law.sample(&mut self.memory, &m, frozen));
            self.next_sample += 1;
        }
        if let Some(c) = last {
            write_outputs(v, &c);
        }
        Ok(())
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        let m = &self.memory;
        w.bool(m.started);
        let c = &m.out;
        for x in m.q_prev.iter().chain(&m.v).chain(&m.dp).chain(&c.u).chain(&c.tau_d).chain(&c.p_d).chain(&c.p_mean).chain(&c.v) {
            w.f64(*x);
        }
        w.u64(self.next_sample);
        w.f64(self.t_start);
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        let mut m = Memory { started: r.bool()?, ..Memory::default() };
        let mut read = |n: usize, out: &mut [f64]| -> Result<(), SnapshotError> {
            for x in out.iter_mut().take(n) {
                *x = r.f64()?;
            }
            Ok(())
        };
        read(2, &mut m.q_prev)?;
        read(2, &mut m.v)?;
        read(4, &mut m.dp)?;
        read(4, &mut m.out.u)?;
        read(2, &mut m.out.tau_d)?;
        read(4, &mut m.out.p_d)?;
        read(2, &mut m.out.p_mean)?;
        read(2, &mut m.out.v)?;
        self.memory = m;
        self.next_sample = r.u64()?;
        self.t_start = r.f64()?;
        if !restored.initialized {
            return Ok(()); // initialization sets all of it again
        }
        let c = &m.out;
        let fields = m.q_prev.iter().chain(&m.v).chain(&m.dp).chain(&c.u).chain(&c.tau_d).chain(&c.p_d).chain(&c.p_mean).chain(&c.v);
        if let Some(x) = fields.chain(std::iter::once(&self.t_start)).find(|x| !x.is_finite()) {
            return Err(SnapshotError::Rejected(format!("a field of the controller's memory is {x}, not a finite number")));
        }
        if let Some(u) = c.u.iter().find(|u| u.abs() > 1.0) {
            return Err(SnapshotError::Rejected(format!("the valve command {u} lies outside [-1, 1]")));
        }
        // The last sample taken lies within one period before the instance time.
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
        if m.started != (self.next_sample > 0) {
            return Err(SnapshotError::Rejected(format!(
                "{} samples taken, but the memory says started = {}",
                self.next_sample, m.started
            )));
        }
        self.derive(v);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    }

    #[test]
    fn the_set_h_spec_holds_declared_parameters_at_their_defaults() {
        for (name, value) in crate::parameter_sets::H_SPEC.values() {
            let v = INFO.variable(name).unwrap_or_else(|| panic!("{name}"));
            assert_eq!(v.start, Some(value), "{name}");
        }
    }

    #[test]
    fn the_defaults_are_valid_and_the_model_is_the_plants() {
        let v = Values::at_start(&VARIABLES);
        check(&v).unwrap();
        let l = law(&v).unwrap();
        let h = pneumatic_robot::RobotParameters::H_SPEC;
        assert_eq!(l.drive, h.drive);
        assert_eq!(l.dynamics, Dynamics::new(&h.links));
    }

    fn run(steps: &[f64], setup: impl Fn(&mut Values)) -> (Controller, Values) {
        run_moving(steps, setup, |_| 0.001)
    }

    /// Steps with the measured q1 = q1(step index).
    fn run_moving(steps: &[f64], setup: impl Fn(&mut Values), q1: impl Fn(usize) -> f64) -> (Controller, Values) {
        let mut v = Values::at_start(&VARIABLES);
        setup(&mut v);
        let mut c = Controller::default();
        c.initialize(&mut v, &EXP).unwrap();
        v.set_real(Q_REF[0], 0.05);
        let mut t = 0.0;
        for (k, &h) in steps.iter().enumerate() {
            v.set_real(Q[0], q1(k));
            c.do_step(&mut v, t, h).unwrap();
            t += h;
        }
        (c, v)
    }

    #[test]
    fn a_step_takes_every_sample_in_it() {
        let (c1, v1) = run(&[1e-3; 10], |_| {});
        let (c2, _) = run(&[2.5e-3, 2.5e-3, 5e-3], |_| {});
        let (c3, v3) = run(&[0.4e-3; 25], |_| {});
        assert_eq!((c1.next_sample, c2.next_sample, c3.next_sample), (10, 10, 10));
        // The same inputs at every sample: the same memory and outputs however the steps are cut.
        assert_eq!((c1.memory, c2.memory), (c3.memory, c3.memory));
        for vr in U.iter().chain(&P_D) {
            assert_eq!(v1.real(*vr), v3.real(*vr));
        }
    }

    #[test]
    fn freezing_holds_the_references_from_the_given_time() {
        let moving = |k: usize| 0.002 * k as f64;
        let (_, a) = run_moving(&[1e-3; 20], |v| v.set_real(FREEZE_AT, 0.01), moving);
        let (_, b) = run_moving(&[1e-3; 10], |v| v.set_real(FREEZE_AT, 0.01), moving);
        let (_, free) = run_moving(&[1e-3; 20], |_| {}, moving);
        for vr in P_D {
            assert_eq!(a.real(vr), b.real(vr));
        }
        assert_ne!(a.real(TAU_D[0]), free.real(TAU_D[0]));
    }

    #[test]
    fn parameter_relations_are_checked() {
        let mut v = Values::at_start(&VARIABLES);
        v.set_real(P_MAX, 7e5);
        let e = check(&v).unwrap_err();
        assert!(matches!(&e, ModelError::Error(m) if m.contains("`p_max`") && m.contains("p_s")), "{e:?}");
        let mut v = Values::at_start(&VARIABLES);
        v.set_real(P_MIN, 5e5);
        assert!(matches!(check(&v), Err(ModelError::Error(m)) if m.contains("`p_min`")));
        let mut v = Values::at_start(&VARIABLES);
        v.set_real(P_MEAN, 5.5e5);
        assert!(matches!(check(&v), Err(ModelError::Error(m)) if m.contains("`p_mean`")));
    }
}
