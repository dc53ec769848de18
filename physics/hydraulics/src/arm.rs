//! The hydraulic McKibben arm of Meller et al. 2018 as an ODE
//! (docs/meller2018.md): states θ, ω, p_m, x_v, for bookkeeping V_in = ∫
//! Q_v dt (the oil delivered through the valve), and F_h, the muscles'
//! friction force (`mckibben::hysteresis`; constant zero with the friction
//! off). Right-hand side, analytic Jacobian, equilibrium and linearisation.

use crate::servovalve::{C_V_DISPLAY, C_V_UNIT, Flow, Valve};
use mckibben::hysteresis::{self, Friction};
use mckibben::{Kinematics, MuscleArmGeometry};
use nalgebra::{Matrix4, SMatrix};
use parameters::{Declared, Meta, Parameter, Violation, field, flag};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

pub const N: usize = 6;
pub const THETA: usize = 0;
pub const OMEGA: usize = 1;
pub const P_M: usize = 2;
pub const X_V: usize = 3;
pub const V_IN: usize = 4;
/// Friction force of all the muscles, N, positive while they contract.
pub const F_H: usize = 5;

pub type State = [f64; N];
pub type Jacobian = SMatrix<f64, N, N>;

/// The plant's parameters, SI (docs/meller2018.md, parameter table).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParameters {
    pub geometry: MuscleArmGeometry,
    pub theta_max: f64,
    pub m_load: f64,
    pub m_arm: f64,
    /// Arm length L (point load at L, uniform link of length L).
    pub length: f64,
    pub g: f64,
    pub b_v: f64,
    pub tau_c: f64,
    pub w_eps: f64,
    pub k_stop: f64,
    pub c_stop: f64,
    pub valve: Valve,
    pub beta_e: f64,
    pub v_h: f64,
    pub p_floor: f64,
    /// The muscles' friction and hysteresis (per muscle).
    pub friction: Friction,
}

impl PlantParameters {
    /// The calibrated nominal set M-CAL (Meller 2018 and docs/meller2018.md):
    /// the plant FMU's defaults.
    pub const M_CAL: PlantParameters = PlantParameters {
        geometry: MuscleArmGeometry::M_CAL,
        theta_max: 25.0 * (PI / 180.0),
        m_load: 4.54,
        m_arm: 0.5,
        length: 0.4182,
        g: 9.81,
        b_v: 3.4,
        tau_c: 0.5,
        w_eps: 0.01,
        k_stop: 5e3,
        c_stop: 50.0,
        valve: Valve { p_s: 7.6e5, p_t: 0.0, c_v: 7.062e-8, tau_v: 1.0 / (2.0 * PI * 10.0), q_sat: 4.0 / 6e4, g_l: 0.0, dp_reg: 2000.0 },
        beta_e: 6e6,
        v_h: 30e-6,
        p_floor: -0.9e5,
        friction: Friction { on: false, f_h0: 1.0, a_h: 1.5e-5, delta_h: 5e-4 },
    };

    /// M-STIFF: the paper's own physical assumptions (stiff oil, the
    /// power unit's flow rating, a light joint friction, no Coulomb
    /// friction), a what-if case (docs/meller2018.md section 5).
    pub const M_STIFF: PlantParameters = PlantParameters {
        beta_e: 1e9,
        b_v: 0.5,
        tau_c: 0.0,
        valve: Valve { q_sat: 15.1 / 6e4, ..PlantParameters::M_CAL.valve },
        ..PlantParameters::M_CAL
    };
}

const M: PlantParameters = PlantParameters::M_CAL;

