//! The interface of PneumaticRobotController: the one declaration from
//! which value references, modelDescription.xml and the documentation come.
//! The model parameters (links, muscles, valves, air) are the plant's, by
//! the same declarations and defaults (`two_link`, `pneumatic_robot`).

use fmi2_slave::units::display;
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use parameters::{Choice, Choices, Declared, Parameter, find};
use pneumatic_robot::RobotParameters;
use pneumatic_robot::drive::Drive;
use pneumatic_robot::two_link::Links;
use std::f64::consts::PI;

/// ω_n = 2π·3 rad/s of the computed torque.
const OMEGA_N: f64 = 2.0 * PI * 3.0;
/// The diagonal of M at the neutral pose (H-SPEC): 0.826667 and 0.16 kg m².
const M11: f64 = 0.826_666_666_666_666_6;
const M22: f64 = 0.16;

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::RAD,
    // rad/s also for the loops' bandwidths, shown in Hz.
    Unit::new("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[display("deg/s", si::DEG_PER_RAD), display("Hz", 1.0 / (2.0 * PI))]),
    si::RAD_PER_S2,
    si::PA,
    si::V,
    si::N_M,
    si::S,
    si::N_M_PER_RAD,
    si::N_M_S_PER_RAD,
    si::M,
    si::KG,
    si::KG_M2,
    si::ONE,
    si::M2,
    si::M3,
    si::N,
    si::M3_PER_S_PA,
    si::J_PER_KG_K,
    si::K,
];

pub const Q_REF: [Vr; 2] = [0, 1];
pub const DQ_REF: [Vr; 2] = [2, 3];
pub const DDQ_REF: [Vr; 2] = [4, 5];
pub const Q: [Vr; 2] = [6, 7];
pub const P: [Vr; 4] = [8, 9, 10, 11];
pub const U: [Vr; 4] = [12, 13, 14, 15];
pub const TAU_D: [Vr; 2] = [16, 17];
pub const P_D: [Vr; 4] = [18, 19, 20, 21];
pub const P_MEAN_OUT: [Vr; 2] = [22, 23];
pub const DQ_EST: [Vr; 2] = [24, 25];
pub const MODE: Vr = 26;
/// The position laws and mean pressures of `mode`.
pub const POSITION_LAWS: Choices = Choices {
    type_name: "PositionLaw",
    description: "Position law and mean pressure (Hildebrandt et al. 2005, Fig. 6)",
    items: &[
        Choice { value: 1, name: "max_stiffness", label: "computed torque, max. stiffness" },
        Choice { value: 2, name: "fixed_mean", label: "computed torque, fixed p_mean" },
        Choice { value: 3, name: "pd_gravity", label: "PD + gravity, max. stiffness" },
    ],
};
pub const TS: Vr = 27;
pub const OMEGA: Vr = 28;
pub const ZETA: Vr = 29;
pub const KP_PD: [Vr; 2] = [30, 31];
pub const KD_PD: [Vr; 2] = [32, 33];
pub const P_MIN: Vr = 34;
pub const P_MAX: Vr = 35;
pub const P_MEAN: Vr = 36;
pub const K_P: Vr = 37;
pub const TAU_DQ: Vr = 38;
pub const FREEZE_AT: Vr = 39;
pub const Q_MAX: Vr = 40;
pub const TAU_DP: Vr = 41;
/// The first of the plant's model parameters: the links, then the drives.
pub const FIRST_LINK: usize = 42;
pub const COUNT: usize = FIRST_LINK + Links::PARAMETERS.len() + Drive::PARAMETERS.len();

/// The one parameter of the plant's own table the controller declares.
pub const STOP_ANGLE: Parameter<RobotParameters> = find(RobotParameters::PARAMETERS, "q_max");

/// `freeze_at` that never comes.
pub const NEVER: f64 = 1e9;

const fn input(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).input(0.0).unit(unit).describe(text)
}

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().discrete().unit(unit).describe(text)
}

const fn gain(vr: Vr, name: &'static str, start: f64, unit: &'static str, text: &'static str, src: &'static str) -> Variable {
    Variable::real(vr, name).parameter(start).tunable().unit(unit).describe(text).source(src)
}

