//! The interface of PneumaticPairController: the one declaration from which
//! the value references, modelDescription.xml and the documentation come.
//! The names are a contract (docs/takosoglu2020.md). The default gains are
//! the Ziegler–Nichols PID of the plant's P-CAL identification
//! (cosim/experiments/takosoglu2020/tests/default_gains.rs checks them
//! against `cosim::identify`).

use fmi2_slave::units::display;
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use muscle_pair::PairParameters;
use parameters::{Choice, Choices, Declared, Parameter, find};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

pub const UNITS: &[Unit] = &[
    si::RAD,
    si::RAD_PER_S,
    si::V,
    si::PA,
    Unit::new("V/rad", [1, 2, -3, -1, 0, 0, 0, -1], &[display("V/deg", DEG)]),
    Unit::new("Pa/rad", [1, -1, -2, 0, 0, 0, 0, -1], &[display("bar/deg", 1e-5 * DEG)]),
    si::S,
    si::ONE,
    si::M,
    si::N_PER_M,
];

pub const PHI_REF: Vr = 0;
pub const PHI_REF_DER: Vr = 1;
pub const PHI: Vr = 2;
pub const U: Vr = 3;
pub const P1_CMD: Vr = 4;
pub const P2_CMD: Vr = 5;
pub const MODE: Vr = 6;
pub const KP: Vr = 7;
pub const TI: Vr = 8;
pub const TD: Vr = 9;
pub const N: Vr = 10;
pub const D_ON_ERROR: Vr = 11;
pub const U_BIAS: Vr = 12;
pub const U_MIN: Vr = 13;
pub const U_MAX: Vr = 14;
pub const TS: Vr = 15;
pub const KP_P: Vr = 16;
pub const P_MEAN: Vr = 17;
pub const P_MAX: Vr = 18;
pub const R0: Vr = 19;
pub const ALPHA0: Vr = 20;
pub const K_TL: Vr = 21;
pub const L_MAX: Vr = 22;
pub const L_N: Vr = 23;
pub const K_EL: Vr = 24;
pub const L_C: Vr = 25;
pub const R_A: Vr = 26;

/// The Ziegler–Nichols PID (Åström–Hägglund form) of P-CAL's open-loop
/// identification k = −2.237 rad/V, T = 0.640 s, T0 = 0.110 s.
/// The control laws; the labels are the report's.
pub const CONTROL_LAWS: Choices = Choices {
    type_name: "ControlLaw",
    description: "Control law of the pair (Takosoglu 2020, sections 3.1 and 4)",
    items: &[
        Choice { value: 1, name: "p", label: "P" },
        Choice { value: 2, name: "pi", label: "PI" },
        Choice { value: 3, name: "pid", label: "PID" },
        Choice { value: 4, name: "pressure_pid", label: "2 regulators" },
    ],
};

pub const KP_DEFAULT: f64 = -3.124;
pub const TI_DEFAULT: f64 = 0.22;
pub const TD_DEFAULT: f64 = 0.055;

const P: &[Parameter<PairParameters>] = PairParameters::PARAMETERS;

