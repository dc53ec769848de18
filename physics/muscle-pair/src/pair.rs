//! The pair as an ODE dy/dt = f(y, command) (docs/takosoglu2020.md §2):
//! arm, two muscles, the valve (or the two regulators), the lines and the
//! angle sensor's filter, the muscles' friction. One state layout for every
//! configuration; an element that is switched off keeps its states
//! constant.

use crate::parameters::{PairParameters, ValveMode};
use crate::valve::{Mpye, spool_command};
use mckibben::hysteresis::Friction;
use mckibben::tondu::Tondu;
use nalgebra::SMatrix;
use pneumatics::{Gas, chamber, iso6358};

pub const N: usize = 12;
/// Arm angle φ (rad), positive when muscle 1 contracts.
pub const PHI: usize = 0;
pub const OMEGA: usize = 1;
/// Absolute muscle pressures (muscle 1 on port 2, muscle 2 on port 4).
pub const P1: usize = 2;
pub const P2: usize = 3;
/// Normalised spool position, −1 (0 V) … 1 (10 V).
pub const S: usize = 4;
/// Absolute pressures in the lines' volumes at the valve ports.
pub const PL1: usize = 5;
pub const PL2: usize = 6;
/// The angle sensor's two low-pass stages; the second is the reading.
pub const F1: usize = 7;
pub const F2: usize = 8;
/// Regulated (absolute) pressures of the two regulators (valve mode 2).
pub const PR1: usize = 9;
pub const PR2: usize = 10;
/// Friction of the pair, N: muscle 1's friction force less muscle 2's, in
/// muscle 1's pull (`mckibben::hysteresis`, lumped; zero with it off).
pub const H: usize = 11;

pub type State = [f64; N];

/// The inputs, held over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// Valve voltage, V (valve mode 1).
    pub u: f64,
    /// Pressure commands of the regulators, Pa gauge (valve mode 2).
    pub p1_cmd: f64,
    pub p2_cmd: f64,
}

/// What the command means for the right-hand side, computed once a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setpoint {
    /// Spool command.
    pub s_cmd: f64,
    /// Absolute pressures the regulators aim at.
    pub p1_set: f64,
    pub p2_set: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Line {
    v: f64,
    c: f64,
    b: f64,
}

/// The pair with its derived constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MusclePair {
    pub law: Tondu,
    v_d: f64,
    l_c: f64,
    r_a: f64,
    inv_j: f64,
    b_v: f64,
    pub p_atm: f64,
    p_s: f64,
    pub gas: Gas,
    pub valve: Mpye,
    inv_tau_v: f64,
    line: Option<Line>,
    /// 1/τ_f, or 0 without a filter.
    filter_rate: f64,
    inv_tau_r: f64,
    c_reg: f64,
    b_cr: f64,
    pub mode: ValveMode,
    friction: Friction,
}

/// The quantities at one state that the FMU reports besides the states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// Muscle forces, N.
    pub f1: f64,
    pub f2: f64,
    /// Net mass flows into the muscles, kg/s.
    pub mdot1: f64,
    pub mdot2: f64,
    /// The angle as the sensor reports it.
    pub phi_m: f64,
}

/// Everything one evaluation computes, for the right-hand side and the
/// outputs alike.
struct Point {
    cos: f64,
    l: [f64; 2],
    force: [f64; 2],
    /// Mass flows into the muscles and into the lines' volumes.
    m_muscle: [f64; 2],
    m_line: [f64; 2],
}

