//! One sample of the cascade (docs/hildebrandt2005.md), as a pure function
//! of the measurements and the controller's memory. No time, no FMI.
//!
//! 1. joint velocity from the encoders: a backward difference through a
//!    first-order low-pass, v_k = a v_{k−1} + (1 − a)(q_k − q_{k−1})/Ts,
//!    a = exp(−Ts/tau_dq) (a = 0 for tau_dq = 0); v = 0 at the first sample;
//! 2. the joint torques: computed torque τ_d = M(q)(q̈_d + K_D ė + K_P e) +
//!    C(q, v) v + G(q), K_P = ω_n², K_D = 2 ζ ω_n (modes 1, 2), or PD with
//!    gravity compensation τ_d = K_p,pd e + K_d,pd ė + G(q) (mode 3), with
//!    e = q_d − q and ė = q̇_d − v;
//! 3. per joint, the two pressure references for τ_d with the mean pressure
//!    of maximum stiffness (modes 1, 3) or the fixed `p_mean` (mode 2),
//!    within [p_min, p_max] (`pneumatic_robot::allocation`);
//! 4. per muscle, the mass flow of the feedback-linearised pressure loop
//!    and the valve command that passes it (`pneumatic_robot::pressure_loop`),
//!    with ṗ_d the backward difference of the reference through a
//!    first-order low-pass, d_k = b d_{k−1} + (1 − b)(p_d,k − p_d,k−1)/Ts,
//!    b = exp(−Ts/tau_dp) (the plain difference amplifies the encoder's
//!    quantisation into valve chatter); the difference is 0 at the first
//!    sample and while frozen.
//!
//! Frozen (the static-stiffness experiment): the pressure references,
//! torques and means stay those of the last sample before; the pressure
//! loops go on holding them.

use pneumatic_robot::Drive;
use pneumatic_robot::allocation::{MeanPressure, PressureRange};
use pneumatic_robot::pressure_loop::PressureDemand;
use pneumatic_robot::two_link::Dynamics;

/// The control law, as selected by `mode`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// 1: computed torque, mean pressure of maximum stiffness.
    ComputedTorqueStiffest,
    /// 2: computed torque, fixed mean pressure.
    ComputedTorqueFixedMean,
    /// 3: PD with gravity compensation, mean pressure of maximum stiffness.
    PdGravity,
}

impl Mode {
    pub fn from_parameter(m: i32) -> Option<Mode> {
        match m {
            1 => Some(Mode::ComputedTorqueStiffest),
            2 => Some(Mode::ComputedTorqueFixedMean),
            3 => Some(Mode::PdGravity),
            _ => None,
        }
    }
}

/// Everything a sample needs besides the measurements, derived from the
/// parameters once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Law {
    pub mode: Mode,
    pub dynamics: Dynamics,
    pub drive: Drive,
    /// K_P = ω_n² (1/s²) and K_D = 2 ζ ω_n (1/s) of the computed torque.
    pub k_p: f64,
    pub k_d: f64,
    /// PD gains per joint (N m/rad, N m s/rad).
    pub kp_pd: [f64; 2],
    pub kd_pd: [f64; 2],
    pub range: PressureRange,
    /// Mean pressure of mode 2, gauge (Pa).
    pub p_mean: f64,
    /// Bandwidth of the pressure loops (rad/s).
    pub k_pressure: f64,
    pub ts: f64,
    /// Pole of the velocity filter, exp(−Ts/tau_dq).
    pub filter: f64,
    /// Pole of the filter on the pressure references' rate, exp(−Ts/tau_dp).
    pub dp_filter: f64,
    /// The joint angles the muscle model is evaluated at are kept within ±q_lim.
    pub q_lim: f64,
}

/// What the controller remembers from one sample to the next.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Memory {
    /// Whether a sample has been taken.
    pub started: bool,
    pub q_prev: [f64; 2],
    pub v: [f64; 2],
    /// The filtered rates of the pressure references (Pa/s).
    pub dp: [f64; 4],
    pub out: Command,
}

/// The inputs of one sample: reference with two derivatives, measured
/// angles and gauge pressures.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measurement {
    pub q_ref: [f64; 2],
    pub dq_ref: [f64; 2],
    pub ddq_ref: [f64; 2],
    pub q: [f64; 2],
    pub p: [f64; 4],
}

