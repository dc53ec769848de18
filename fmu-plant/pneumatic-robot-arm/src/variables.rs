//! The interface of PneumaticRobotArm: the one declaration from which value
//! references, modelDescription.xml and the documentation come. Names are a
//! contract (the paper's symbols); the physical parameters are the tables
//! of `two_link` (links) and `pneumatic_robot` (drives, stops, joints),
//! their defaults the set H-SPEC (docs/hildebrandt2005.md gives their
//! sources).

use fmi2_plant::{sensors, supply};
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use parameters::{Declared, Parameter};
use pneumatic_robot::RobotParameters;
use pneumatic_robot::drive::Drive;
use pneumatic_robot::two_link::Links;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::V,
    si::N_M,
    si::RAD,
    si::RAD_PER_S,
    si::PA,
    si::N,
    si::M,
    si::KG,
    si::KG_M2,
    si::ONE,
    si::M2,
    si::M3,
    si::M3_PER_S_PA,
    si::J_PER_KG_K,
    si::K,
    si::S,
    si::N_M_PER_RAD,
    si::N_M_S_PER_RAD,
];

pub const U: [Vr; 4] = [0, 1, 2, 3];
pub const TAU_EXT: [Vr; 2] = [4, 5];
pub const Q: [Vr; 2] = [6, 7];
pub const DQ: [Vr; 2] = [8, 9];
pub const Q_ENC: [Vr; 2] = [10, 11];
pub const P: [Vr; 4] = [12, 13, 14, 15];
pub const F: [Vr; 4] = [16, 17, 18, 19];
pub const X_TCP: Vr = 20;
pub const Y_TCP: Vr = 21;
pub const TAU: [Vr; 2] = [22, 23];
/// The first physical parameter: the links, the drives, then the plant's own.
pub const FIRST_PHYSICS: usize = 24;
const PHYSICS: usize = Links::PARAMETERS.len() + Drive::PARAMETERS.len() + OWN.0.len();
/// The plant's own parameters before the FMU's, and the friction, added
/// after them (value references are never renumbered).
const OWN: (&[Parameter<RobotParameters>], &[Parameter<RobotParameters>]) = parameters::split(RobotParameters::PARAMETERS, "hysteresis");
pub const Q_START: [Vr; 2] = [(FIRST_PHYSICS + PHYSICS) as Vr, (FIRST_PHYSICS + PHYSICS) as Vr + 1];
pub const P_MEAN_START: Vr = Q_START[1] + 1;
pub const CLAMP: Vr = Q_START[1] + 2;
pub const ENC_COUNTS: Vr = Q_START[1] + 3;
pub const RTOL: Vr = Q_START[1] + 4;
pub const SENSOR_NOISE: Vr = RTOL + 1;
pub const NOISE_SEED: Vr = RTOL + 2;
pub const SD_Q_ENC: Vr = RTOL + 3;
pub const SD_TAU: Vr = RTOL + 4;
pub const RES_TAU: Vr = RTOL + 5;
pub const HYSTERESIS: Vr = RES_TAU + 1;
pub const P_SUPPLY: Vr = HYSTERESIS + OWN.1.len() as Vr;
pub const USE_P_SUPPLY: Vr = P_SUPPLY + 1;
pub const COUNT: usize = USE_P_SUPPLY as usize + 1;

const fn input(vr: Vr, name: &'static str, start: f64, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).input(start).unit(unit).describe(text)
}

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

const fn par(vr: Vr, name: &'static str, start: f64, unit: &'static str, text: &'static str, src: &'static str) -> Variable {
    Variable::real(vr, name).parameter(start).unit(unit).describe(text).source(src)
}

const VALVE: &str = "Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 \
                     closes the valve apart from its leakage";