/// The plant's parameters with the names of the plant FMU's interface,
/// SI, after the geometry's (a part); the defaults are M-CAL.
impl Declared for PlantParameters {
    const DEFAULTS: PlantParameters = M;
    const PARAMETERS: &'static [Parameter<PlantParameters>] = &[
        Meta::real("theta_max", "rad")
            .display("deg")
            .range(-90.0 * DEG, 90.0 * DEG)
            .describe("Upper end stop")
            .source("[ASSUMED] just above Fig. 6's range (+20°)")
            .of(field!(M, theta_max)),
        Meta::real("m_load", "kg")
            .above(0.0, 1e4)
            .describe("Point load at the arm's end")
            .source("[M18 p. 4] (10 lb)")
            .of(field!(M, m_load)),
        Meta::real("m_arm", "kg")
            .range(0.0, 1e4)
            .describe("Mass of the uniform link")
            .source("[ASSUMED] a uniform link")
            .of(field!(M, m_arm)),
        Meta::real("L", "m")
            .range(1e-3, 100.0)
            .describe("Arm length")
            .source("[DERIVED] g (m_load + m_arm/2) L/R = 578 N")
            .of(field!(M, length)),
        Meta::real("g", "m/s2")
            .above(0.0, 100.0)
            .describe("Gravitational acceleration")
            .source("[EXT] standard gravity; the gravity torque Mg = 19.652 N m")
            .of(field!(M, g)),
        Meta::real("b_v", "N.m.s/rad")
            .range(0.0, 1e6)
            .describe("Viscous friction of the joint")
            .source("[CAL] with β_e: the published PI Bode plot (−3 dB at 3/8 Hz, −11 dB at 1 Hz, −67° at 1/4 Hz)")
            .of(field!(M, b_v)),
        Meta::real("tau_c", "N.m")
            .range(0.0, 1e6)
            .describe("Coulomb friction torque")
            .source("[ASSUMED] joint and braid friction, about 2.5 % of the gravity torque; left out of the linearisation for tuning")
            .of(field!(M, tau_c)),
        Meta::real("w_eps", "rad/s")
            .range(1e-6, 1e3)
            .describe("Regularisation speed of the Coulomb friction, tanh(omega/w_eps)")
            .source("[ASSUMED] with tau_c")
            .of(field!(M, w_eps)),
        Meta::real("k_stop", "N.m/rad").range(0.0, 1e9).describe("Stiffness of the end stops").source("[ASSUMED]").of(field!(M, k_stop)),
        Meta::real("c_stop", "N.m.s/rad")
            .range(0.0, 1e7)
            .describe("Damping of the end stops (while pressing in)")
            .source("[ASSUMED]")
            .of(field!(M, c_stop)),
        Meta::real("p_s", "Pa")
            .display("bar")
            .range(1e3, 1e8)
            .describe("Supply gauge pressure")
            .source("[M18 p. 5] 110 psi")
            .of(field!(M, valve.p_s)),
        Meta::real("p_t", "Pa")
            .display("bar")
            .range(-1e5, 1e8)
            .describe("Tank gauge pressure")
            .source("[M18 §3.2]")
            .of(field!(M, valve.p_t)),
        Meta::real("c_v", C_V_UNIT)
            .nominal(1e-7)
            .display(C_V_DISPLAY.0)
            .range(1e-12, 1e-3)
            .describe("Valve flow coefficient")
            .source("[M18 §4.2] 1.34 L/min/(V √bar) (the datasheet would give 1.07)")
            .of(field!(M, valve.c_v)),
        Meta::real("tau_v", "s")
            .display("ms")
            .range(1e-5, 10.0)
            .describe("Spool time constant (10 Hz first-order lag)")
            .source("[M18 p. 12] 10 Hz as a first-order lag")
            .of(field!(M, valve.tau_v)),
        Meta::real("q_sat", "m3/s")
            .display("L/min")
            .range(1e-9, 1.0)
            .describe("Inflow limit of valve and pump")
            .source(
                "[CAL] target: the PI+FF step's rise time 0.61 s [M18 Table 2]; physically the saturation of valve and pump \
                 (Fig. 7a shows flow saturation; the step \"is in the highly nonlinear region\"). The upper bound from the data \
                 sheet is the power unit's 15.1 L/min",
            )
            .of(field!(M, valve.q_sat)),
        Meta::real("beta_e", "Pa")
            .nominal(1e7)
            .display("bar")
            .range(1e4, 1e12)
            .describe("Effective bulk modulus (oil, air, bladder, hoses)")
            .source("[CAL] with b_v (section 5)")
            .of(field!(M, beta_e)),
        Meta::real("V_h", "m3")
            .display("ml")
            .range(1e-9, 1.0)
            .describe("Hose and manifold volume")
            .source("[ASSUMED] hoses and manifold")
            .of(field!(M, v_h)),
        Meta::real("G_L", "m3/(s.Pa)")
            .range(0.0, 1e-6)
            .describe("Null leakage conductance of the valve")
            .source("[ASSUMED] critically centred, no leakage, as the paper assumes")
            .of(field!(M, valve.g_l)),
        Meta::real("dp_reg", "Pa")
            .display("bar")
            .range(1.0, 1e6)
            .describe("Regularisation pressure of the orifice square root")
            .source("[ASSUMED] regularisation of √Δp")
            .of(field!(M, valve.dp_reg)),
        Meta::real("p_floor", "Pa")
            .display("bar")
            .range(-1.01325e5, 1e8)
            .describe("Pressure floor (vapour and air release)")
            .source("[ASSUMED] below it the oil releases air and vapour")
            .of(field!(M, p_floor)),
        // Added after the FMU's other parameters (their value references are kept).
        hysteresis::HYSTERESIS.of(flag!(M, friction.on)),
        hysteresis::F_H0.of(field!(M, friction.f_h0)),
        hysteresis::A_H.of(field!(M, friction.a_h)),
        hysteresis::DELTA_H.of(field!(M, friction.delta_h)),
    ];

    /// The geometry (a part), then the plant's own parameters.
    fn from_lookup(get: impl Fn(&str) -> Result<f64, String>) -> Result<PlantParameters, String> {
        Ok(PlantParameters { geometry: MuscleArmGeometry::from_lookup(&get)?, ..parameters::own_from_lookup(&get)? })
    }

    fn values(&self) -> Vec<(&'static str, f64)> {
        [self.geometry.values(), parameters::own_values(self)].concat()
    }

    fn check(&self) -> Result<(), Violation> {
        self.geometry.check()?;
        parameters::own_check(self)
    }
}

