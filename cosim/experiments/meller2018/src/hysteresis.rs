//! The muscles' hysteresis loop on the plant alone: the valve command
//! cycled slowly (±0.08 V, 20 s), the muscle pressure against the arm's
//! angle, with the friction off and on (docs/muscle-hysteresis.md).

use crate::Error;
use cosim::Setup;
use cosim::hysteresis::{Axis, Cycle, Loops};
use signals::Sine;

pub const X: Axis<'static> = Axis { name: "theta", unit: "rad", display: "deg", scale: 180.0 / std::f64::consts::PI };
pub const Y: Axis<'static> = Axis { name: "p_m", unit: "Pa", display: "bar", scale: 1e-5 };

/// Both loops at the plant's set.
pub fn loops(setup: &Setup) -> Result<Loops, Error> {
    let cycle = Cycle {
        component: "plant",
        drives: vec![("plant.u_v", Sine { offset: 0.0, amplitude: 0.08, frequency: 0.05, phase: 0.0 })],
        period: 20.0,
        settings: Vec::new(),
        x: vec![("plant.theta", 1.0)],
        y: vec![("plant.p_m", 1.0)],
    };
    Loops::run(setup, &cycle)
}