pub static VARIABLES: [Variable; 27] = Declaration::new()
    .variables(&[
        Variable::real(PHI_REF, "phi_ref").input(0.0).range(-PI, PI).unit("rad").display("deg").describe("Reference arm angle"),
        Variable::real(PHI_REF_DER, "phi_ref_der")
            .input(0.0)
            .range(-100.0, 100.0)
            .unit("rad/s")
            .display("deg/s")
            .describe("Time derivative of the reference: extrapolates phi_ref to the samples inside a communication step"),
        Variable::real(PHI, "phi")
            .input(0.0)
            .range(-PI, PI)
            .unit("rad")
            .display("deg")
            .describe("Measured arm angle (connect the plant's phi_m)"),
        Variable::real(U, "u")
            .output()
            .discrete()
            .unit("V")
            .describe("Valve voltage, clamped to [u_min, u_max] and held between samples (u_bias in mode 4)"),
        Variable::real(P1_CMD, "p1_cmd")
            .output()
            .discrete()
            .unit("Pa")
            .display("bar")
            .nominal(1e5)
            .describe("Gauge pressure command of muscle 1's regulator, p_mean + dp/2 (mode 4; p_mean otherwise)"),
        Variable::real(P2_CMD, "p2_cmd")
            .output()
            .discrete()
            .unit("Pa")
            .display("bar")
            .nominal(1e5)
            .describe("Gauge pressure command of muscle 2's regulator, p_mean - dp/2 (mode 4; p_mean otherwise)"),
        Variable::enumeration(MODE, "mode", &CONTROL_LAWS)
            .parameter(3.0)
            .describe(
                "Control law: 1 = P, 2 = PI, 3 = PID on the valve voltage; 4 = PID on the pressure difference of two \
             regulators around p_mean, with the static torque balance as feedforward",
            )
            .source("[T20 Sec. 3.1] PID; mode 4 [T20 Sec. 4] two proportional pressure valves"),
        Variable::real(KP, "kp")
            .parameter(KP_DEFAULT)
            .tunable()
            .range(-1e6, 1e6)
            .unit("V/rad")
            .display("V/deg")
            .describe("Proportional gain on the valve voltage (modes 1-3); negative: below 5 V the angle grows")
            .source("[DERIVED] Ziegler-Nichols PID 1.2 T/(k T0) of P-CAL's identification"),
        Variable::real(TI, "Ti")
            .parameter(TI_DEFAULT)
            .tunable()
            .range(1e-6, 1e6)
            .unit("s")
            .describe("Integral time (modes 2-4)")
            .source("[DERIVED] 2 T0"),
        Variable::real(TD, "Td")
            .parameter(TD_DEFAULT)
            .tunable()
            .range(0.0, 1e6)
            .unit("s")
            .describe("Derivative time (modes 3, 4)")
            .source("[DERIVED] T0 / 2"),
        Variable::real(N, "N")
            .parameter(10.0)
            .tunable()
            .range(1.0, 1e3)
            .unit("1")
            .describe("Derivative filter ratio: the derivative is filtered with Td/N")
            .source("[ASSUMED]"),
        Variable::boolean(D_ON_ERROR, "d_on_error")
            .parameter(0.0)
            .describe("Derivative on the error (a set-point step kicks) instead of on the measurement"),
        Variable::real(U_BIAS, "u_bias")
            .parameter(5.0)
            .tunable()
            .range(0.0, 10.0)
            .unit("V")
            .describe("Valve voltage at zero control action (5 V closes every way)")
            .source("[T20 Sec. 2]"),
        Variable::real(U_MIN, "u_min")
            .parameter(0.0)
            .tunable()
            .range(0.0, 10.0)
            .unit("V")
            .describe("Lower limit of the valve voltage")
            .source("[T20 Sec. 2] 0..10 V"),
        Variable::real(U_MAX, "u_max")
            .parameter(10.0)
            .tunable()
            .range(0.0, 10.0)
            .unit("V")
            .describe("Upper limit of the valve voltage")
            .source("[T20 Sec. 2] 0..10 V"),
        Variable::real(TS, "Ts")
            .parameter(1e-3)
            .range(1e-6, 1.0)
            .unit("s")
            .display("ms")
            .describe("Sample period: inputs are sampled and outputs updated at start time + k Ts")
            .source("[ASSUMED] 1 kHz"),
        Variable::real(KP_P, "kp_p")
            .parameter(1.606e6)
            .tunable()
            .range(-1e12, 1e12)
            .nominal(1e5)
            .unit("Pa/rad")
            .display("bar/deg")
            .describe("Proportional gain on the pressure difference (mode 4)")
            .source("[DERIVED] half the Ziegler-Nichols PID gain 3.21e6 Pa/rad of P-CAL's regulator step (the full gain limit-cycles)"),
        Variable::real(P_MEAN, "p_mean")
            .parameter(2.5e5)
            .tunable()
            .range(0.0, 5e5)
            .unit("Pa")
            .display("bar")
            .nominal(1e5)
            .describe("Mean gauge pressure of the two muscles (mode 4): sets the pair's stiffness")
            .source("[ASSUMED] half the supply"),
        Variable::real(P_MAX, "p_max")
            .parameter(5e5)
            .tunable()
            .range(0.0, 5e5)
            .unit("Pa")
            .display("bar")
            .nominal(1e5)
            .describe("Largest pressure command (mode 4): dp is limited to 2 min(p_max - p_mean, p_mean)")
            .source("[T20 Table 1] 0.5 MPa"),
        // The feedforward's model of the plant: the plant's declarations and P-CAL defaults.
        Variable::declared(R0, &find(P, "r0")),
        Variable::declared(ALPHA0, &find(P, "alpha0")),
        Variable::declared(K_TL, &find(P, "k_tl")),
        Variable::declared(L_MAX, &find(P, "L_max")),
        Variable::declared(L_N, &find(P, "L_n")),
        Variable::declared(K_EL, &find(P, "k_el")),
        Variable::declared(L_C, &find(P, "l_c")),
        Variable::declared(R_A, &find(P, "r_a")),
    ])
    .done();
