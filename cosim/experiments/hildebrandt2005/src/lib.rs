//! The experiments of Hildebrandt et al. 2005 on the co-simulation of its
//! FMUs (docs/hildebrandt2005.md), on top of the generic master `cosim`:
//!
//! - `torque`: the torque loop's frequency response per joint (clamped,
//!   free, and with the spool's 100 Hz lag removed), its -3 dB bandwidth
//! - `tracking`: joint 2 alone over 10 deg, TCP circles and a line, their
//!   errors; the same with a force proportional to the pressure in the
//!   plant, in the controller's model or in both (the paper's modelling point)
//! - `stiffness`: an external torque on each joint under the maximum-
//!   stiffness mean pressure and under fixed ones: the early deflection, the
//!   peak under a short pulse, the static stiffness with the position loop
//!   opened, and the position loop's settled deflection
//! - `campaign`: all of it, in parallel; `paper`: the paper's aims;
//!   `report`, `html`, `plots`: the numbers; `cli`: `cosim hildebrandt`
//! - `hysteresis`: the muscles' quasi-static loop, friction off and on
//!
//! The TCP loop is declared in `systems/hildebrandt2005.toml`, the loop with
//! joint references and external torques as signals in
//! `systems/hildebrandt2005-joints.toml`.
#![forbid(unsafe_code)]

pub mod campaign;
pub mod cli;
pub mod entry;
pub mod html;
pub mod hysteresis;
pub mod paper;
pub mod plots;
pub mod report;
pub mod stiffness;
pub mod torque;
pub mod tracking;

/// The experiments fail with the master's error: every reason they give is one
/// it already has (a declaration, a file, an FMI call, an invalid argument).
pub use cosim::Error;

use pneumatic_robot::RobotParameters;
use system_spec::SystemSpec;

/// The TCP loop's declaration (TcpPath, controller, plant), compiled in.
pub const DECLARATION: &str = include_str!("../../../../systems/hildebrandt2005.toml");
/// The joint-space loop's declaration.
pub const JOINTS: &str = include_str!("../../../../systems/hildebrandt2005-joints.toml");

/// The parameters of the set H-SPEC, which both declarations load.
pub const H: RobotParameters = RobotParameters::H_SPEC;

pub fn system() -> SystemSpec {
    SystemSpec::parse(DECLARATION, "systems/hildebrandt2005.toml").expect("the declaration is checked by the tests")
}

pub fn joints_system() -> SystemSpec {
    SystemSpec::parse(JOINTS, "systems/hildebrandt2005-joints.toml").expect("the declaration is checked by the tests")
}

/// The TCP loop's FMUs and sets from `dist`.
pub fn setup(dist: &std::path::Path) -> Result<cosim::Setup, Error> {
    cosim::Setup::load(system(), dist, &[])
}

/// The joint-space loop's FMUs and sets from `dist`.
pub fn joints_setup(dist: &std::path::Path) -> Result<cosim::Setup, Error> {
    cosim::Setup::load(joints_system(), dist, &[])
}

#[cfg(test)]
mod tests {
    use super::H;
    use two_link::{Elbow, Kinematics};

    #[test]
    fn the_declarations_read() {
        let s = super::system();
        assert_eq!(s.name, "PneumaticRobotArm");
        assert_eq!(s.components.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["controller", "plant", "path"]);
        let j = super::joints_system();
        assert_eq!(j.name, "PneumaticRobotJoints");
        assert_eq!(j.signals.len(), 4);
    }

    /// The circles start the arm at rest on their first point: the declared
    /// start angles must be that point's inverse kinematics.
    #[test]
    fn the_circles_start_the_arm_on_the_path() {
        let s = super::system();
        let k = Kinematics::new(&H.links, Elbow::Positive);
        for name in ["circle_05", "circle_025"] {
            let e = s.experiment(name).unwrap();
            let get = |p: &str| e.parameters.iter().find(|(n, _)| n == p).and_then(|(_, v)| v.as_f64()).unwrap();
            let (x_c, y_c, r, phase) = (get("path.x_c"), get("path.y_c"), get("path.radius"), get("path.phase"));
            let q = k.inverse([x_c + r * phase.cos(), y_c + r * phase.sin()]).unwrap();
            assert!((q[0] - get("plant.q1_start")).abs() < 1e-9 && (q[1] - get("plant.q2_start")).abs() < 1e-9, "{name}: {q:?}");
        }
    }
}
