//! The pair's parameters, SI (pressures: `p_atm` absolute, `p_s` gauge),
//! and the two named sets of docs/takosoglu2020.md: P-NOM (the proposed
//! physical plant, every calibration element neutral) and P-CAL (the rig's
//! lines, valve gain, sensor filter and damping, calibrated to the paper's
//! identification).

use mckibben::ALPHA_NEUTRAL;
use mckibben::hysteresis::{self, Friction};
use mckibben::tondu::TonduLopez;
use parameters::{Choice, Choices, Declared, Meta, Parameter, field, flag};
use std::f64::consts::PI;

/// Which valve feeds the muscles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValveMode {
    /// 1: one 5/3 proportional flow valve (Festo MPYE), input `u`.
    Mpye,
    /// 2: one proportional pressure regulator per muscle, inputs `p1_cmd`,
    /// `p2_cmd`.
    Regulators,
}

impl ValveMode {
    /// The codes of the `valve` parameter.
    pub const CHOICES: Choices = Choices {
        type_name: "ValveKind",
        description: "What feeds the muscles",
        items: &[
            Choice { value: 1, name: "mpye", label: "one 5/3 proportional flow valve (MPYE)" },
            Choice { value: 2, name: "regulators", label: "two proportional pressure regulators" },
        ],
    };

    pub fn from_parameter(v: i32) -> Option<ValveMode> {
        match v {
            1 => Some(ValveMode::Mpye),
            2 => Some(ValveMode::Regulators),
            _ => None,
        }
    }

    /// The code of [`ValveMode::from_parameter`].
    pub fn code(self) -> f64 {
        match self {
            ValveMode::Mpye => 1.0,
            ValveMode::Regulators => 2.0,
        }
    }
}

/// The 5/3 valve: edge conductances that open with the spool (docs §2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValveParameters {
    /// Supply pressure, gauge.
    pub p_s: f64,
    /// Sonic conductance of a fully open edge, m³/(s Pa).
    pub c_max: f64,
    /// Critical pressure ratio of the edges (and of the regulators).
    pub b_cr: f64,
    /// Leakage conductance of every edge as a fraction of the null flow
    /// gain (g_v C_max).
    pub eps_leak: f64,
    /// Spool time constant, s.
    pub tau_v: f64,
    /// Null flow gain factor g_v ≥ 1: an edge opens with g_v C_max per unit
    /// of spool travel and saturates at C_max.
    pub g_v: f64,
    /// Dead band of the spool, V either side of 5 V.
    pub u_db: f64,
}

/// The pneumatic line between the valve and each muscle: a volume at the
/// valve's port and a restriction to the muscle. `v_line = 0` removes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineParameters {
    pub v_line: f64,
    /// Sonic conductance of the line, m³/(s Pa).
    pub c_line: f64,
    pub b_line: f64,
}

/// The two proportional pressure regulators of valve mode 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegulatorParameters {
    /// Time constant of the regulated pressure, s.
    pub tau_r: f64,
    /// Sonic conductance of the regulator's output (its flow limit).
    pub c_reg: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairParameters {
    pub muscle: TonduLopez,
    /// Dead volume of each muscle (fittings, and in P-NOM the tubing), m³.
    pub v_d: f64,
    /// Muscle length at φ = 0.
    pub l_c: f64,
    /// Attachment radius on the arm.
    pub r_a: f64,
    /// Moment of inertia of the arm, kg m².
    pub j: f64,
    /// Viscous damping of the joint and the muscles, N m s/rad.
    pub b_v: f64,
    /// Atmospheric pressure, absolute.
    pub p_atm: f64,
    /// Polytropic exponent, gas constant J/(kg K), air temperature K.
    pub chi: f64,
    pub r_air: f64,
    pub t_air: f64,
    pub valve: ValveParameters,
    pub line: LineParameters,
    /// Time constant of each of the angle sensor's two low-pass stages
    /// (0: no filter), s.
    pub tau_f: f64,
    pub regulator: RegulatorParameters,
    pub mode: ValveMode,
    /// The muscles' friction and hysteresis (per muscle).
    pub friction: Friction,
}

