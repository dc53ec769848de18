//! The plant: the two-link arm (`two_link`) driven by two antagonistic
//! pairs, four muscles with their own valves, as one ODE of 14 states
//!
//! ```text
//! y = [q1, q2, q̇1, q̇2, p1, p2, p3, p4, s1, s2, s3, s4, H1, H2]
//! ```
//!
//! q relative to the neutral pose, p absolute muscle pressures, s the
//! normalised spool positions, H the friction of each joint's pair
//! (`mckibben::hysteresis`, lumped: muscle a's friction force less muscle
//! b's, N; zero with the friction off). Muscles 1 and 2 are joint 1's pair
//! (1 pulls q1 positive), 3 and 4 joint 2's.
//!
//! ```text
//! M(q) q̈ + C(q, q̇) q̇ + G(q) = τ_m + τ_stop − b_j q̇ + τ_ext
//! τ_m,j = r (F_a − F_b − H_j),  F = F_m(z, p − p_atm)
//! Ḣ_j = Dahl element at contraction speed r q̇_j, level F_c(p_a) + F_c(p_b)
//! ṗ_i = χ/V_i (R T ṁ_i − p_i V̇_i)         (Eq. 1)
//! ṁ_i = valve flow at s_i                  (Eq. 2, 3)
//! τ_v ṡ_i = clamp(u_i, −1, 1) − s_i        (spool position loop, first order)
//! ```
//!
//! With the joints clamped, q stays where it started and q̇ = 0; the
//! pressures still follow the valves, and τ_m is what a torque sensor in
//! the clamp would read.

use crate::drive::Drive;
use crate::pair::Stops;
use mckibben::hysteresis::{self, Friction};
use nalgebra::SMatrix;
use parameters::{Declared, Meta, Parameter, Violation, field, flag};
use pneumatics::chamber::pressure_rate;
use two_link::{Dynamics, Links};

const DEG: f64 = std::f64::consts::PI / 180.0;

pub const N: usize = 14;
pub const Q: usize = 0;
pub const DQ: usize = 2;
pub const P: usize = 4;
pub const S: usize = 8;
/// The friction of joint 1's pair, then joint 2's.
pub const FRICTION: usize = 12;

pub type State = [f64; N];

/// Everything the plant needs (SI; p_s gauge, pressures of the state absolute).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotParameters {
    pub links: Links,
    pub drive: Drive,
    pub stops: Stops,
    /// Viscous damping of each joint, N m s/rad.
    pub b_j: f64,
    /// Time constant of the spool's position loop, s.
    pub tau_v: f64,
    /// The muscles' friction and hysteresis (per muscle).
    pub friction: Friction,
}

impl RobotParameters {
    /// The set H-SPEC of docs/hildebrandt2005.md: the paper's values where it
    /// gives them, a consistent Festo-class placeholder for the rest.
    pub const H_SPEC: RobotParameters = RobotParameters {
        links: Links::H_SPEC,
        drive: Drive::H_SPEC,
        stops: Stops { q_max: 15.0 * DEG, k_stop: 1e4, c_stop: 50.0 },
        b_j: 0.5,
        tau_v: 1.0 / (2.0 * std::f64::consts::PI * 100.0),
        friction: Friction { on: false, f_h0: 2.0, a_h: 3e-5, delta_h: 1e-3 },
    };
}

const H: RobotParameters = RobotParameters::H_SPEC;

/// The plant's parameters: the links and drives (parts, with their own
/// tables), then the stops and the joints' own, with the names of the
/// plant FMU's interface.
impl Declared for RobotParameters {
    const DEFAULTS: RobotParameters = H;
    const PARAMETERS: &'static [Parameter<RobotParameters>] = &[
        Meta::real("q_max", "rad")
            .display("deg")
            .range(0.1 * DEG, 90.0 * DEG)
            .describe("Angle of the end stops of both joints, +-q_max")
            .source("[H05] \"±15 degree in the mapped adjustment\"")
            .of(field!(H, stops.q_max)),
        Meta::real("k_stop", "N.m/rad")
            .range(0.0, 1e6)
            .describe("Stiffness of the end stops (push only)")
            .source("[ASSUMED]")
            .of(field!(H, stops.k_stop)),
        Meta::real("c_stop", "N.m.s/rad")
            .range(0.0, 1e4)
            .describe("Damping of the end stops, while the joint presses in")
            .source("[ASSUMED]")
            .of(field!(H, stops.c_stop)),
        Meta::real("b_j", "N.m.s/rad")
            .range(0.0, 1e3)
            .describe("Viscous damping of each joint")
            .source("[ASSUMED] joint friction")
            .of(field!(H, b_j)),
        Meta::real("tau_v", "s")
            .display("ms")
            .range(1e-4, 1.0)
            .describe("Time constant of the spool's position loop (first order)")
            .source("[H05] about 100 Hz; first order [ASSUMED]")
            .of(field!(H, tau_v)),
        // Added after the FMU's other parameters (their value references are kept).
        hysteresis::HYSTERESIS.of(flag!(H, friction.on)),
        hysteresis::F_H0.of(field!(H, friction.f_h0)),
        hysteresis::A_H.of(field!(H, friction.a_h)),
        hysteresis::DELTA_H.of(field!(H, friction.delta_h)),
    ];

    fn from_lookup(get: impl Fn(&str) -> Result<f64, String>) -> Result<RobotParameters, String> {
        Ok(RobotParameters { links: Links::from_lookup(&get)?, drive: Drive::from_lookup(&get)?, ..parameters::own_from_lookup(&get)? })
    }

    fn values(&self) -> Vec<(&'static str, f64)> {
        [self.links.values(), self.drive.values(), parameters::own_values(self)].concat()
    }

    fn check(&self) -> Result<(), Violation> {
        self.links.check()?;
        self.drive.check()?;
        parameters::own_check(self)
    }
}