pub static VARIABLES: [Variable; COUNT] = Declaration::new()
    .variables(&[
        input(U[0], "u1", 0.0, "V", VALVE).range(-1.0, 1.0),
        input(U[1], "u2", 0.0, "V", VALVE).range(-1.0, 1.0),
        input(U[2], "u3", 0.0, "V", VALVE).range(-1.0, 1.0),
        input(U[3], "u4", 0.0, "V", VALVE).range(-1.0, 1.0),
        input(TAU_EXT[0], "tau_ext1", 0.0, "N.m", "External torque on joint 1, in the direction of q1").range(-1e3, 1e3),
        input(TAU_EXT[1], "tau_ext2", 0.0, "N.m", "External torque on joint 2, in the direction of q2").range(-1e3, 1e3),
        out(Q[0], "q1", "rad", "Angle of joint 1 from its neutral pose (absolute angle q1_neutral + q1)").display("deg"),
        out(Q[1], "q2", "rad", "Angle of joint 2 from its neutral pose (link 2 against link 1: q2_neutral + q2)").display("deg"),
        out(DQ[0], "dq1", "rad/s", "Angular velocity of joint 1").display("deg/s"),
        out(DQ[1], "dq2", "rad/s", "Angular velocity of joint 2").display("deg/s"),
        out(Q_ENC[0], "q1_enc", "rad", "q1 as its incremental encoder reports it: quantised to 2 pi/enc_counts").display("deg"),
        out(Q_ENC[1], "q2_enc", "rad", "q2 as its incremental encoder reports it: quantised to 2 pi/enc_counts").display("deg"),
        out(P[0], "p1", "Pa", "Gauge pressure in muscle 1 (joint 1, pulls q1 positive)").display("bar").nominal(1e5),
        out(P[1], "p2", "Pa", "Gauge pressure in muscle 2 (joint 1, pulls q1 negative)").display("bar").nominal(1e5),
        out(P[2], "p3", "Pa", "Gauge pressure in muscle 3 (joint 2, pulls q2 positive)").display("bar").nominal(1e5),
        out(P[3], "p4", "Pa", "Gauge pressure in muscle 4 (joint 2, pulls q2 negative)").display("bar").nominal(1e5),
        out(F[0], "F1", "N", "Pulling force of muscle 1"),
        out(F[1], "F2", "N", "Pulling force of muscle 2"),
        out(F[2], "F3", "N", "Pulling force of muscle 3"),
        out(F[3], "F4", "N", "Pulling force of muscle 4"),
        out(X_TCP, "x_tcp", "m", "x of the tool centre point (joint 1 at the origin)").display("mm"),
        out(Y_TCP, "y_tcp", "m", "y of the tool centre point (gravity, if any, along -y)").display("mm"),
        out(TAU[0], "tau1", "N.m", "Torque of muscles 1 and 2 on joint 1, r (F1 - F2): what a torque sensor reads when clamped"),
        out(TAU[1], "tau2", "N.m", "Torque of muscles 3 and 4 on joint 2, r (F3 - F4): what a torque sensor reads when clamped"),
    ])
    .parameters(Links::PARAMETERS)
    .parameters(Drive::PARAMETERS)
    .variables(&[
    ])
    .parameters(OWN.0)
    .variables(&[
        par(Q_START[0], "q1_start", 0.0, "rad", "Start angle of joint 1 (at rest; within the stops)", "[ASSUMED]")
        .display("deg")
        .range(-90.0 * DEG, 90.0 * DEG),
        par(Q_START[1], "q2_start", 0.0, "rad", "Start angle of joint 2 (at rest; within the stops)", "[ASSUMED]")
        .display("deg")
        .range(-90.0 * DEG, 90.0 * DEG),
        par(
        P_MEAN_START,
        "p_mean_start",
        3e5,
        "Pa",
        "Mean gauge pressure of each pair at the start; the two pressures hold the arm at rest at the start angles (clamped: every muscle starts at it)",
        "[ASSUMED] 3 bar",
    )
    .display("bar")
    .range(0.0, 1e6),
        Variable::boolean(CLAMP, "clamp")
        .parameter(0.0)
        .describe("Joints clamped at their start angles (torque-loop experiments): q stays, dq = 0, every muscle starts at p_mean_start, tau1 and tau2 are the torques on the clamp"),
        Variable::integer(ENC_COUNTS, "enc_counts")
        .parameter(20000.0)
        .range(1.0, 1e9)
        .describe("Encoder resolution in counts per revolution (q_enc = round(q/d) d with d = 2 pi/enc_counts)")
        .source("[ASSUMED] 5000 lines decoded x4: 0.018 deg"),
        Variable::real(RTOL, "rtol")
        .parameter(1e-10)
        .unit("1")
        .range(1e-12, 1e-3)
        .source("the accuracy of section 6 at a cost below 5 µs per 1 ms step")
        .describe("Relative tolerance of the integrator (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1); a smaller tolerance from fmi2SetupExperiment wins"),
    ])
    .variables(&[
        sensors::switch(
            SENSOR_NOISE,
            "Sensor noise and resolution on the measured outputs (q1_enc, q2_enc, tau1, tau2) (true: on); the true-state outputs stay noise-free",
        ),
        sensors::seed(NOISE_SEED),
        Variable::real(SD_Q_ENC, "sd_q_enc")
            .parameter(0.0)
            .range(0.0, 1.0)
            .unit("rad")
            .display("deg")
            .describe("Standard deviation of both encoders' noise before their counts (an incremental encoder has none: 0)")
            .source("[ASSUMED]"),
        Variable::real(SD_TAU, "sd_tau")
            .parameter(0.05)
            .range(0.0, 1e3)
            .unit("N.m")
            .describe("Standard deviation of both torque sensors' noise")
            .source("[ASSUMED] 0.05 % of a 100 N m sensor"),
        Variable::real(RES_TAU, "res_tau")
            .parameter(0.01)
            .range(0.0, 1e3)
            .unit("N.m")
            .describe("Resolution of both torque readings (0: none)")
            .source("[ASSUMED]"),
    ])
    .parameters(OWN.1)
    .variables(&supply::variables(P_SUPPLY, Drive::H_SPEC.p_s, 1e4, 1e6))
    .done();