/// The outputs of one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Valve commands in [−1, 1].
    pub u: [f64; 4],
    pub tau_d: [f64; 2],
    /// Pressure references, gauge (Pa).
    pub p_d: [f64; 4],
    pub p_mean: [f64; 2],
    /// The joint velocity estimate.
    pub v: [f64; 2],
}

impl Law {
    /// The joint torques the position law demands.
    fn torques(&self, m: &Measurement, v: [f64; 2]) -> [f64; 2] {
        let e = [m.q_ref[0] - m.q[0], m.q_ref[1] - m.q[1]];
        let de = [m.dq_ref[0] - v[0], m.dq_ref[1] - v[1]];
        match self.mode {
            Mode::ComputedTorqueStiffest | Mode::ComputedTorqueFixedMean => {
                let a = [0, 1].map(|j| m.ddq_ref[j] + self.k_d * de[j] + self.k_p * e[j]);
                self.dynamics.inverse(m.q, v, a)
            }
            Mode::PdGravity => {
                let g = self.dynamics.gravity(m.q);
                [0, 1].map(|j| self.kp_pd[j] * e[j] + self.kd_pd[j] * de[j] + g[j])
            }
        }
    }

    /// One sample: updates `mem` and returns the command.
    pub fn sample(&self, mem: &mut Memory, m: &Measurement, frozen: bool) -> Command {
        let v = if mem.started {
            [0, 1].map(|j| self.filter * mem.v[j] + (1.0 - self.filter) * (m.q[j] - mem.q_prev[j]) / self.ts)
        } else {
            [0.0; 2]
        };
        // The muscle model holds within the checked joint range only.
        let q_model = m.q.map(|q| q.clamp(-self.q_lim, self.q_lim));
        let mut c = Command { v, ..mem.out };
        if !frozen {
            c.tau_d = self.torques(m, v);
            let mean = match self.mode {
                Mode::ComputedTorqueFixedMean => MeanPressure::Fixed(self.p_mean),
                _ => MeanPressure::Stiffest,
            };
            for (j, &q) in q_model.iter().enumerate() {
                let a = self.drive.allocate(q, c.tau_d[j], &self.range, mean);
                c.p_d[2 * j] = a.p_a;
                c.p_d[2 * j + 1] = a.p_b;
                c.p_mean[j] = a.p_mean;
            }
        }
        let pair = &self.drive.pair;
        for (j, (&q, &speed)) in q_model.iter().zip(&v).enumerate() {
            let (za, zb) = pair.contractions(q);
            let rate = pair.contraction_rate(speed);
            for (i, z, dz) in [(2 * j, za, rate), (2 * j + 1, zb, -rate)] {
                let raw = if mem.started && !frozen { (c.p_d[i] - mem.out.p_d[i]) / self.ts } else { 0.0 };
                let dp_ref = self.dp_filter * mem.dp[i] + (1.0 - self.dp_filter) * raw;
                mem.dp[i] = dp_ref;
                // A sensor reading below vacuum is taken as vacuum.
                let p = m.p[i].max(-self.drive.p_atm());
                let demand = PressureDemand { z, dz, p, p_ref: c.p_d[i], dp_ref };
                c.u[i] = self.drive.valve_command(&demand, self.k_pressure);
            }
        }
        mem.started = true;
        mem.q_prev = m.q;
        mem.v = v;
        mem.out = c;
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pneumatic_robot::RobotParameters;
    use std::f64::consts::PI;

    fn law(mode: Mode) -> Law {
        let h = RobotParameters::H_SPEC;
        let w = 2.0 * PI * 3.0;
        Law {
            mode,
            dynamics: Dynamics::new(&h.links),
            drive: h.drive,
            k_p: w * w,
            k_d: 2.0 * w,
            kp_pd: [300.0, 60.0],
            kd_pd: [30.0, 6.0],
            range: PressureRange { p_min: 0.3e5, p_max: 5e5 },
            p_mean: 3e5,
            k_pressure: 2.0 * PI * 20.0,
            ts: 1e-3,
            filter: (-1e-3f64 / 5e-3).exp(),
            dp_filter: (-0.1f64).exp(),
            q_lim: 2.0 * 15f64.to_radians(),
        }
    }

    fn at_rest() -> Measurement {
        Measurement { p: [3e5; 4], ..Measurement::default() }
    }

    #[test]
    fn at_rest_on_target_every_muscle_is_driven_to_p_max() {
        // No error, no gravity: τ_d = 0, so the stiffest pair has both muscles at p_max.
        let l = law(Mode::ComputedTorqueStiffest);
        let mut mem = Memory::default();
        let c = l.sample(&mut mem, &at_rest(), false);
        assert_eq!(c.tau_d, [0.0, 0.0]);
        for p in c.p_d {
            assert!((p - 5e5).abs() < 1e-6, "{p}");
        }
        assert!(c.u.iter().all(|&u| u > 0.05 && u <= 1.0), "filling: {:?}", c.u);
    }

    #[test]
    fn computed_torque_by_hand() {
        // e = 0.01 rad on joint 1 at the neutral pose, at rest:
        // τ = M (K_P e, 0) = (0.826667, 0.16) · 355.3058 · 0.01.
        let l = law(Mode::ComputedTorqueFixedMean);
        let mut mem = Memory::default();
        let m = Measurement { q_ref: [0.01, 0.0], ..at_rest() };
        let c = l.sample(&mut mem, &m, false);
        let kp = (2.0 * PI * 3.0f64).powi(2);
        assert!((c.tau_d[0] - 0.826_666_666_666_666_6 * kp * 0.01).abs() < 1e-12);
        assert!((c.tau_d[1] - 0.16 * kp * 0.01).abs() < 1e-12);
        assert!((c.p_mean[0] - 3e5).abs() < 1e-6 && c.p_d[0] > c.p_d[1]);
    }

    #[test]
    fn the_velocity_estimate_is_a_filtered_difference() {
        let l = law(Mode::PdGravity);
        let mut mem = Memory::default();
        let mut m = at_rest();
        let mut v = 0.0;
        for k in 0..50 {
            m.q = [0.002 * k as f64, 0.0]; // 2 rad/s
            let c = l.sample(&mut mem, &m, false);
            if k > 0 {
                v = l.filter * v + (1.0 - l.filter) * 2.0;
            }
            assert!((c.v[0] - v).abs() < 1e-9, "sample {k}: {} vs {v}", c.v[0]);
        }
        assert!((v - 2.0).abs() < 0.01 * 2.0);
    }

    #[test]
    fn frozen_references_hold_while_the_pressure_loop_goes_on() {
        let l = law(Mode::ComputedTorqueStiffest);
        let mut mem = Memory::default();
        let m = Measurement { q_ref: [0.05, -0.03], ..at_rest() };
        let before = l.sample(&mut mem, &m, false);
        // The arm is pushed away and the pressures drop: references unchanged,
        // valves fill.
        let pushed = Measurement { q: [-0.05, 0.04], p: [2e5; 4], ..m };
        let c = l.sample(&mut mem, &pushed, true);
        assert_eq!((c.p_d, c.tau_d, c.p_mean), (before.p_d, before.tau_d, before.p_mean));
        assert!(c.u.iter().all(|&u| u > 0.05), "{:?}", c.u);
    }

    #[test]
    fn every_reference_stays_within_the_pressure_bounds_for_any_demand() {
        for mode in [Mode::ComputedTorqueStiffest, Mode::ComputedTorqueFixedMean, Mode::PdGravity] {
            let l = law(mode);
            let mut mem = Memory::default();
            for k in 0..2000 {
                let s = k as f64 * 0.37;
                let m = Measurement {
                    q_ref: [0.3 * s.sin(), 0.3 * (1.3 * s).cos()],
                    dq_ref: [20.0 * (0.7 * s).sin(), -5.0],
                    ddq_ref: [500.0 * s.cos(), 0.0],
                    q: [0.4 * (0.1 * s).sin(), -0.4 * (0.2 * s).cos()],
                    p: [5e5 * (0.5 + 0.5 * s.sin()), 1e5, 6.5e5, 0.0],
                };
                let c = l.sample(&mut mem, &m, false);
                for p in c.p_d {
                    assert!((0.3e5..=5e5).contains(&p), "{mode:?}: {p}");
                }
                assert!(c.u.iter().all(|u| (-1.0..=1.0).contains(u)), "{:?}", c.u);
            }
        }
    }
}