/// The inputs, held over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Valve commands (normalised, clamped to [−1, 1]).
    pub u: [f64; 4],
    /// External joint torques, N m.
    pub tau_ext: [f64; 2],
}

/// What the plant shows besides its state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// Muscle forces, N.
    pub force: [f64; 4],
    /// Joint torques of the muscles, N m.
    pub torque: [f64; 2],
    /// TCP position, m.
    pub tcp: [f64; 2],
}

/// The plant with its rigid-body constants derived once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Robot {
    pub parameters: RobotParameters,
    pub dynamics: Dynamics,
}

/// Contraction, its rate, and the four muscle forces at a state.
struct Muscles {
    z: [f64; 4],
    dz: [f64; 4],
    force: [f64; 4],
}

impl Robot {
    pub fn new(parameters: &RobotParameters) -> Robot {
        Robot { parameters: *parameters, dynamics: Dynamics::new(&parameters.links) }
    }

    /// The same robot with the supply gauge pressure `p_s` (the plant's
    /// input `p_supply`, when it is used).
    pub fn with_supply(mut self, p_s: f64) -> Robot {
        let d = &mut self.parameters.drive;
        d.p_s = p_s;
        d.ports.p_supply = p_s + d.ports.p_atm;
        self
    }

    fn muscles(&self, y: &State) -> Muscles {
        let d = &self.parameters.drive;
        let mut m = Muscles { z: [0.0; 4], dz: [0.0; 4], force: [0.0; 4] };
        for j in 0..2 {
            let (za, zb) = d.pair.contractions(y[Q + j]);
            let rate = d.pair.contraction_rate(y[DQ + j]);
            m.z[2 * j] = za;
            m.z[2 * j + 1] = zb;
            m.dz[2 * j] = rate;
            m.dz[2 * j + 1] = -rate;
        }
        for i in 0..4 {
            m.force[i] = d.muscle.force(m.z[i], y[P + i] - d.p_atm());
        }
        m
    }

    /// dy/dt under `inputs`; with `clamped` the joints do not move.
    pub fn rhs(&self, y: &State, inputs: &Inputs, clamped: bool) -> State {
        let par = &self.parameters;
        let d = &par.drive;
        let m = self.muscles(y);
        let mut dy = [0.0; N];
        if !clamped {
            let q = [y[Q], y[Q + 1]];
            let dq = [y[DQ], y[DQ + 1]];
            let mut tau = [0.0; 2];
            for j in 0..2 {
                // The friction H_j takes off muscle a's pull.
                tau[j] = d.pair.torque(m.force[2 * j] - y[FRICTION + j], m.force[2 * j + 1]) + par.stops.torque(q[j], dq[j])
                    - par.b_j * dq[j]
                    + inputs.tau_ext[j];
                // Muscle a contracts at l_n dz_a/dt = r q̇.
                let level = par.friction.level(y[P + 2 * j] - d.p_atm()) + par.friction.level(y[P + 2 * j + 1] - d.p_atm());
                dy[FRICTION + j] = par.friction.rate(y[FRICTION + j], d.pair.l_n * m.dz[2 * j], level).value;
            }
            let ddq = self.dynamics.acceleration(q, dq, tau);
            dy[Q] = dq[0];
            dy[Q + 1] = dq[1];
            dy[DQ] = ddq[0];
            dy[DQ + 1] = ddq[1];
        }
        for i in 0..4 {
            let p = y[P + i];
            let s = y[S + i];
            let (z, dz) = if clamped { (m.z[i], 0.0) } else { (m.z[i], m.dz[i]) };
            let v = d.muscle.volume(z);
            let dv = d.muscle.volume_slope(z) * dz;
            let mdot = d.valve.mass_flow(s, p, &d.ports);
            dy[P + i] = pressure_rate(p, v, dv, mdot, &d.ports.gas);
            dy[S + i] = (inputs.u[i].clamp(-1.0, 1.0) - s) / par.tau_v;
        }
        dy
    }