/// What the valve's ports feed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ports {
    /// Port A feeds the muscles (the arm; the default).
    #[default]
    Muscles,
    /// Ports A and B connected to each other, the muscles shut off: the
    /// no-load flow test of [M18 §4.2]. The arm holds still at its start
    /// and q_v is the flow from A to B ([`Valve::no_load_flow`]).
    Connected,
}

/// The plant with its derived constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydraulicArm {
    kin: Kinematics,
    r: f64,
    theta_min: f64,
    theta_max: f64,
    /// Moment of inertia J = m_load L² + m_arm L²/3.
    pub inertia: f64,
    /// Gravity moment coefficient Mg = g (m_load L + m_arm L/2).
    pub gravity_moment: f64,
    b_v: f64,
    tau_c: f64,
    w_eps: f64,
    k_stop: f64,
    c_stop: f64,
    pub valve: Valve,
    beta_e: f64,
    v_h: f64,
    p_floor: f64,
    /// The friction element of one muscle, and the number of muscles.
    friction: Friction,
    muscles: f64,
    /// What the valve feeds.
    pub ports: Ports,
}

/// Quantities at one state that the FMU reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    pub q_v: f64,
    pub volume: f64,
    pub force: f64,
}

impl HydraulicArm {
    pub fn new(p: &PlantParameters) -> HydraulicArm {
        let l = p.length;
        HydraulicArm {
            kin: p.geometry.kinematics(),
            r: p.geometry.r,
            theta_min: p.geometry.theta0,
            theta_max: p.theta_max,
            inertia: p.m_load * l * l + p.m_arm * l * l / 3.0,
            gravity_moment: p.g * (p.m_load * l + p.m_arm * l / 2.0),
            b_v: p.b_v,
            tau_c: p.tau_c,
            w_eps: p.w_eps,
            k_stop: p.k_stop,
            c_stop: p.c_stop,
            valve: p.valve,
            beta_e: p.beta_e,
            v_h: p.v_h,
            p_floor: p.p_floor,
            friction: p.friction,
            muscles: p.geometry.n,
            ports: Ports::Muscles,
        }
    }

    /// The same plant with the valve's ports feeding `ports`.
    pub fn with_ports(self, ports: Ports) -> HydraulicArm {
        HydraulicArm { ports, ..self }
    }

    /// Whether the muscles have friction (the state F_h moves).
    pub fn has_friction(&self) -> bool {
        self.friction.on
    }

    /// The friction's rate at state `y` (all the muscles, one pressure).
    fn friction_rate(&self, y: &State, stroke_rate: f64) -> hysteresis::Rate {
        let level = self.muscles * self.friction.level(y[P_M]);
        self.friction.rate(y[F_H], stroke_rate * y[OMEGA], level)
    }

