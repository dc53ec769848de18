//! The controller's model parameters of the set H-SPEC (docs/hildebrandt2005.md),
//! the same values as the plant's set of that name, shipped as .ssv.

use crate::variables::STOP_ANGLE;
use fmi2_slave::ParameterSet;
use parameters::Declared;
use pneumatic_robot::RobotParameters;

/// H-SPEC: the plant model the controller assumes, as the plant's defaults.
pub const H_SPEC: ParameterSet = ParameterSet {
    name: "H-SPEC",
    gloss: "Hildebrandt et al. 2005, the paper's robot completed where the paper is silent (the defaults)",
    description: "The plant model of the set H-SPEC (docs/hildebrandt2005.md), the controller's defaults: links, \
                  muscles, valves and air as in PneumaticRobotArm.",
    physics: || {
        let h = RobotParameters::H_SPEC;
        [h.links.values(), h.drive.values(), vec![(STOP_ANGLE.meta.name, (STOP_ANGLE.get)(&h))]].concat()
    },
    more: &[],
};

pub const SETS: &[ParameterSet] = &[H_SPEC];
