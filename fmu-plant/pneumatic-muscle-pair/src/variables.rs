//! The interface of PneumaticMusclePair: the one declaration from which
//! value references, modelDescription.xml and the documentation come. Names
//! are a contract; the defaults are the set P-CAL of `muscle-pair` (see
//! docs/takosoglu2020.md for their sources).

use fmi2_slave::units::display;
use fmi2_slave::{Unit, Variable, Vr, si};
use mckibben::ALPHA_NEUTRAL;
use muscle_pair::PairParameters;

/// The defaults.
const D: PairParameters = PairParameters::P_CAL;

/// Sonic conductance (ISO 6358), shown in the catalogues' L/(s bar).
pub const CONDUCTANCE: Unit = Unit::new("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0, 0, 0], &[display("L/(s.bar)", 1e8)]);

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::V,
    si::PA,
    si::RAD,
    si::RAD_PER_S,
    si::ONE,
    si::N,
    si::KG_PER_S,
    si::M,
    si::N_PER_M,
    si::M3,
    si::KG_M2,
    si::N_M_S_PER_RAD,
    CONDUCTANCE,
    si::S,
    si::J_PER_KG_K,
    si::K,
];

pub const U: Vr = 0;
pub const P1_CMD: Vr = 1;
pub const P2_CMD: Vr = 2;
pub const PHI: Vr = 3;
pub const PHI_M: Vr = 4;
pub const OMEGA: Vr = 5;
pub const P1: Vr = 6;
pub const P2: Vr = 7;
pub const S: Vr = 8;
pub const F1: Vr = 9;
pub const F2: Vr = 10;
pub const MDOT1: Vr = 11;
pub const MDOT2: Vr = 12;
pub const R0: Vr = 13;
pub const ALPHA0: Vr = 14;
pub const K_TL: Vr = 15;
pub const L_MAX: Vr = 16;
pub const L_N: Vr = 17;
pub const K_EL: Vr = 18;
pub const V_D: Vr = 19;
pub const L_C: Vr = 20;
pub const R_A: Vr = 21;
pub const J: Vr = 22;
pub const B_V: Vr = 23;
pub const P_S: Vr = 24;
pub const P_ATM: Vr = 25;
pub const C_MAX: Vr = 26;
pub const B_CR: Vr = 27;
pub const EPS_LEAK: Vr = 28;
pub const TAU_V: Vr = 29;
pub const CHI: Vr = 30;
pub const R_AIR: Vr = 31;
pub const T_AIR: Vr = 32;
pub const U_START: Vr = 33;
pub const VALVE: Vr = 34;
pub const G_V: Vr = 35;
pub const U_DB: Vr = 36;
pub const V_LINE: Vr = 37;
pub const C_LINE: Vr = 38;
pub const B_LINE: Vr = 39;
pub const TAU_F: Vr = 40;
pub const TAU_R: Vr = 41;
pub const C_REG: Vr = 42;
pub const P_START: Vr = 43;
pub const RTOL: Vr = 44;

/// Values of `valve`.
pub const VALVE_MPYE: i32 = 1;
pub const VALVE_REGULATORS: i32 = 2;

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

const fn par(vr: Vr, name: &'static str, start: f64, unit: &'static str, text: &'static str, src: &'static str) -> Variable {
    Variable::real(vr, name).parameter(start).unit(unit).describe(text).source(src)
}