/// PAM-20-330 fitted by [`TonduLopez::fit`] to Table 1 of the paper (775 N
/// at ε = 0 and zero force at L_min, both at 5 bar(g)); a test checks that
/// the fit gives these digits.
pub const ALPHA0: f64 = 0.526_004_044_892_576_4;
pub const K_TL: f64 = 1.135_714_775_098_088_3;

impl PairParameters {
    /// P-NOM: the proposed physical plant (docs/takosoglu2020.md §3), every
    /// calibration element neutral.
    pub const P_NOM: PairParameters = PairParameters {
        muscle: TonduLopez { r0: 0.01, alpha0: ALPHA0, k: K_TL, l_max: 0.41, l_n: 0.33, k_el: 1000.0 },
        v_d: 20e-6,
        l_c: 0.35,
        r_a: 0.10,
        j: 0.05,
        b_v: 0.5,
        p_atm: 1.013e5,
        chi: 1.26,
        r_air: 287.0,
        t_air: 293.15,
        valve: ValveParameters {
            p_s: 5e5,
            c_max: 2.72e-8,
            b_cr: 0.32,
            eps_leak: 0.015,
            tau_v: 1.0 / (2.0 * PI * 100.0),
            g_v: 1.0,
            u_db: 0.0,
        },
        line: LineParameters { v_line: 0.0, c_line: 1e-8, b_line: 0.3 },
        tau_f: 0.0,
        regulator: RegulatorParameters { tau_r: 0.02, c_reg: 2.72e-8 },
        mode: ValveMode::Mpye,
        friction: Friction { on: false, f_h0: 2.0, a_h: 3e-5, delta_h: 1e-3 },
    };

    /// P-CAL: P-NOM with the rig's lines, valve gain, sensor filter and
    /// damping (docs/takosoglu2020.md §4), the FMU's defaults.
    pub const P_CAL: PairParameters = PairParameters {
        v_d: 5e-6,
        valve: ValveParameters { g_v: 4.43, ..PairParameters::P_NOM.valve },
        line: LineParameters { v_line: 12.57e-6, c_line: 1e-8, b_line: 0.3 },
        tau_f: 0.0826,
        ..PairParameters::P_NOM
    };
}

const D: PairParameters = PairParameters::P_CAL;