    /// The same arm with the supply gauge pressure `p_s` (the plant's
    /// input `p_supply`, when it is used).
    pub fn with_supply(self, p_s: f64) -> HydraulicArm {
        HydraulicArm { valve: Valve { p_s, ..self.valve }, ..self }
    }

    /// The supply gauge pressure p_s.
    pub fn supply(&self) -> f64 {
        self.valve.p_s
    }

    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    /// Pressure that holds the load at rest at θ: F R cos θ = Mg cos θ, so
    /// p = Mg / (R A_eff(x(θ))). Infinite where A_eff ≤ 0.
    pub fn holding_pressure(&self, theta: f64) -> f64 {
        self.holding_pressure_under(theta, 0.0)
    }

    /// The holding pressure with an external torque `tau_load` on the
    /// joint (positive lifts): F R cos θ = Mg cos θ − τ_load.
    pub fn holding_pressure_under(&self, theta: f64, tau_load: f64) -> f64 {
        let a = self.kin.at(theta).effective_area;
        let moment = if tau_load == 0.0 { self.gravity_moment } else { self.gravity_moment - tau_load / theta.cos() };
        if a > 0.0 { moment / (self.r * a) } else { f64::INFINITY }
    }

    /// The state of static equilibrium at θ (docs/meller2018.md): at rest, holding
    /// pressure, spool at the offset that cancels leakage.
    pub fn equilibrium(&self, theta: f64) -> State {
        self.equilibrium_under(theta, 0.0)
    }

    /// The equilibrium at θ under the external torque `tau_load`.
    pub fn equilibrium_under(&self, theta: f64, tau_load: f64) -> State {
        let p = self.holding_pressure_under(theta, tau_load);
        [theta, 0.0, p, self.valve.null_offset(p), 0.0, 0.0]
    }

    /// End-stop torque and its derivatives by θ and ω.
    fn stop(&self, theta: f64, omega: f64) -> (f64, f64, f64) {
        if theta < self.theta_min {
            let damp = if omega < 0.0 { self.c_stop } else { 0.0 };
            (-self.k_stop * (theta - self.theta_min) - damp * omega, -self.k_stop, -damp)
        } else if theta > self.theta_max {
            let damp = if omega > 0.0 { self.c_stop } else { 0.0 };
            (-self.k_stop * (theta - self.theta_max) - damp * omega, -self.k_stop, -damp)
        } else {
            (0.0, 0.0, 0.0)
        }
    }

    pub fn observe(&self, y: &State) -> Observation {
        let m = self.kin.at(y[THETA]);
        let q_v = match self.ports {
            Ports::Muscles => self.valve.flow(y[X_V], y[P_M]).q,
            Ports::Connected => self.valve.no_load_flow(y[X_V]).0,
        };
        Observation { q_v, volume: m.volume, force: y[P_M].max(0.0) * m.effective_area.max(0.0) }
    }

    /// dy/dt at valve command u.
    pub fn rhs(&self, y: &State, u: f64) -> State {
        self.rhs_under(y, u, 0.0)
    }

    /// dy/dt at valve command u with the external torque `tau_load` on the
    /// joint (positive lifts the arm). The Jacobian does not depend on it.
    pub fn rhs_under(&self, y: &State, u: f64, tau_load: f64) -> State {
        let (theta, omega, p, x_v) = (y[THETA], y[OMEGA], y[P_M], y[X_V]);
        let m = self.kin.at(theta);
        let force = p.max(0.0) * m.effective_area.max(0.0);
        let (stop, _, _) = self.stop(theta, omega);
        // The friction takes F_h off the muscles' pull.
        let torque =
            (force - y[F_H]) * m.stroke_rate - self.gravity_moment * m.cos - self.b_v * omega - self.tau_c * (omega / self.w_eps).tanh()
                + stop
                + tau_load;
        let (flow, q_v) = match self.ports {
            Ports::Muscles => {
                let f = self.valve.flow(x_v, p);
                (f, f.q)
            }
            Ports::Connected => (Flow { q: 0.0, dq_dp: 0.0, dq_dxv: 0.0 }, self.valve.no_load_flow(x_v).0),
        };
        let capacity = self.beta_e / (m.volume + self.v_h);
        let mut p_dot = capacity * (flow.q - m.effective_area * m.stroke_rate * omega);
        // Pressure floor (vapour and air release): the pressure does not fall below it.
        if p <= self.p_floor && p_dot < 0.0 {
            p_dot = 0.0;
        }
        let f_h_dot = self.friction_rate(y, m.stroke_rate).value;
        [omega, torque / self.inertia, p_dot, self.valve.spool_rate(u, x_v), q_v, f_h_dot]
    }

