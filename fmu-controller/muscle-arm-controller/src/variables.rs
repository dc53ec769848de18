//! The interface of MuscleArmController: the one declaration from which the
//! value references, modelDescription.xml and the documentation come. The
//! names are a contract (docs/meller2018.md and the controller issue).

use fmi2_slave::units::display;
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use hydraulics::PlantParameters;
use hydraulics::servovalve::{C_V_DISPLAY, C_V_UNIT};
use mckibben::MuscleArmGeometry;
use parameters::{Choice, Choices, Declared, Parameter, find};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// The units the variables use: SI ones, and the gains of the control laws.
pub const UNITS: &[Unit] = &[
    si::RAD,
    si::RAD_PER_S,
    si::PA,
    si::V,
    Unit::new("V/rad", [1, 2, -3, -1, 0, 0, 0, -1], &[display("V/deg", DEG)]),
    Unit::new("V/(rad.s)", [1, 2, -4, -1, 0, 0, 0, -1], &[display("V/(deg.s)", DEG)]),
    Unit::new("Pa/rad", [1, -1, -2, 0, 0, 0, 0, -1], &[display("bar/deg", 1e-5 * DEG)]),
    Unit::new("Pa/(rad.s)", [1, -1, -3, 0, 0, 0, 0, -1], &[display("bar/(deg.s)", 1e-5 * DEG)]),
    Unit::new("V/Pa", [0, 3, -1, -1, 0, 0, 0, 0], &[display("V/bar", 1e5)]),
    si::S,
    si::M,
    Unit { name: C_V_UNIT, base: None, display: &[display(C_V_DISPLAY.0, C_V_DISPLAY.1)] },
];

pub const THETA_REF: Vr = 0;
pub const THETA_REF_DER: Vr = 1;
pub const THETA: Vr = 2;
pub const P_M: Vr = 3;
pub const U_V: Vr = 4;
pub const U_FF: Vr = 5;
pub const P_REF: Vr = 6;
pub const MODE: Vr = 7;
pub const KP: Vr = 8;
pub const KI: Vr = 9;
pub const KP_OUTER: Vr = 10;
pub const KI_OUTER: Vr = 11;
pub const KP_INNER: Vr = 12;
pub const U_MIN: Vr = 13;
pub const U_MAX: Vr = 14;
pub const TS: Vr = 15;
pub const REF_DER_SOURCE: Vr = 16;
pub const N: Vr = 17;
pub const R0: Vr = 18;
pub const L0: Vr = 19;
pub const ALPHA0: Vr = 20;
pub const R: Vr = 21;
pub const THETA0: Vr = 22;
pub const C_V: Vr = 23;
pub const P_S: Vr = 24;

/// The control laws of [M18 3.1-3.3]; the labels are the report's.
pub const CONTROL_LAWS: Choices = Choices {
    type_name: "ControlLaw",
    description: "Control law of the arm (Meller 2018, sections 3.1-3.3)",
    items: &[
        Choice { value: 1, name: "pi", label: "PI" },
        Choice { value: 2, name: "pi_ff", label: "PI+FF" },
        Choice { value: 3, name: "pi_p_ff", label: "PI-P+FF" },
    ],
};

/// Where the feedforward takes the reference derivative from.
pub const DERIVATIVE_SOURCES: Choices = Choices {
    type_name: "DerivativeSource",
    description: "Where the feedforward takes the derivative of theta_ref from",
    items: &[
        Choice { value: DER_FROM_INPUT, name: "input", label: "input theta_ref_der" },
        Choice { value: DER_FROM_INPUT_DERIVATIVES, name: "input_derivatives", label: "fmi2SetRealInputDerivatives" },
        Choice { value: DER_BACKWARD_DIFFERENCE, name: "backward_difference", label: "backward difference over one sample" },
    ],
};
pub const DER_FROM_INPUT: i32 = 1;
pub const DER_FROM_INPUT_DERIVATIVES: i32 = 2;
pub const DER_BACKWARD_DIFFERENCE: i32 = 3;

/// The feedforward's model of the plant: the plant's own declarations
/// (`mckibben`, `hydraulics`), with its defaults.
const G: &[Parameter<MuscleArmGeometry>] = MuscleArmGeometry::PARAMETERS;