pub static VARIABLES: [Variable; 45] = [
    Variable::real(U, "u")
        .input(5.0)
        .range(-100.0, 100.0)
        .unit("V")
        .describe("Valve voltage (valve = 1); 5 V closes every way, below 5 V muscle 1 fills; clipped to the valve's 0..10 V (the declared range refuses only what no command source delivers)"),
    Variable::real(P1_CMD, "p1_cmd")
        .input(2.5e5)
        .range(-1e7, 1e7)
        .unit("Pa")
        .display("bar")
        .nominal(1e5)
        .describe("Gauge pressure command of muscle 1's regulator (valve = 2; ignored otherwise); clipped to 0..p_s"),
    Variable::real(P2_CMD, "p2_cmd")
        .input(2.5e5)
        .range(-1e7, 1e7)
        .unit("Pa")
        .display("bar")
        .nominal(1e5)
        .describe("Gauge pressure command of muscle 2's regulator (valve = 2; ignored otherwise); clipped to 0..p_s"),
    out(PHI, "phi", "rad", "Arm angle, positive when muscle 1 contracts").display("deg"),
    out(PHI_M, "phi_m", "rad", "Arm angle as the angle sensor reports it (after its filter; phi when tau_f = 0)").display("deg"),
    out(OMEGA, "omega", "rad/s", "Angular velocity of the arm").display("deg/s"),
    out(P1, "p1", "Pa", "Gauge pressure in muscle 1 (on valve port 2)").display("bar").nominal(1e5),
    out(P2, "p2", "Pa", "Gauge pressure in muscle 2 (on valve port 4)").display("bar").nominal(1e5),
    out(S, "s", "1", "Normalised spool position: -1 at 0 V, 0 at 5 V, 1 at 10 V (0 with valve = 2)"),
    out(F1, "F1", "N", "Pulling force of muscle 1"),
    out(F2, "F2", "N", "Pulling force of muscle 2"),
    out(MDOT1, "mdot1", "kg/s", "Net mass flow into muscle 1").display("g/s").nominal(1e-3),
    out(MDOT2, "mdot2", "kg/s", "Net mass flow into muscle 2").display("g/s").nominal(1e-3),
    par(R0, "r0", D.muscle.r0, "m", "Braid radius at full extension (internal diameter Dn / 2)", "[T20 Table 1] Dn = 20 mm")
        .display("mm")
        .range(1e-3, 0.1),
    par(ALPHA0, "alpha0", D.muscle.alpha0, "rad", "Braid angle at full extension, below the neutral 54.7 deg", "[DERIVED] 775 N at 5 bar, eps = 0 [T20 Table 1]")
        .display("deg")
        .range(1e-3, ALPHA_NEUTRAL),
    par(K_TL, "k_tl", D.muscle.k, "1", "Contraction correction k of the Tondu-Lopez law", "[DERIVED] no force at L_min, 5 bar [T20 Table 1]")
        .range(0.1, 10.0),
    par(L_MAX, "L_max", D.muscle.l_max, "m", "Fully extended muscle length (reference of the contraction)", "[T20 Table 1]")
        .display("mm")
        .range(0.01, 10.0),
    par(L_N, "L_n", D.muscle.l_n, "m", "Nominal muscle length; the pre-tension spring pulls above it", "[T20 Table 1]")
        .display("mm")
        .range(0.01, 10.0),
    par(K_EL, "k_el", D.muscle.k_el, "N/m", "Stiffness of the pre-tension spring (bladder stretched beyond L_n)", "[ASSUMED]")
        .range(0.0, 1e6),
    par(V_D, "V_d", D.v_d, "m3", "Dead volume of each muscle (end fittings; tubing when there is no line)", "[ASSUMED]")
        .display("ml")
        .nominal(1e-5)
        .range(0.0, 1e-2),
    par(L_C, "l_c", D.l_c, "m", "Length of both muscles at phi = 0", "[ASSUMED]").display("mm").range(0.01, 10.0),
    par(R_A, "r_a", D.r_a, "m", "Attachment radius of the muscles on the arm", "[ASSUMED]").display("mm").range(1e-3, 10.0),
    par(J, "J", D.j, "kg.m2", "Moment of inertia of the arm about the pivot", "[ASSUMED]").range(1e-5, 1e3),
    par(B_V, "b_v", D.b_v, "N.m.s/rad", "Viscous damping of joint and muscles", "[CAL] P-CAL; 0.5 in P-NOM").range(0.0, 1e3),
    par(P_S, "p_s", D.valve.p_s, "Pa", "Supply gauge pressure (at most the muscles' 0.5 MPa)", "[T20 Table 1]")
        .display("bar")
        .nominal(1e5)
        .range(1e3, 5e5),
    par(P_ATM, "p_atm", D.p_atm, "Pa", "Atmospheric (exhaust) pressure, absolute", "[EXT]")
        .display("bar")
        .nominal(1e5)
        .range(5e4, 1.2e5),
    par(C_MAX, "C_max", D.valve.c_max, "m3/(s.Pa)", "Sonic conductance of a fully open valve edge", "[DERIVED] 700 l/min at 6 -> 5 bar(g), b = 0.32")
        .display("L/(s.bar)")
        .nominal(1e-8)
        .range(1e-12, 1e-5),
    par(B_CR, "b_cr", D.valve.b_cr, "1", "Critical pressure ratio of the valve edges and regulators", "[EXT] ISO 6358, large opening").range(0.0, 0.9),
    par(EPS_LEAK, "eps_leak", D.valve.eps_leak, "1", "Leakage conductance of every edge, as a fraction of g_v C_max", "[CAL] the 4.8..5.2 V band [T20 Sec. 4]")
        .range(1e-6, 1.0),
    par(TAU_V, "tau_v", D.valve.tau_v, "s", "Time constant of the spool (first-order, 100 Hz)", "[EXT] Festo MPYE")
        .display("ms")
        .range(1e-4, 1.0),
    par(CHI, "chi", D.chi, "1", "Polytropic exponent of the muscles' air", "[EXT] Hildebrandt et al. 2005").range(1.0, 1.4),
    par(R_AIR, "R_air", D.r_air, "J/(kg.K)", "Specific gas constant of air", "[EXT]").range(200.0, 500.0),
    par(T_AIR, "T_air", D.t_air, "K", "Air temperature", "[ASSUMED]").range(200.0, 400.0),
    par(U_START, "u_start", 5.0, "V", "Valve voltage the pair rests at when initialization ends (valve = 1)", "")
        .range(0.0, 10.0),
    Variable::integer(VALVE, "valve")
        .parameter(1.0)
        .range(1.0, 2.0)
        .describe("Valve: 1 = one 5/3 proportional flow valve (input u), 2 = two proportional pressure regulators (inputs p1_cmd, p2_cmd)"),
    par(G_V, "g_v", D.valve.g_v, "1", "Null flow gain factor: an edge opens g_v C_max per unit spool travel, up to C_max; leakage scales with it", "[CAL] P-CAL; 1 in P-NOM")
        .range(1.0, 100.0),
    par(U_DB, "u_db", D.valve.u_db, "V", "Dead band of the spool either side of 5 V", "[ASSUMED] 0").range(0.0, 2.0),
    par(V_LINE, "V_line", D.line.v_line, "m3", "Volume of the line between valve port and muscle (0: no line)", "[ASSUMED] 1 m of 4 mm ID tube; 0 in P-NOM")
        .display("ml")
        .nominal(1e-5)
        .range(0.0, 1e-2),
    par(C_LINE, "C_line", D.line.c_line, "m3/(s.Pa)", "Sonic conductance of the line", "[ASSUMED] 1 m of 4 mm ID tube")
        .display("L/(s.bar)")
        .nominal(1e-8)
        .range(1e-12, 1e-5),
    par(B_LINE, "b_line", D.line.b_line, "1", "Critical pressure ratio of the line", "[ASSUMED]").range(0.0, 0.9),
    par(TAU_F, "tau_f", D.tau_f, "s", "Time constant of each of the angle sensor's two low-pass stages (0: no filter)", "[CAL] P-CAL; 0 in P-NOM")
        .display("ms")
        .range(0.0, 10.0),
    par(TAU_R, "tau_r", D.regulator.tau_r, "s", "Time constant of the regulators' pressure response (valve = 2)", "[ASSUMED]")
        .display("ms")
        .range(1e-4, 10.0),
    par(C_REG, "C_reg", D.regulator.c_reg, "m3/(s.Pa)", "Sonic conductance (flow limit) of each regulator (valve = 2)", "[ASSUMED] the MPYE's C_max")
        .display("L/(s.bar)")
        .nominal(1e-8)
        .range(1e-12, 1e-5),
    par(P_START, "p_start", 2.5e5, "Pa", "Gauge pressure both muscles rest at when initialization ends (valve = 2)", "")
        .display("bar")
        .nominal(1e5)
        .range(0.0, 5e5),
    Variable::real(RTOL, "rtol")
        .parameter(1e-8)
        .unit("1")
        .range(1e-12, 1e-3)
        .describe(
            "Relative tolerance of the integrator (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1); a smaller tolerance \
             from fmi2SetupExperiment wins",
        ),
];