    /// ∂(dy/dt)/∂y at valve command u.
    pub fn jacobian(&self, y: &State, u: f64) -> Jacobian {
        let (theta, omega, p, x_v) = (y[THETA], y[OMEGA], y[P_M], y[X_V]);
        let m = self.kin.at(theta);
        let mut j = Jacobian::zeros();
        j[(THETA, OMEGA)] = 1.0;

        let pp = p.max(0.0);
        let (ap, dap) = if m.effective_area > 0.0 { (m.effective_area, m.effective_area_rate) } else { (0.0, 0.0) };
        let (_, dstop_dtheta, dstop_domega) = self.stop(theta, omega);
        // d(stroke rate)/dθ = −R sin θ
        let d_torque_dtheta =
            pp * (dap * m.stroke_rate - ap * self.r * m.sin) + y[F_H] * self.r * m.sin + self.gravity_moment * m.sin + dstop_dtheta;
        let th = (omega / self.w_eps).tanh();
        let d_torque_domega = -self.b_v - self.tau_c * (1.0 - th * th) / self.w_eps + dstop_domega;
        let d_torque_dp = if p > 0.0 { ap * m.stroke_rate } else { 0.0 };
        j[(OMEGA, THETA)] = d_torque_dtheta / self.inertia;
        j[(OMEGA, OMEGA)] = d_torque_domega / self.inertia;
        j[(OMEGA, P_M)] = d_torque_dp / self.inertia;
        j[(OMEGA, F_H)] = -m.stroke_rate / self.inertia;
        let fr = self.friction_rate(y, m.stroke_rate);
        j[(F_H, THETA)] = fr.d_speed * -self.r * m.sin * omega;
        j[(F_H, OMEGA)] = fr.d_speed * m.stroke_rate;
        j[(F_H, P_M)] = fr.d_level * self.muscles * self.friction.level_slope(p);
        j[(F_H, F_H)] = fr.d_force;

        let (flow, dqv_dxv) = match self.ports {
            Ports::Muscles => {
                let f = self.valve.flow(x_v, p);
                (f, f.dq_dxv)
            }
            Ports::Connected => (Flow { q: 0.0, dq_dp: 0.0, dq_dxv: 0.0 }, self.valve.no_load_flow(x_v).1),
        };
        let total = m.volume + self.v_h;
        let capacity = self.beta_e / total;
        let q_m = m.effective_area * m.stroke_rate * omega;
        let p_dot = capacity * (flow.q - q_m);
        if !(p <= self.p_floor && p_dot < 0.0) {
            // d/dθ [β/(V+V_h)] = −β/(V+V_h)² · dV/dθ, dV/dθ = A_eff R cos θ
            let dcap_dtheta = -capacity / total * m.effective_area * m.stroke_rate;
            let dqm_dtheta = (m.effective_area_rate * m.stroke_rate - m.effective_area * self.r * m.sin) * omega;
            j[(P_M, THETA)] = dcap_dtheta * (flow.q - q_m) - capacity * dqm_dtheta;
            j[(P_M, OMEGA)] = -capacity * m.effective_area * m.stroke_rate;
            j[(P_M, P_M)] = capacity * flow.dq_dp;
            j[(P_M, X_V)] = capacity * flow.dq_dxv;
        }
        let _ = u; // the spool rate is linear in x_v; u only shifts it
        j[(X_V, X_V)] = -1.0 / self.valve.tau_v;
        j[(V_IN, P_M)] = flow.dq_dp;
        j[(V_IN, X_V)] = dqv_dxv;
        j
    }

    /// Central-difference linearisation of (θ, ω, p_m, x_v) at the
    /// equilibrium at θ, valve command 0 (differences at x_v = 0 give the
    /// mean of the in- and outflow gains). Leave out Coulomb friction
    /// (τ_c = 0) to get the linearisation the tuning uses.
    pub fn linearise(&self, theta: f64) -> Matrix4<f64> {
        let y0 = self.equilibrium(theta);
        let steps = [1e-6, 1e-6, 1.0, 1e-4];
        let mut m = Matrix4::zeros();
        for k in 0..4 {
            let (mut yp, mut ym) = (y0, y0);
            yp[k] += steps[k];
            ym[k] -= steps[k];
            let (fp, fm) = (self.rhs(&yp, 0.0), self.rhs(&ym, 0.0));
            for i in 0..4 {
                m[(i, k)] = (fp[i] - fm[i]) / (2.0 * steps[k]);
            }
        }
        m
    }