/// The pair's parameters with the names of the plant FMU's interface, SI;
/// the defaults are P-CAL. The order is the FMU's: the valve mode and the
/// elements after it were added later, behind the FMU's own `u_start`.
impl Declared for PairParameters {
    const DEFAULTS: PairParameters = D;
    const PARAMETERS: &'static [Parameter<PairParameters>] = &[
        Meta::real("r0", "m")
            .display("mm")
            .range(1e-3, 0.1)
            .describe("Braid radius at full extension (internal diameter Dn / 2)")
            .source("[T20 Table 1] internal diameter 20 mm, taken as the braid radius at L_max")
            .of(field!(D, muscle.r0)),
        Meta::real("alpha0", "rad")
            .display("deg")
            .range(1e-3, ALPHA_NEUTRAL)
            .describe("Braid angle at full extension, below the neutral 54.7 deg")
            .source("[DERIVED] 775 N at ε = 0, 5 bar(g) [T20 Table 1]")
            .of(field!(D, muscle.alpha0)),
        Meta::real("k_tl", "1")
            .range(0.1, 10.0)
            .describe("Contraction correction k of the Tondu-Lopez law")
            .source("[DERIVED] no force at L_min = 290 mm, 5 bar(g) [T20 Table 1]")
            .of(field!(D, muscle.k)),
        Meta::real("L_max", "m")
            .display("mm")
            .range(0.01, 10.0)
            .describe("Fully extended muscle length (reference of the contraction)")
            .source("[T20 Table 1]")
            .of(field!(D, muscle.l_max)),
        Meta::real("L_n", "m")
            .display("mm")
            .range(0.01, 10.0)
            .describe("Nominal muscle length; the pre-tension spring pulls above it")
            .source("[T20 Table 1]")
            .of(field!(D, muscle.l_n)),
        Meta::real("k_el", "N/m")
            .range(0.0, 1e6)
            .describe("Stiffness of the pre-tension spring (bladder stretched beyond L_n)")
            .source("[ASSUMED] the bladder's pre-tension beyond L_n")
            .of(field!(D, muscle.k_el)),
        Meta::real("V_d", "m3")
            .display("ml")
            .nominal(1e-5)
            .range(0.0, 1e-2)
            .describe("Dead volume of each muscle (end fittings; tubing when there is no line)")
            .source("[ASSUMED] P-NOM: tubing and fittings of each muscle; P-CAL: the fittings, the tubing being the line")
            .of(field!(D, v_d)),
        Meta::real("l_c", "m")
            .display("mm")
            .range(0.01, 10.0)
            .describe("Length of both muscles at phi = 0")
            .source("[ASSUMED] both muscles half way between L_min and L_max at φ = 0")
            .of(field!(D, l_c)),
        Meta::real("r_a", "m")
            .display("mm")
            .range(1e-3, 10.0)
            .describe("Attachment radius of the muscles on the arm")
            .source("[ASSUMED] ±37° from L_min to L_max")
            .of(field!(D, r_a)),
        Meta::real("J", "kg.m2")
            .range(1e-5, 1e3)
            .describe("Moment of inertia of the arm about the pivot")
            .source("[ASSUMED] a stainless pivot arm")
            .of(field!(D, j)),
        Meta::real("b_v", "N.m.s/rad")
            .range(0.0, 1e3)
            .describe("Viscous damping of joint and muscles")
            .source("[ASSUMED] 0.5 (joint and muscle damping) in P-NOM; [CAL] in P-CAL")
            .of(field!(D, b_v)),
        Meta::real("p_s", "Pa")
            .display("bar")
            .nominal(1e5)
            .range(1e3, 5e5)
            .describe("Supply gauge pressure (at most the muscles' 0.5 MPa)")
            .source("[T20 Table 1] the muscles' 0.5 MPa")
            .of(field!(D, valve.p_s)),
        Meta::real("p_atm", "Pa")
            .display("bar")
            .nominal(1e5)
            .range(5e4, 1.2e5)
            .describe("Atmospheric (exhaust) pressure, absolute")
            .source("[EXT]")
            .of(field!(D, p_atm)),
        Meta::real("C_max", "m3/(s.Pa)")
            .display("L/(s.bar)")
            .nominal(1e-8)
            .range(1e-12, 1e-5)
            .describe("Sonic conductance of a fully open valve edge")
            .source("[DERIVED] 700 l/min (ANR) at 6 → 5 bar(g) with b = 0.32 [EXT Festo MPYE-5-1/8-HF]")
            .of(field!(D, valve.c_max)),
        Meta::real("b_cr", "1")
            .range(0.0, 0.9)
            .describe("Critical pressure ratio of the valve edges and regulators")
            .source("[H05] value at large opening (ISO 6358)")
            .of(field!(D, valve.b_cr)),
        Meta::real("eps_leak", "1")
            .range(1e-6, 1.0)
            .describe("Leakage conductance of every edge, as a fraction of g_v C_max")
            .source(
                "[CAL] the 4.8–5.2 V band [T20 §4]: blocked port 2 at 4.853 / 3.563 / 0.754 bar(g) at 4.8 / 5.0 / 5.2 V, \
                 about 11 l/min of leakage per port at 5 V",
            )
            .of(field!(D, valve.eps_leak)),
        Meta::real("tau_v", "s")
            .display("ms")
            .range(1e-4, 1.0)
            .describe("Time constant of the spool (first-order, 100 Hz)")
            .source("[EXT] a first-order spool of 100 Hz, 1/(2π 100 Hz) (Festo MPYE)")
            .of(field!(D, valve.tau_v)),
        Meta::real("chi", "1")
            .range(1.0, 1.4)
            .describe("Polytropic exponent of the muscles' air")
            .source("[H05] Hildebrandt et al. 2005")
            .of(field!(D, chi)),
        Meta::real("R_air", "J/(kg.K)").range(200.0, 500.0).describe("Specific gas constant of air").source("[EXT]").of(field!(D, r_air)),
        Meta::real("T_air", "K").range(200.0, 400.0).describe("Air temperature").source("[ASSUMED] 20 °C").of(field!(D, t_air)),
        Meta::choice("valve", &ValveMode::CHOICES)
            .describe(
                "Valve: 1 = one 5/3 proportional flow valve (input u), 2 = two proportional pressure regulators (inputs p1_cmd, p2_cmd)",
            )
            .of((1.0, |p| p.mode.code(), |p, x| p.mode = ValveMode::from_parameter(x as i32).unwrap_or(ValveMode::Mpye))),
        Meta::real("g_v", "1")
            .range(1.0, 100.0)
            .describe("Null flow gain factor: an edge opens g_v C_max per unit spool travel, up to C_max; leakage scales with it")
            .source("[CAL] P-CAL (section 4); 1, neutral, in P-NOM")
            .of(field!(D, valve.g_v)),
        Meta::real("u_db", "V")
            .range(0.0, 2.0)
            .describe("Dead band of the spool either side of 5 V")
            .source("[ASSUMED] 0, neutral")
            .of(field!(D, valve.u_db)),
        Meta::real("V_line", "m3")
            .display("ml")
            .nominal(1e-5)
            .range(0.0, 1e-2)
            .describe("Volume of the line between valve port and muscle (0: no line)")
            .source("[CAL] P-CAL: 1 m of 4 mm ID tube (section 4); 0, no line, in P-NOM")
            .of(field!(D, line.v_line)),
        Meta::real("C_line", "m3/(s.Pa)")
            .display("L/(s.bar)")
            .nominal(1e-8)
            .range(1e-12, 1e-5)
            .describe("Sonic conductance of the line")
            .source("[ASSUMED] 1 m of 4 mm ID tube; unused while V_line = 0")
            .of(field!(D, line.c_line)),
        Meta::real("b_line", "1")
            .range(0.0, 0.9)
            .describe("Critical pressure ratio of the line")
            .source("[ASSUMED] unused while V_line = 0")
            .of(field!(D, line.b_line)),
        Meta::real("tau_f", "s")
            .display("ms")
            .range(0.0, 10.0)
            .describe("Time constant of each of the angle sensor's two low-pass stages (0: no filter)")
            .source("[CAL] P-CAL (section 4); 0, no filter, in P-NOM")
            .of(field!(D, tau_f)),
        Meta::real("tau_r", "s")
            .display("ms")
            .range(1e-4, 10.0)
            .describe("Time constant of the regulators' pressure response (valve = 2)")
            .source("[ASSUMED]")
            .of(field!(D, regulator.tau_r)),
        Meta::real("C_reg", "m3/(s.Pa)")
            .display("L/(s.bar)")
            .nominal(1e-8)
            .range(1e-12, 1e-5)
            .describe("Sonic conductance (flow limit) of each regulator (valve = 2)")
            .source("[ASSUMED] the MPYE's C_max")
            .of(field!(D, regulator.c_reg)),
        // Added after the FMU's other parameters (their value references are kept).
        hysteresis::HYSTERESIS.of(flag!(D, friction.on)),
        hysteresis::F_H0.of(field!(D, friction.f_h0)),
        hysteresis::A_H.of(field!(D, friction.a_h)),
        hysteresis::DELTA_H.of(field!(D, friction.delta_h)),
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_declares_every_field_once() {
        parameters::testing::check_table::<PairParameters>(&[]);
    }

    #[test]
    fn alpha0_and_k_are_the_fit_to_table_1() {
        let (alpha0, k) = TonduLopez::fit(0.01, 5e5, 775.0, 0.41, 0.29);
        assert!((alpha0 - ALPHA0).abs() <= 2.0 * f64::EPSILON * ALPHA0, "{alpha0:e}");
        assert!((k - K_TL).abs() <= 4.0 * f64::EPSILON * K_TL, "{k:e}");
    }
}