    /// Forces, joint torques and TCP at a state.
    pub fn observe(&self, y: &State) -> Observation {
        let d = &self.parameters.drive;
        let m = self.muscles(y);
        let kin = two_link::Kinematics::new(&self.parameters.links, two_link::Elbow::Positive);
        Observation {
            force: m.force,
            torque: [d.pair.torque(m.force[0], m.force[1]), d.pair.torque(m.force[2], m.force[3])],
            tcp: kin.tcp([y[Q], y[Q + 1]]),
        }
    }

    /// The state at rest at joint angles `q` with each pair's gauge
    /// pressures those that hold the gravity torque there with mean
    /// pressure `p_mean` (gauge), spools centred. The pressures are gauge
    /// in the result's `pressures` and absolute in the state.
    pub fn at_rest(&self, q: [f64; 2], p_mean: f64) -> Rest {
        let d = &self.parameters.drive;
        let g = self.dynamics.gravity(q);
        let mut pressures = [0.0; 4];
        for j in 0..2 {
            let (pa, pb) = d.holding_pressures(q[j], g[j], p_mean);
            pressures[2 * j] = pa;
            pressures[2 * j + 1] = pb;
        }
        Rest { state: self.with_pressures(q, pressures), pressures }
    }

    /// The state at rest at joint angles `q` with the given gauge pressures,
    /// spools centred (with clamped joints any pressures are a rest).
    pub fn with_pressures(&self, q: [f64; 2], pressures: [f64; 4]) -> State {
        let mut y = [0.0; N];
        y[Q] = q[0];
        y[Q + 1] = q[1];
        for i in 0..4 {
            y[P + i] = pressures[i] + self.parameters.drive.p_atm();
        }
        y
    }

    /// Kinetic energy of the arm plus, for each muscle, the energy of its
    /// air under the polytropic law, p V/(χ − 1), the work against the
    /// atmosphere, p_atm V, and the membrane's strain energy l_n ∫F dz (J).
    /// Conserved with closed, leak-free valves, no damping and no gravity
    /// while every muscle is taut and dV/dz = l_n A(z).
    pub fn energy(&self, y: &State) -> f64 {
        let d = &self.parameters.drive;
        let m = self.muscles(y);
        let chi = d.ports.gas.chi;
        let mut e = self.dynamics.kinetic_energy([y[Q], y[Q + 1]], [y[DQ], y[DQ + 1]]) + self.dynamics.potential_energy([y[Q], y[Q + 1]]);
        for i in 0..4 {
            let v = d.muscle.volume(m.z[i]);
            let membrane = match d.muscle.model {
                mckibben::polynomial::ForceModel::AreaMinusMembrane => d.muscle.membrane_integral(m.z[i]),
                mckibben::polynomial::ForceModel::Proportional => 0.0,
            };
            e += y[P + i] * v / (chi - 1.0) + d.p_atm() * v + d.pair.l_n * membrane;
        }
        e
    }
}

/// A start at rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rest {
    pub state: State,
    /// Gauge pressures of the four muscles, Pa.
    pub pressures: [f64; 4],
}

/// The plant with its inputs, as an autonomous system for `ode`.
pub struct Driven<'a> {
    pub robot: &'a Robot,
    pub inputs: Inputs,
    pub clamped: bool,
}

impl ode::System<N> for Driven<'_> {
    fn rhs(&self, y: &State) -> State {
        self.robot.rhs(y, &self.inputs, self.clamped)
    }

    /// By forward differences (the explicit integrator the plant uses
    /// does not need it; it completes the `ode` interface for the implicit
    /// ones).
    fn jacobian(&self, y: &State) -> SMatrix<f64, N, N> {
        let f0 = self.rhs(y);
        let mut j = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            let mut yk = *y;
            let e = 1e-7 * y[k].abs().max(if (P..S).contains(&k) { 1e5 } else { 1.0 });
            yk[k] += e;
            let fk = self.rhs(&yk);
            for i in 0..N {
                j[(i, k)] = (fk[i] - f0[i]) / e;
            }
        }
        j
    }
}

#[cfg(test)]
mod declaration {
    #[test]
    fn the_table_declares_every_field_once() {
        parameters::testing::check_table::<super::RobotParameters>(&["links", "drive"]);
    }
}
