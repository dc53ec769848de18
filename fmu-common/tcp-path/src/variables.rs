//! The interface of TcpPath: the joint references with two derivatives and
//! the Cartesian reference as outputs; the path and the arm's geometry
//! (the robot's shared declarations of `l1`, `l2`, `q1_neutral`,
//! `q2_neutral`) as parameters.

use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use parameters::{Choice, Choices, Declared, Parameter, find};
use std::f64::consts::PI;
use two_link::Links;

/// The units the variables use.
pub const UNITS: &[Unit] = &[si::RAD, si::RAD_PER_S, si::RAD_PER_S2, si::M, si::S, si::HZ];

pub const Q_REF: [Vr; 2] = [0, 1];
pub const DQ_REF: [Vr; 2] = [2, 3];
pub const DDQ_REF: [Vr; 2] = [4, 5];
pub const X_REF: Vr = 6;
pub const Y_REF: Vr = 7;
pub const PATH: Vr = 8;
/// The paths of `path`.
pub const PATHS: Choices = Choices {
    type_name: "PathKind",
    description: "The tool centre point's path",
    items: &[
        Choice { value: 1, name: "hold", label: "hold (x_a, y_a)" },
        Choice { value: 2, name: "line", label: "straight line, rest to rest" },
        Choice { value: 3, name: "circle", label: "circle" },
    ],
};
/// The branches of the inverse kinematics (`elbow`).
pub const ELBOWS: Choices = Choices {
    type_name: "ElbowBranch",
    description: "Branch of the inverse kinematics",
    items: &[
        Choice { value: 1, name: "positive", label: "link 2 at 0 to 180 deg against link 1" },
        Choice { value: -1, name: "mirrored", label: "the mirror image" },
    ],
};
pub const X_A: Vr = 9;
pub const Y_A: Vr = 10;
pub const X_B: Vr = 11;
pub const Y_B: Vr = 12;
pub const X_C: Vr = 13;
pub const Y_C: Vr = 14;
pub const RADIUS: Vr = 15;
pub const FREQUENCY: Vr = 16;
pub const PHASE: Vr = 17;
pub const T0: Vr = 18;
pub const DURATION: Vr = 19;
pub const ELBOW: Vr = 20;
pub const L1: Vr = 21;
pub const L2: Vr = 22;
pub const Q1_NEUTRAL: Vr = 23;
pub const Q2_NEUTRAL: Vr = 24;
pub const COUNT: usize = 25;

/// Values of `path`.
pub const HOLD: i32 = 1;
pub const LINE: i32 = 2;
pub const CIRCLE: i32 = 3;

const fn out(vr: Vr, name: &'static str, unit: &'static str, display: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).display(display).describe(text)
}

const fn point(vr: Vr, name: &'static str, start: f64, text: &'static str) -> Variable {
    Variable::real(vr, name).parameter(start).unit("m").display("mm").range(-10.0, 10.0).describe(text)
}

const LINKS: &[Parameter<Links>] = Links::PARAMETERS;

pub static VARIABLES: [Variable; COUNT] = Declaration::new()
    .variables(&[
        out(Q_REF[0], "q1_ref", "rad", "deg", "Joint 1 angle (from the neutral pose) that puts the TCP on the path"),
        out(Q_REF[1], "q2_ref", "rad", "deg", "Joint 2 angle (from the neutral pose) that puts the TCP on the path"),
        out(DQ_REF[0], "dq1_ref", "rad/s", "deg/s", "First derivative of q1_ref (exact, through the inverse kinematics)"),
        out(DQ_REF[1], "dq2_ref", "rad/s", "deg/s", "First derivative of q2_ref (exact, through the inverse kinematics)"),
        out(DDQ_REF[0], "ddq1_ref", "rad/s2", "deg/s2", "Second derivative of q1_ref (exact)"),
        out(DDQ_REF[1], "ddq2_ref", "rad/s2", "deg/s2", "Second derivative of q2_ref (exact)"),
        out(X_REF, "x_ref", "m", "mm", "x of the TCP on the path (joint 1 at the origin)"),
        out(Y_REF, "y_ref", "m", "mm", "y of the TCP on the path"),
        Variable::enumeration(PATH, "path", &PATHS).parameter(1.0).describe(
        "Path: 1 = hold (x_a, y_a); 2 = straight line from (x_a, y_a) to (x_b, y_b) over duration from t0, rest to rest \
             (quintic time law); 3 = circle around (x_c, y_c) of radius and frequency from phase, its speed rising smoothly \
             over duration from t0",
    ),
        point(X_A, "x_a", -0.4, "x of the hold point and the line's start (default: the TCP of the neutral pose)"),
        point(Y_A, "y_a", 0.5, "y of the hold point and the line's start"),
        point(X_B, "x_b", -0.35, "x of the line's end"),
        point(Y_B, "y_b", 0.45, "y of the line's end"),
        point(X_C, "x_c", -0.42, "x of the circle's centre (default: the circle through the neutral TCP)"),
        point(Y_C, "y_c", 0.5, "y of the circle's centre"),
        Variable::real(RADIUS, "radius").parameter(0.02).unit("m").display("mm").range(0.0, 10.0).describe("Radius of the circle"),
        Variable::real(FREQUENCY, "frequency")
        .parameter(0.5)
        .unit("Hz")
        .range(-100.0, 100.0)
        .describe("Revolutions per second on the circle (negative: clockwise)"),
        Variable::real(PHASE, "phase")
        .parameter(0.0)
        .unit("rad")
        .display("deg")
        .range(-2.0 * PI, 2.0 * PI)
        .describe("Angle of the circle's start point seen from its centre (0: to the right of the centre)"),
        Variable::real(T0, "t0").parameter(0.0).unit("s").range(-1e9, 1e9).describe("Time at which the line or the circle starts to move"),
        Variable::real(DURATION, "duration")
        .parameter(1.0)
        .unit("s")
        .range(0.0, 1e6)
        .describe("Duration of the line's motion; for the circle the time over which its speed rises from 0 (0: at once)"),
        Variable::enumeration(ELBOW, "elbow", &ELBOWS)
        .parameter(1.0)
        .describe("Elbow branch of the inverse kinematics: +1 = angle of link 2 against link 1 in [0, 180 deg] (the neutral pose's), -1 = the mirror image"),
        Variable::declared(L1, &find(LINKS, "l1")),
        Variable::declared(L2, &find(LINKS, "l2")),
        Variable::declared(Q1_NEUTRAL, &find(LINKS, "q1_neutral")),
        Variable::declared(Q2_NEUTRAL, &find(LINKS, "q2_neutral")),
    ])
    .done();