pub static VARIABLES: [Variable; 25] = Declaration::new()
    .variables(&[
        Variable::real(THETA_REF, "theta_ref")
            .input(-10.0 * DEG)
            .range(-PI, PI)
            .unit("rad")
            .display("deg")
            .describe("Reference arm angle theta_d (from horizontal, up positive)"),
        Variable::real(THETA_REF_DER, "theta_ref_der")
            .input(0.0)
            .range(-100.0, 100.0)
            .unit("rad/s")
            .display("deg/s")
            .describe("Time derivative of the reference angle, used by the feedforward (ref_der_source = 1)"),
        Variable::real(THETA, "theta")
            .input(-10.0 * DEG)
            .range(-PI, PI)
            .unit("rad")
            .display("deg")
            .describe("Measured arm angle (connect the plant's theta_enc)"),
        Variable::real(P_M, "p_m")
            .input(2.13e5)
            .range(-1e5, 1e8)
            .nominal(1e5)
            .unit("Pa")
            .display("bar")
            .describe("Measured muscle gauge pressure (used by mode 3; its start value is the M-CAL holding pressure at -10 deg)"),
        Variable::real(U_V, "u_v")
            .output()
            .discrete()
            .unit("V")
            .describe("Valve command, saturated to [u_min, u_max], held between samples"),
        Variable::real(U_FF, "u_ff")
            .output()
            .discrete()
            .unit("V")
            .describe("Feedforward part of u_v, Q_m(theta_ref, theta_ref_der)/K_q0 (0 in mode 1)"),
        Variable::real(P_REF, "p_ref")
            .output()
            .discrete()
            .nominal(1e5)
            .unit("Pa")
            .display("bar")
            .describe("Pressure reference of the inner loop, clamped to [0, p_s] (mode 3; 0 otherwise)"),
        Variable::enumeration(MODE, "mode", &CONTROL_LAWS)
            .parameter(1.0)
            .describe("Control law: 1 = PI, 2 = PI + model feedforward, 3 = cascaded PI-P + feedforward")
            .source("[M18 3.1-3.3]"),
        Variable::real(KP, "Kp")
            .parameter(2.984)
            .tunable()
            .range(0.0, 1e6)
            .unit("V/rad")
            .display("V/deg")
            .describe("Proportional gain of the angle PI (modes 1, 2)")
            .source("Tyreus-Luyben on M-CAL (0.0521 V/deg)"),
        Variable::real(KI, "Ki")
            .parameter(3.598)
            .tunable()
            .range(0.0, 1e6)
            .unit("V/(rad.s)")
            .display("V/(deg.s)")
            .describe("Integral gain of the angle PI (modes 1, 2)")
            .source("Tyreus-Luyben on M-CAL (0.0628 V/(deg s))"),
        Variable::real(KP_OUTER, "Kp_outer")
            .parameter(1.109e6)
            .nominal(1e6)
            .tunable()
            .range(0.0, 1e12)
            .unit("Pa/rad")
            .display("bar/deg")
            .describe("Proportional gain of the outer angle PI of the cascade (mode 3)")
            .source("Tyreus-Luyben, inner loop closed (0.1935 bar/deg)"),
        Variable::real(KI_OUTER, "Ki_outer")
            .parameter(1.532e6)
            .nominal(1e6)
            .tunable()
            .range(0.0, 1e12)
            .unit("Pa/(rad.s)")
            .display("bar/(deg.s)")
            .describe("Integral gain of the outer angle PI of the cascade (mode 3)")
            .source("Tyreus-Luyben, inner loop closed (0.2673 bar/(deg s))"),
        Variable::real(KP_INNER, "Kp_inner")
            .parameter(2e-5)
            .nominal(1e-5)
            .tunable()
            .range(0.0, 1e3)
            .unit("V/Pa")
            .display("V/bar")
            .describe("Proportional gain of the inner pressure loop (mode 3)")
            .source("[CAL] 2 V/bar"),
        Variable::real(U_MIN, "u_min")
            .parameter(-10.0)
            .tunable()
            .range(-10.0, 10.0)
            .unit("V")
            .describe("Lower limit of the valve command")
            .source("[M18 4.2] valve input range +-10 V"),
        Variable::real(U_MAX, "u_max")
            .parameter(10.0)
            .tunable()
            .range(-10.0, 10.0)
            .unit("V")
            .describe("Upper limit of the valve command")
            .source("[M18 4.2] valve input range +-10 V"),
        Variable::real(TS, "Ts")
            .parameter(1e-3)
            .range(1e-6, 1.0)
            .unit("s")
            .display("ms")
            .describe("Sample period: inputs are sampled and outputs updated at start time + k Ts")
            .source("[M18 p.6] 1 kHz"),
        Variable::enumeration(REF_DER_SOURCE, "ref_der_source", &DERIVATIVE_SOURCES).parameter(1.0).describe(
            "Reference derivative for the feedforward: 1 = input theta_ref_der, 2 = derivative of theta_ref given by \
             fmi2SetRealInputDerivatives, 3 = backward difference of theta_ref over one sample",
        ),
        Variable::declared(N, &find(G, "N")),
        Variable::declared(R0, &find(G, "r0")),
        Variable::declared(L0, &find(G, "l0")),
        Variable::declared(ALPHA0, &find(G, "alpha0")),
        Variable::declared(R, &find(G, "R")),
        Variable::declared(THETA0, &find(G, "theta0")),
        // The plant's declarations, with what the controller does with them.
        Variable::declared(C_V, &find(PlantParameters::PARAMETERS, "c_v"))
            .describe("Valve flow coefficient; the feedforward gain is 1/K_q0 with K_q0 = c_v sqrt(p_s/2)"),
        Variable::declared(P_S, &find(PlantParameters::PARAMETERS, "p_s"))
            .describe("Supply gauge pressure: feedforward gain and upper clamp of p_ref"),
    ])
    .done();
