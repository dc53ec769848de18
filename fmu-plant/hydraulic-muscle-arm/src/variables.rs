//! The interface of HydraulicMuscleArm: the one declaration from which value
//! references, modelDescription.xml and the documentation come. Names are a
//! contract; the defaults are the M-CAL set of `hydraulics` (see
//! docs/meller2018.md for their sources).

use fmi2_slave::units::display;
use fmi2_slave::{Unit, Variable, Vr, si};
use hydraulics::PlantParameters;
use hydraulics::servovalve::{C_V_DISPLAY, C_V_UNIT as C_V_UNIT_NAME};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
/// The defaults.
const M: PlantParameters = PlantParameters::M_CAL;

/// The valve flow coefficient's unit (see `hydraulics::servovalve`).
const C_V_UNIT: Unit = Unit { name: C_V_UNIT_NAME, base: None, display: &[display(C_V_DISPLAY.0, C_V_DISPLAY.1)] };

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::V,
    si::RAD,
    si::RAD_PER_S,
    si::PA,
    si::M3_PER_S,
    si::M3,
    si::N,
    si::M,
    si::KG,
    si::M_PER_S2,
    si::N_M_S_PER_RAD,
    si::N_M,
    si::N_M_PER_RAD,
    C_V_UNIT,
    si::S,
    si::M3_PER_S_PA,
    si::ONE,
];

pub const U_V: Vr = 0;
pub const THETA: Vr = 1;
pub const THETA_ENC: Vr = 2;
pub const OMEGA: Vr = 3;
pub const P_M: Vr = 4;
pub const Q_V: Vr = 5;
pub const X_V: Vr = 6;
pub const V_M: Vr = 7;
pub const F_M: Vr = 8;
pub const V_IN: Vr = 9;
pub const N: Vr = 10;
pub const L0: Vr = 11;
pub const R0: Vr = 12;
pub const ALPHA0: Vr = 13;
pub const R: Vr = 14;
pub const THETA0: Vr = 15;
pub const THETA_MAX: Vr = 16;
pub const M_LOAD: Vr = 17;
pub const M_ARM: Vr = 18;
pub const L: Vr = 19;
pub const G: Vr = 20;
pub const B_V: Vr = 21;
pub const TAU_C: Vr = 22;
pub const W_EPS: Vr = 23;
pub const K_STOP: Vr = 24;
pub const C_STOP: Vr = 25;
pub const P_S: Vr = 26;
pub const P_T: Vr = 27;
pub const C_V: Vr = 28;
pub const TAU_V: Vr = 29;
pub const Q_SAT: Vr = 30;
pub const BETA_E: Vr = 31;
pub const V_H: Vr = 32;
pub const G_L: Vr = 33;
pub const DP_REG: Vr = 34;
pub const P_FLOOR: Vr = 35;
pub const ENC_COUNTS: Vr = 36;
pub const THETA_START: Vr = 37;
pub const SOLVER: Vr = 38;
pub const RTOL: Vr = 39;
pub const H_FIXED: Vr = 40;
pub const LOAD: Vr = 41;

/// Values of `load`: what the valve's port A feeds.
pub const LOAD_MUSCLES: i32 = 0;
pub const LOAD_PORTS_CONNECTED: i32 = 1;

/// Values of `solver`.
pub const SOLVER_DOPRI5: i32 = 1;
pub const SOLVER_RODAS4: i32 = 2;
pub const SOLVER_RK4_FIXED: i32 = 3;
pub const SOLVER_RODAS4_FIXED: i32 = 4;

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

const fn par(vr: Vr, name: &'static str, start: f64, unit: &'static str, text: &'static str, src: &'static str) -> Variable {
    Variable::real(vr, name).parameter(start).unit(unit).describe(text).source(src)
}