    /// Keeps a state inside what the model allows after a numerical step:
    /// the pressure floor.
    pub fn project(&self, y: &mut State) {
        if y[P_M] < self.p_floor {
            y[P_M] = self.p_floor;
        }
    }
}

/// The arm with the valve command `u` and the external torque `tau_load`
/// held over one communication step, as the integrators of `ode` see it.
pub struct Driven<'a> {
    pub arm: &'a HydraulicArm,
    pub u: f64,
    pub tau_load: f64,
}

impl ode::System<N> for Driven<'_> {
    fn rhs(&self, y: &State) -> State {
        self.arm.rhs_under(y, self.u, self.tau_load)
    }
    fn jacobian(&self, y: &State) -> Jacobian {
        self.arm.jacobian(y, self.u)
    }
    fn project(&self, y: &mut State) -> bool {
        let before = y[P_M];
        self.arm.project(y);
        y[P_M] != before
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn the_table_declares_every_field_once() {
        parameters::testing::check_table::<PlantParameters>(&["geometry"]);
    }

    pub fn m_cal() -> PlantParameters {
        PlantParameters::M_CAL
    }

    #[test]
    fn derived_constants_match_spec_1_5() {
        let a = HydraulicArm::new(&m_cal());
        assert!((a.inertia - 0.8232).abs() < 1e-3, "{}", a.inertia);
        assert!((a.gravity_moment - 19.652).abs() < 2e-3, "{}", a.gravity_moment);
        // 578 N of static muscle tension at any angle [M18 p.5].
        assert!((a.gravity_moment / 0.034 - 578.0).abs() < 0.5);
    }

    #[test]
    fn holding_pressures_match_spec_1_6() {
        let a = HydraulicArm::new(&m_cal());
        for (deg, bar) in [(-40.0, 1.48), (-15.0, 1.98), (-10.0, 2.13), (-5.0, 2.31), (0.0, 2.52), (20.0, 3.80)] {
            let p = a.holding_pressure(deg * DEG) / 1e5;
            assert!((p / bar - 1.0).abs() < 0.01, "{deg} deg: {p} bar vs {bar}");
        }
        let heavy = HydraulicArm::new(&PlantParameters { m_load: 9.07, ..m_cal() });
        let p = heavy.holding_pressure(20.0 * DEG) / 1e5;
        assert!((p / 7.39 - 1.0).abs() < 0.01, "{p}");
    }

    #[test]
    fn equilibrium_is_at_rest() {
        let a = HydraulicArm::new(&m_cal());
        let y = a.equilibrium(-10.0 * DEG);
        let d = a.rhs(&y, 0.0);
        for (i, v) in d.iter().enumerate() {
            assert!(v.abs() < 1e-9, "component {i}: {v}");
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let params = PlantParameters {
            valve: Valve { g_l: 1e-13, ..m_cal().valve },
            friction: Friction { on: true, ..m_cal().friction },
            ..m_cal()
        };
        let a = HydraulicArm::new(&params);
        let states: [State; 4] = [
            [-0.2, 0.3, 2.1e5, 0.4, 0.0, 5.0],
            [0.1, -0.05, 3.2e5, -0.7, 1e-5, -12.0],
            [-0.72, -0.2, 1.0e5, 0.1, 0.0, 0.0], // below the lower stop
            [0.45, 0.4, 7.0e5, 2.0, 0.0, 30.0],  // above the upper stop
        ];
        for y in states {
            let j = a.jacobian(&y, 0.5);
            let scale = [1e-6, 1e-6, 1e-1, 1e-6, 1e-9, 1e-4];
            for k in 0..N {
                let (mut yp, mut ym) = (y, y);
                yp[k] += scale[k];
                ym[k] -= scale[k];
                let (fp, fm) = (a.rhs(&yp, 0.5), a.rhs(&ym, 0.5));
                for i in 0..N {
                    let fd = (fp[i] - fm[i]) / (2.0 * scale[k]);
                    let tol = 1e-5 * fd.abs().max(j[(i, k)].abs()) + 1e-9;
                    assert!((j[(i, k)] - fd).abs() <= tol, "y={y:?} d{i}/d{k}: {} vs {fd}", j[(i, k)]);
                }
            }
        }
    }

    /// The linearisation at -10 deg without Coulomb friction, as in docs/meller2018.md
    fn linearisation() -> nalgebra::Matrix4<f64> {
        HydraulicArm::new(&PlantParameters { tau_c: 0.0, ..m_cal() }).linearise(-10.0 * DEG)
    }

    #[test]
    fn linearisation_at_minus_10_degrees_matches_spec_1_6() {
        let m = linearisation();
        let spec =
            [((1, 0), -20.836), ((1, 1), -4.1301), ((1, 2), 1.10274e-4), ((2, 1), -2.50068e6), ((2, 3), 1.16842e6), ((3, 3), -62.832)];
        for ((i, k), want) in spec {
            assert!((m[(i, k)] / want - 1.0).abs() < 2e-3, "A[{i}][{k}] = {} vs {want}", m[(i, k)]);
        }
        assert!(m[(2, 2)].abs() < 1e-3 && m[(0, 1)] == 1.0);
        // The hydraulic mode: 2.74 Hz, damping ratio 0.12 (within 2 %).
        let ev = m.complex_eigenvalues();
        let mode = ev.iter().find(|e| e.im > 1.0).expect("an oscillatory mode");
        let wn = mode.norm();
        let (f, zeta) = (wn / (2.0 * PI), -mode.re / wn);
        assert!((f / 2.74 - 1.0).abs() < 0.02, "f = {f} Hz");
        assert!((zeta / 0.12 - 1.0).abs() < 0.02, "zeta = {zeta}");
        assert!(ev.iter().any(|e| e.norm() < 1e-6), "the integrating pole at 0");
        assert!(ev.iter().any(|e| (e.re + 62.832).abs() < 1e-3 && e.im.abs() < 1e-9), "the valve pole");
    }

    #[test]
    fn with_the_ports_connected_the_arm_holds_and_the_valve_flow_is_the_no_load_flow() {
        let a = HydraulicArm::new(&m_cal()).with_ports(Ports::Connected);
        let mut y = a.equilibrium(-10.0 * DEG);
        y[X_V] = 0.3;
        let d = a.rhs(&y, 0.3);
        assert_eq!(&d[..3], &[0.0, 0.0, 0.0][..], "the muscles are shut off");
        assert_eq!(d[V_IN], a.valve.no_load_flow(0.3).0);
        assert_eq!(a.observe(&y).q_v, d[V_IN]);
        let j = a.jacobian(&y, 0.3);
        let h = 1e-7;
        let (mut yp, mut ym) = (y, y);
        yp[X_V] += h;
        ym[X_V] -= h;
        let fd = (a.rhs(&yp, 0.3)[V_IN] - a.rhs(&ym, 0.3)[V_IN]) / (2.0 * h);
        assert!((j[(V_IN, X_V)] - fd).abs() < 1e-6 * fd.abs());
        assert_eq!(j[(P_M, X_V)], 0.0);
        // The default feeds the muscles.
        assert_eq!(HydraulicArm::new(&m_cal()).ports, Ports::Muscles);
    }

    #[test]
    fn floor_stops_the_pressure_falling() {
        let a = HydraulicArm::new(&m_cal());
        // Valve closed, arm rising: the muscles' volume grows and the pressure
        // would fall further, but it is at the floor.
        let y = [-0.2, 1.0, -0.9e5, 0.0, 0.0, 0.0];
        assert_eq!(a.rhs(&y, 0.0)[P_M], 0.0);
        assert!(a.rhs(&[-0.2, 1.0, -0.8e5, 0.0, 0.0, 0.0], 0.0)[P_M] < 0.0);
        // Below the tank pressure with the tank edge open, oil flows back in.
        assert!(a.rhs(&[-0.2, 0.0, -0.9e5, -10.0, 0.0, 0.0], -10.0)[P_M] > 0.0);
        let mut z = [-0.2, 0.0, -1.0e5, 0.0, 0.0, 0.0];
        a.project(&mut z);
        assert_eq!(z[P_M], -0.9e5);
    }
}
