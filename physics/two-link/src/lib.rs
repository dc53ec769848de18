//! The planar two-link arm, pure Rust, SI units, no FMI.
//!
//! Joint angles q are measured from a neutral pose: the absolute angles are
//! θ1 = q1_neutral + q1 (link 1 against the x axis) and θ2 = q2_neutral + q2
//! (link 2 against link 1). A payload sits at the tool centre point (TCP),
//! the end of link 2. Gravity acts along −y of the plane with g·sin(incl):
//! incl = 0 is a horizontal plane (no gravity), 90° a vertical one.
//!
//! - [`dynamics`]: M(q), C(q, q̇), G(q), energies, forward dynamics
//! - [`kinematics`]: TCP position, Jacobian, inverse kinematics with the
//!   elbow branch as a parameter, and Cartesian paths (x, y with two
//!   derivatives) mapped to joint angles with two derivatives
//!
//! The plant and the controller of the Hildebrandt et al. (2005) robot use
//! the same code, so the controller's model is exactly the plant's.
#![forbid(unsafe_code)]

pub mod dynamics;
pub mod kinematics;

pub use dynamics::{Dynamics, Matrix2};
pub use kinematics::{Elbow, JointPath, Kinematics, PathPoint, Reach};

use parameters::{Declared, Meta, Parameter, field};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// Standard gravity, m/s².
pub const G_ACC: f64 = 9.81;

/// The links, their masses and the payload (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Links {
    /// Link lengths (joint to joint, joint 2 to the TCP).
    pub l1: f64,
    pub l2: f64,
    /// Link masses.
    pub m1: f64,
    pub m2: f64,
    /// Distance of each link's centre of mass from its proximal joint.
    pub lc1: f64,
    pub lc2: f64,
    /// Moment of inertia of each link about its centre of mass.
    pub i1: f64,
    pub i2: f64,
    /// Point mass at the TCP.
    pub m_p: f64,
    /// Inclination of the plane of motion against the horizontal (rad).
    pub incl: f64,
    /// Absolute angles of the neutral pose (q = 0).
    pub q1_neutral: f64,
    pub q2_neutral: f64,
}

impl Links {
    /// The absolute angles (θ1, θ2) of the joint angles q.
    pub fn absolute(&self, q: [f64; 2]) -> [f64; 2] {
        [self.q1_neutral + q[0], self.q2_neutral + q[1]]
    }

    /// The links of the set H-SPEC of Hildebrandt et al. (2005) as the
    /// project completes it (docs/hildebrandt2005.md): 0.5 m and 0.4 m
    /// uniform links in a horizontal plane.
    pub const H_SPEC: Links = Links {
        l1: 0.5,
        l2: 0.4,
        m1: 2.0,
        m2: 1.5,
        lc1: 0.25,
        lc2: 0.2,
        i1: 2.0 * 0.5 * 0.5 / 12.0,
        i2: 1.5 * 0.4 * 0.4 / 12.0,
        m_p: 0.5,
        incl: 0.0,
        q1_neutral: std::f64::consts::FRAC_PI_2,
        q2_neutral: std::f64::consts::FRAC_PI_2,
    };
}

const H: Links = Links::H_SPEC;

/// The links' parameters with the names of the robot's FMU interfaces. The
/// ranges are physical and keep the dynamics free of divisions by zero
/// (lengths and inertias positive); relations between them (lc1 <= l1) are
/// each model's validation.
impl Declared for Links {
    const DEFAULTS: Links = H;
    const PARAMETERS: &'static [Parameter<Links>] = &[
        Meta::real("l1", "m")
            .display("mm")
            .range(0.01, 5.0)
            .describe("Length of link 1 (joint 1 to joint 2)")
            .source("[ASSUMED]")
            .of(field!(H, l1)),
        Meta::real("l2", "m")
            .display("mm")
            .range(0.01, 5.0)
            .describe("Length of link 2 (joint 2 to the TCP)")
            .source("[ASSUMED]")
            .of(field!(H, l2)),
        Meta::real("m1", "kg").range(0.0, 100.0).describe("Mass of link 1").source("[ASSUMED]").of(field!(H, m1)),
        Meta::real("m2", "kg").range(0.0, 100.0).describe("Mass of link 2").source("[ASSUMED]").of(field!(H, m2)),
        Meta::real("lc1", "m")
            .display("mm")
            .range(0.0, 5.0)
            .describe("Distance of link 1's centre of mass from joint 1 (at most l1)")
            .source("[ASSUMED] mid-link")
            .of(field!(H, lc1)),
        Meta::real("lc2", "m")
            .display("mm")
            .range(0.0, 5.0)
            .describe("Distance of link 2's centre of mass from joint 2 (at most l2)")
            .source("[ASSUMED] mid-link")
            .of(field!(H, lc2)),
        Meta::real("I1", "kg.m2")
            .range(1e-6, 100.0)
            .describe("Moment of inertia of link 1 about its centre of mass")
            .source("[DERIVED] m1 l1²/12 of a slender link")
            .of(field!(H, i1)),
        Meta::real("I2", "kg.m2")
            .range(1e-6, 100.0)
            .describe("Moment of inertia of link 2 about its centre of mass")
            .source("[DERIVED] m2 l2²/12 of a slender link")
            .of(field!(H, i2)),
        Meta::real("m_p", "kg")
            .range(0.0, 100.0)
            .describe("Payload, a point mass at the TCP")
            .source("[ASSUMED] payload")
            .of(field!(H, m_p)),
        Meta::real("incl", "rad")
            .display("deg")
            .range(-90.0 * DEG, 90.0 * DEG)
            .describe("Inclination of the plane of motion: 0 = horizontal (no gravity), 90 deg = vertical (gravity g along -y)")
            .source("[ASSUMED] horizontal plane; the paper does not say")
            .of(field!(H, incl)),
        Meta::real("q1_neutral", "rad")
            .display("deg")
            .range(-180.0 * DEG, 180.0 * DEG)
            .describe("Absolute angle of link 1 against the x axis at q1 = 0")
            .source("[ASSUMED] the paper's angle plots lie near 90°, and a stretched arm is singular")
            .of(field!(H, q1_neutral)),
        Meta::real("q2_neutral", "rad")
            .display("deg")
            .range(-180.0 * DEG, 180.0 * DEG)
            .describe("Angle of link 2 against link 1 at q2 = 0")
            .source("[ASSUMED] 90 deg, away from the stretched singularity")
            .of(field!(H, q2_neutral)),
    ];
}

#[cfg(test)]
mod declaration {
    #[test]
    fn the_table_declares_every_field_once() {
        parameters::testing::check_table::<super::Links>(&[]);
    }
}
