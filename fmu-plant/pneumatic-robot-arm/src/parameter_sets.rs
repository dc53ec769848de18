//! The named parameter set of docs/hildebrandt2005.md, shipped as an SSP
//! parameter file (.ssv) by the packager.

use fmi2_slave::ParameterSet;
use parameters::Declared;
use pneumatic_robot::RobotParameters;

/// H-SPEC: the defaults, listed so that a master can return to them after
/// changing the plant (every link, joint, muscle, valve and air value).
pub const H_SPEC: ParameterSet = ParameterSet {
    name: "H-SPEC",
    gloss: "Hildebrandt et al. 2005, the paper's robot completed where the paper is silent (the defaults)",
    description: "Hildebrandt et al. 2005 as docs/hildebrandt2005.md completes it (the FMU's defaults): Festo-class \
                  20 mm muscles of 0.4 m on 0.1 m pulleys, 6 bar supply, links 0.5/0.4 m in a horizontal plane.",
    physics: || RobotParameters::H_SPEC.values(),
    more: &[],
};

pub const SETS: &[ParameterSet] = &[H_SPEC];