pub static VARIABLES: [Variable; 42] = [
    Variable::real(U_V, "u_v")
        .input(0.0)
        .range(-100.0, 100.0)
        .unit("V")
        .describe("Valve command; beyond the valve's input range of +-10 V [M18 4.2] it saturates (clipped); the declared range refuses only what no command source delivers"),
    out(THETA, "theta", "rad", "Arm angle from horizontal, up positive").display("deg"),
    out(THETA_ENC, "theta_enc", "rad", "Arm angle as the encoder reports it (quantised to 2 pi/enc_counts)")
        .display("deg"),
    out(OMEGA, "omega", "rad/s", "Angular velocity of the arm").display("deg/s"),
    out(P_M, "p_m", "Pa", "Gauge pressure common to all muscles (sensor)").display("bar").nominal(1e5),
    out(Q_V, "q_v", "m3/s", "Valve flow into the muscles (positive = filling)").display("L/min").nominal(1e-4),
    out(X_V, "x_v", "V", "Spool position as an equivalent voltage"),
    out(V_M, "V_m", "m3", "Total volume of the muscles").display("ml").nominal(1e-4),
    out(F_M, "F_m", "N", "Total muscle tension"),
    out(V_IN, "V_in", "m3", "Oil volume delivered through the valve since initialization (integral of q_v)")
        .display("ml")
        .nominal(1e-4),
    Variable::integer(N, "N")
        .parameter(M.geometry.n)
        .range(1.0, 1000.0)
        .describe("Number of muscles in parallel")
        .source("[M18 p.5]"),
    par(L0, "l0", M.geometry.l0, "m", "Active muscle length at rest", "[M18 p.5] 7 in").display("mm").range(1e-3, 10.0),
    par(R0, "r0", M.geometry.r0, "m", "Initial muscle radius", "[ASSUMED] half the bladder OD 12.7 mm [M18 p.5]")
        .display("mm").range(1e-4, 1.0),
    par(ALPHA0, "alpha0", M.geometry.alpha0, "rad", "Initial braid angle, below the neutral 54.7 deg", "[M18 4.1] fit to Fig. 6")
        .range(0.0, 54.735_610_317_245_35 * DEG)
        .display("deg"),
    par(R, "R", M.geometry.r, "m", "Moment arm of the muscle attachment", "[ASSUMED] 33.5 mm stroke over -40..+20 deg")
        .display("mm").range(1e-3, 10.0),
    par(THETA0, "theta0", M.geometry.theta0, "rad", "Angle at rest length of the muscles; lower end stop", "[ASSUMED] Fig. 6")
        .range(-90.0 * DEG, 90.0 * DEG)
        .display("deg"),
    par(THETA_MAX, "theta_max", M.theta_max, "rad", "Upper end stop", "[ASSUMED]")
        .range(-90.0 * DEG, 90.0 * DEG)
        .display("deg"),
    par(M_LOAD, "m_load", M.m_load, "kg", "Point load at the arm's end", "[M18 p.4] 10 lb").range(0.0, 1e4),
    par(M_ARM, "m_arm", M.m_arm, "kg", "Mass of the uniform link", "[ASSUMED]").range(0.0, 1e4),
    par(L, "L", M.length, "m", "Arm length", "[DERIVED] g (m_load + m_arm/2) L / R = 578 N").range(1e-3, 100.0),
    par(G, "g", M.g, "m/s2", "Gravitational acceleration", "(Mg = 19.652 N m)").range(0.0, 100.0),
    par(B_V, "b_v", M.b_v, "N.m.s/rad", "Viscous friction of the joint", "[CAL] with beta_e").range(0.0, 1e6),
    par(TAU_C, "tau_c", M.tau_c, "N.m", "Coulomb friction torque", "[ASSUMED]").range(0.0, 1e6),
    par(W_EPS, "w_eps", M.w_eps, "rad/s", "Regularisation speed of the Coulomb friction, tanh(omega/w_eps)", "[ASSUMED]")
        .range(1e-6, 1e3),
    par(K_STOP, "k_stop", M.k_stop, "N.m/rad", "Stiffness of the end stops", "[ASSUMED]").range(0.0, 1e9),
    par(C_STOP, "c_stop", M.c_stop, "N.m.s/rad", "Damping of the end stops (while pressing in)", "[ASSUMED]").range(0.0, 1e7),
    par(P_S, "p_s", M.valve.p_s, "Pa", "Supply gauge pressure", "[M18 p.5] 110 psi").display("bar").range(1e3, 1e8),
    par(P_T, "p_t", M.valve.p_t, "Pa", "Tank gauge pressure", "[M18 3.2]").display("bar").range(-1e5, 1e8),
    par(C_V, "c_v", M.valve.c_v, C_V_UNIT_NAME, "Valve flow coefficient", "[M18 4.2] 1.34 L/min/(V sqrt(bar))")
        .nominal(1e-7)
        .display("L/(min.V.bar0.5)").range(1e-12, 1e-3),
    par(TAU_V, "tau_v", M.valve.tau_v, "s", "Spool time constant (10 Hz first-order lag)", "[M18 p.12]")
        .display("ms").range(1e-5, 10.0),
    par(Q_SAT, "q_sat", M.valve.q_sat, "m3/s", "Inflow limit of valve and pump", "[CAL] PI+FF step rise 0.61 s")
        .display("L/min").range(1e-9, 1.0),
    par(BETA_E, "beta_e", M.beta_e, "Pa", "Effective bulk modulus (oil, air, bladder, hoses)", "[CAL]")
        .nominal(1e7)
        .display("bar").range(1e4, 1e12),
    par(V_H, "V_h", M.v_h, "m3", "Hose and manifold volume", "[ASSUMED]").display("ml").range(1e-9, 1.0),
    par(G_L, "G_L", M.valve.g_l, "m3/(s.Pa)", "Null leakage conductance of the valve", "[ASSUMED] critically centred")
        .range(0.0, 1e-6),
    par(DP_REG, "dp_reg", M.valve.dp_reg, "Pa", "Regularisation pressure of the orifice square root", "[ASSUMED] 0.02 bar")
        .display("bar").range(1.0, 1e6),
    par(P_FLOOR, "p_floor", M.p_floor, "Pa", "Pressure floor (vapour and air release)", "[ASSUMED]").display("bar").range(-1.01325e5, 1e8),
    Variable::integer(ENC_COUNTS, "enc_counts")
        .parameter(10000.0)
        .range(1.0, 1e9)
        .describe("Encoder counts per revolution (2500 CPR decoded x4)")
        .source("[M18 p.5], [ASSUMED x4]"),
    par(THETA_START, "theta_start", -10.0 * DEG, "rad", "Start angle: the arm starts at rest in static equilibrium there", "")
        .range(-90.0 * DEG, 90.0 * DEG)
        .display("deg"),
    Variable::integer(SOLVER, "solver")
        .parameter(1.0)
        .range(1.0, 4.0)
        .describe(
            "Integrator: 1 = Dormand-Prince 5(4) adaptive, 2 = Rosenbrock RODAS 4(3) adaptive (stiff sets such as \
             M-STIFF), 3 = RK4 fixed step, 4 = RODAS fixed step (real time)",
        ),
    Variable::real(RTOL, "rtol")
        .parameter(1e-8)
        .range(1e-14, 1e-2)
        .unit("1")
        .describe("Relative tolerance of the adaptive integrators (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1 V, 0.1 L); a smaller tolerance from fmi2SetupExperiment wins"),
    par(H_FIXED, "h_fixed", 2.5e-4, "s", "Largest substep of the fixed-step integrators", "")
        .range(1e-7, 1.0)
        .display("ms"),
    Variable::integer(LOAD, "load")
        .parameter(0.0)
        .range(0.0, 1.0)
        .describe(
            "What the valve feeds: 0 = the muscles (the arm), 1 = ports A and B connected, the muscles shut off \
             (the no-load flow test of [M18 4.2]; the arm holds still and q_v is the flow from A to B)",
        )
        .source("[M18 4.2]"),
];