impl MusclePair {
    pub fn new(p: &PairParameters) -> MusclePair {
        MusclePair {
            law: p.muscle.law(),
            v_d: p.v_d,
            l_c: p.l_c,
            r_a: p.r_a,
            inv_j: 1.0 / p.j,
            b_v: p.b_v,
            p_atm: p.p_atm,
            p_s: p.valve.p_s,
            gas: Gas { r: p.r_air, t: p.t_air, chi: p.chi, ..Gas::AIR },
            valve: Mpye::new(p),
            inv_tau_v: 1.0 / p.valve.tau_v,
            line: (p.line.v_line > 0.0).then_some(Line { v: p.line.v_line, c: p.line.c_line, b: p.line.b_line }),
            filter_rate: if p.tau_f > 0.0 { 1.0 / p.tau_f } else { 0.0 },
            inv_tau_r: 1.0 / p.regulator.tau_r,
            c_reg: p.regulator.c_reg,
            b_cr: p.valve.b_cr,
            mode: p.mode,
            friction: p.friction,
        }
    }

    /// The setpoint of a command: spool command and regulator targets
    /// (commands clipped to 0 … p_s gauge).
    pub fn setpoint(&self, c: &Command) -> Setpoint {
        Setpoint {
            s_cmd: spool_command(c.u),
            p1_set: self.p_atm + c.p1_cmd.clamp(0.0, self.p_s),
            p2_set: self.p_atm + c.p2_cmd.clamp(0.0, self.p_s),
        }
    }

    /// The same pair with the supply gauge pressure `p_s` (valve and
    /// regulators; the plant's input `p_supply`, when it is used).
    pub fn with_supply(self, p_s: f64) -> MusclePair {
        MusclePair { p_s, valve: self.valve.with_supply(self.p_atm + p_s), ..self }
    }

    /// Whether the muscles have friction (the state H moves).
    pub fn has_friction(&self) -> bool {
        self.friction.on
    }

    /// Muscle lengths at φ: l1 = l_c − r_a sin φ, l2 = l_c + r_a sin φ.
    pub fn lengths(&self, phi: f64) -> [f64; 2] {
        let s = phi.sin();
        [self.l_c - self.r_a * s, self.l_c + self.r_a * s]
    }

    /// Muscle volume with dead volume, m³.
    pub fn volume(&self, l: f64) -> f64 {
        self.law.volume(l) + self.v_d
    }

    /// Force of a muscle at length `l` and absolute pressure `p`.
    pub fn force(&self, l: f64, p: f64) -> f64 {
        self.law.force(l, p - self.p_atm)
    }

    /// Net flows out of the pressure sources (valve ports or regulators)
    /// into the nodes at absolute pressures q1, q2.
    fn source_flows(&self, y: &State, q1: f64, q2: f64) -> (f64, f64) {
        match self.mode {
            ValveMode::Mpye => self.valve.port_flows(&self.valve.edges(y[S]), q1, q2, &self.gas),
            ValveMode::Regulators => (
                iso6358::mass_flow(self.c_reg, self.b_cr, y[PR1], q1, &self.gas),
                iso6358::mass_flow(self.c_reg, self.b_cr, y[PR2], q2, &self.gas),
            ),
        }
    }

    fn point(&self, y: &State) -> Point {
        let (sin, cos) = mckibben::sin_cos(y[PHI]);
        let l = [self.l_c - self.r_a * sin, self.l_c + self.r_a * sin];
        let force = [self.force(l[0], y[P1]), self.force(l[1], y[P2])];
        let (m_muscle, m_line) = match &self.line {
            None => {
                let (a, b) = self.source_flows(y, y[P1], y[P2]);
                ([a, b], [0.0; 2])
            }
            Some(line) => {
                let (a, b) = self.source_flows(y, y[PL1], y[PL2]);
                let into1 = iso6358::mass_flow(line.c, line.b, y[PL1], y[P1], &self.gas);
                let into2 = iso6358::mass_flow(line.c, line.b, y[PL2], y[P2], &self.gas);
                ([into1, into2], [a - into1, b - into2])
            }
        };
        Point { cos, l, force, m_muscle, m_line }
    }

    /// dy/dt at the setpoint `sp`.
    pub fn rhs(&self, y: &State, sp: &Setpoint) -> State {
        self.rhs_under(y, sp, 0.0)
    }