const P_IN: &str = "Measured gauge pressure of muscle (connect the plant's p)";
const U_OUT: &str = "Valve command of muscle in [-1, 1] (connect to the plant's u)";
const P_D_OUT: &str = "Pressure reference of muscle, gauge, within [p_min, p_max]";

pub static VARIABLES: [Variable; COUNT] = Declaration::new()
    .variables(&[
        input(Q_REF[0], "q1_ref", "rad", "Reference angle of joint 1 (from the neutral pose)").display("deg").range(-PI, PI),
        input(Q_REF[1], "q2_ref", "rad", "Reference angle of joint 2 (from the neutral pose)").display("deg").range(-PI, PI),
        input(DQ_REF[0], "dq1_ref", "rad/s", "First derivative of q1_ref").display("deg/s").range(-100.0, 100.0),
        input(DQ_REF[1], "dq2_ref", "rad/s", "First derivative of q2_ref").display("deg/s").range(-100.0, 100.0),
        input(DDQ_REF[0], "ddq1_ref", "rad/s2", "Second derivative of q1_ref").display("deg/s2").range(-1e4, 1e4),
        input(DDQ_REF[1], "ddq2_ref", "rad/s2", "Second derivative of q2_ref").display("deg/s2").range(-1e4, 1e4),
        input(Q[0], "q1", "rad", "Measured angle of joint 1 (connect the plant's q1_enc)").display("deg").range(-PI, PI),
        input(Q[1], "q2", "rad", "Measured angle of joint 2 (connect the plant's q2_enc)").display("deg").range(-PI, PI),
        Variable::real(P[0], "p1").input(3e5).unit("Pa").display("bar").nominal(1e5).range(-1e5, 2e6).describe(P_IN),
        Variable::real(P[1], "p2").input(3e5).unit("Pa").display("bar").nominal(1e5).range(-1e5, 2e6).describe(P_IN),
        Variable::real(P[2], "p3").input(3e5).unit("Pa").display("bar").nominal(1e5).range(-1e5, 2e6).describe(P_IN),
        Variable::real(P[3], "p4").input(3e5).unit("Pa").display("bar").nominal(1e5).range(-1e5, 2e6).describe(P_IN),
        out(U[0], "u1", "V", U_OUT),
        out(U[1], "u2", "V", U_OUT),
        out(U[2], "u3", "V", U_OUT),
        out(U[3], "u4", "V", U_OUT),
        out(TAU_D[0], "tau1_d", "N.m", "Joint torque demanded of joint 1, limited to what [p_min, p_max] allows"),
        out(TAU_D[1], "tau2_d", "N.m", "Joint torque demanded of joint 2, limited to what [p_min, p_max] allows"),
        out(P_D[0], "p1_d", "Pa", P_D_OUT).display("bar").nominal(1e5),
        out(P_D[1], "p2_d", "Pa", P_D_OUT).display("bar").nominal(1e5),
        out(P_D[2], "p3_d", "Pa", P_D_OUT).display("bar").nominal(1e5),
        out(P_D[3], "p4_d", "Pa", P_D_OUT).display("bar").nominal(1e5),
        out(P_MEAN_OUT[0], "p_mean1", "Pa", "Mean pressure reference of joint 1's pair").display("bar").nominal(1e5),
        out(P_MEAN_OUT[1], "p_mean2", "Pa", "Mean pressure reference of joint 2's pair").display("bar").nominal(1e5),
        out(DQ_EST[0], "dq1_est", "rad/s", "Velocity of joint 1 estimated from the encoder").display("deg/s"),
        out(DQ_EST[1], "dq2_est", "rad/s", "Velocity of joint 2 estimated from the encoder").display("deg/s"),
        Variable::enumeration(MODE, "mode", &POSITION_LAWS)
        .parameter(1.0)
        .describe(
            "Position law and mean pressure: 1 = computed torque, mean pressure of maximum stiffness; 2 = computed torque, \
             fixed mean pressure p_mean; 3 = PD with gravity compensation, mean pressure of maximum stiffness",
        )
        .source("[H05] Fig. 6 and text"),
        Variable::real(TS, "Ts")
        .parameter(1e-3)
        .range(1e-5, 1.0)
        .unit("s")
        .display("ms")
        .describe("Sample period: inputs are sampled and outputs updated at start time + k Ts")
        .source("[ASSUMED] 1 kHz for a 20 Hz torque loop [H05]"),
        gain(
        OMEGA,
        "omega_n",
        OMEGA_N,
        "rad/s",
        "Natural frequency of the computed-torque error dynamics: K_P = omega_n^2",
        "[ASSUMED] 3 Hz",
    )
    .display("Hz")
    .range(0.0, 1e3),
        gain(ZETA, "zeta", 1.0, "1", "Damping ratio of the computed-torque error dynamics: K_D = 2 zeta omega_n", "[ASSUMED] critical")
        .range(0.0, 10.0),
        gain(KP_PD[0], "Kp_pd1", M11 * OMEGA_N * OMEGA_N, "N.m/rad", "Proportional gain of joint 1 (mode 3)", "[DERIVED] M11(0) omega_n^2")
            .range(0.0, 1e6),
        gain(KP_PD[1], "Kp_pd2", M22 * OMEGA_N * OMEGA_N, "N.m/rad", "Proportional gain of joint 2 (mode 3)", "[DERIVED] M22 omega_n^2")
            .range(0.0, 1e6),
        gain(
        KD_PD[0],
        "Kd_pd1",
        M11 * 2.0 * OMEGA_N,
        "N.m.s/rad",
        "Derivative gain of joint 1 (mode 3)",
        "[DERIVED] M11(0) 2 zeta omega_n",
    )
    .range(0.0, 1e5),
        gain(KD_PD[1], "Kd_pd2", M22 * 2.0 * OMEGA_N, "N.m.s/rad", "Derivative gain of joint 2 (mode 3)", "[DERIVED] M22 2 zeta omega_n")
            .range(0.0, 1e5),
        gain(P_MIN, "p_min", 0.3e5, "Pa", "Lowest pressure reference, gauge", "[ASSUMED] 0.3 bar").display("bar").range(0.0, 1e6),
        gain(
        P_MAX,
        "p_max",
        5e5,
        "Pa",
        "Highest pressure reference, gauge (at most p_s)",
        "[ASSUMED] 1 bar below p_s: the valve keeps 60 % of its filling flow there",
    )
    .display("bar")
    .range(0.0, 1e6),
        gain(P_MEAN, "p_mean", 3e5, "Pa", "Mean pressure of each pair in mode 2, gauge (within [p_min, p_max])", "[ASSUMED]")
        .display("bar")
        .range(0.0, 1e6),
        gain(
        K_P,
        "k_p",
        2.0 * PI * 20.0,
        "rad/s",
        "Bandwidth of the pressure loops (rate of the pressure error's decay)",
        "[ASSUMED] 20 Hz [H05]",
    )
    .display("Hz")
    .range(0.0, 1e5),
        Variable::real(TAU_DQ, "tau_dq")
        .parameter(10e-3)
        .range(0.0, 1.0)
        .unit("s")
        .display("ms")
        .describe("Time constant of the low-pass on the encoder difference that estimates the joint velocity (0 = plain difference)")
        .source("[ASSUMED]"),
        Variable::real(FREEZE_AT, "freeze_at").parameter(NEVER).range(0.0, NEVER).unit("s").describe(
        "From the first sample at or after this time the pressure references (and tau_d, p_mean) are held and only \
             the pressure loops run: the position loop is opened, for the static-stiffness experiment (1e9 s: never)",
    ),
        Variable::declared(Q_MAX, &STOP_ANGLE).describe(
            "The plant's stop angle: the muscle model is evaluated at measured angles within +-2 q_max, where the plant checks it",
        ),
        Variable::real(TAU_DP, "tau_dp")
        .parameter(10e-3)
        .range(0.0, 1.0)
        .unit("s")
        .display("ms")
        .describe("Time constant of the low-pass on the difference of the pressure references that gives their rate dp_d/dt for the pressure loops (0 = plain difference)")
        .source("[ASSUMED]"),
    ])
    .parameters(Links::PARAMETERS)
    .parameters(Drive::PARAMETERS)
    .done();
