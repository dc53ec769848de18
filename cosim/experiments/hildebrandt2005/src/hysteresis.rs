//! The muscles' hysteresis loop on the plant alone: joint 1's two valves
//! cycled slowly in opposition (±0.1, 4 s), the torque of its muscles
//! against its angle, with the friction off and on
//! (docs/muscle-hysteresis.md).

use crate::Error;
use cosim::Setup;
use cosim::hysteresis::{Axis, Cycle, Loops};
use signals::Sine;

pub const X: Axis<'static> = Axis { name: "q1", unit: "rad", display: "deg", scale: 180.0 / std::f64::consts::PI };
pub const Y: Axis<'static> = Axis { name: "tau1", unit: "N.m", display: "N.m", scale: 1.0 };

/// Both loops at the plant's set of the joint-space system.
pub fn loops(setup: &Setup) -> Result<Loops, Error> {
    let valve = |sign: f64| Sine { offset: 0.0, amplitude: sign * 0.1, frequency: 0.25, phase: 0.0 };
    let cycle = Cycle {
        component: "plant",
        drives: vec![("plant.u1", valve(1.0)), ("plant.u2", valve(-1.0))],
        period: 4.0,
        settings: Vec::new(),
        x: vec![("plant.q1", 1.0)],
        y: vec![("plant.tau1", 1.0)],
    };
    Loops::run(setup, &cycle)
}