    /// dy/dt at the setpoint `sp` with the external torque `tau_load` on the
    /// arm (positive turns it towards positive φ). The Jacobian does not
    /// depend on it.
    pub fn rhs_under(&self, y: &State, sp: &Setpoint, tau_load: f64) -> State {
        let pt = self.point(y);
        let omega = y[OMEGA];
        // The friction takes H off muscle 1's pull (and adds to muscle 2's).
        let torque = self.r_a * pt.cos * (pt.force[0] - pt.force[1] - y[H]);
        // dl1/dt = −r_a cos φ ω, dl2/dt = −dl1/dt.
        let dl1 = -self.r_a * pt.cos * omega;
        let dv1 = self.law.volume_slope(pt.l[0]) * dl1;
        let dv2 = -self.law.volume_slope(pt.l[1]) * dl1;
        let mut d = [0.0; N];
        d[PHI] = omega;
        d[OMEGA] = (torque - self.b_v * omega + tau_load) * self.inv_j;
        d[P1] = chamber::pressure_rate(y[P1], self.volume(pt.l[0]), dv1, pt.m_muscle[0], &self.gas);
        d[P2] = chamber::pressure_rate(y[P2], self.volume(pt.l[1]), dv2, pt.m_muscle[1], &self.gas);
        if let Some(line) = &self.line {
            // Rigid volumes: dp/dt = χ R T ṁ / V.
            d[PL1] = chamber::pressure_rate(y[PL1], line.v, 0.0, pt.m_line[0], &self.gas);
            d[PL2] = chamber::pressure_rate(y[PL2], line.v, 0.0, pt.m_line[1], &self.gas);
        }
        if self.filter_rate > 0.0 {
            d[F1] = (y[PHI] - y[F1]) * self.filter_rate;
            d[F2] = (y[F1] - y[F2]) * self.filter_rate;
        }
        // Muscle 1 contracts at −dl1/dt; the level is both muscles'.
        let level = self.friction.level(y[P1] - self.p_atm) + self.friction.level(y[P2] - self.p_atm);
        d[H] = self.friction.rate(y[H], -dl1, level).value;
        match self.mode {
            ValveMode::Mpye => d[S] = (sp.s_cmd - y[S]) * self.inv_tau_v,
            ValveMode::Regulators => {
                d[PR1] = (sp.p1_set - y[PR1]) * self.inv_tau_r;
                d[PR2] = (sp.p2_set - y[PR2]) * self.inv_tau_r;
            }
        }
        d
    }

    pub fn observe(&self, y: &State) -> Observation {
        let pt = self.point(y);
        Observation {
            f1: pt.force[0],
            f2: pt.force[1],
            mdot1: pt.m_muscle[0],
            mdot2: pt.m_muscle[1],
            phi_m: if self.filter_rate > 0.0 { y[F2] } else { y[PHI] },
        }
    }

    /// Forward-difference Jacobian (for implicit integrators), steps scaled
    /// to each state's magnitude.
    pub fn jacobian(&self, y: &State, sp: &Setpoint) -> SMatrix<f64, N, N> {
        let f0 = self.rhs(y, sp);
        let mut j = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            let h = 1e-7 * y[k].abs().max(if matches!(k, P1 | P2 | PL1 | PL2 | PR1 | PR2) { 1e5 } else { 1.0 });
            let mut yk = *y;
            yk[k] += h;
            let fk = self.rhs(&yk, sp);
            for i in 0..N {
                j[(i, k)] = (fk[i] - f0[i]) / h;
            }
        }
        j
    }
}

/// The pair with its command and the external torque held over one step,
/// for the integrators of `ode`.
pub struct Driven<'a> {
    pub pair: &'a MusclePair,
    pub setpoint: Setpoint,
    pub tau_load: f64,
}

impl ode::System<N> for Driven<'_> {
    fn rhs(&self, y: &State) -> State {
        self.pair.rhs_under(y, &self.setpoint, self.tau_load)
    }
    fn jacobian(&self, y: &State) -> SMatrix<f64, N, N> {
        self.pair.jacobian(y, &self.setpoint)
    }
}
