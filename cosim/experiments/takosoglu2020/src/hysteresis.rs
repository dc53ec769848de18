//! The muscles' hysteresis loop on the plant alone: the two regulators
//! (valve = 2) cycle the muscles' pressures slowly in opposition (2.5 bar
//! ± 1 bar, 10 s), the arm's angle against the pressure difference, with
//! the friction off and on (docs/muscle-hysteresis.md).

use crate::Error;
use cosim::Setup;
use cosim::hysteresis::{Axis, Cycle, Loops};
use cosim::system::Value;
use signals::Sine;

pub const X: Axis<'static> = Axis { name: "p1 - p2", unit: "Pa", display: "bar", scale: 1e-5 };
pub const Y: Axis<'static> = Axis { name: "phi", unit: "rad", display: "deg", scale: 180.0 / std::f64::consts::PI };

/// Both loops at the plant's set.
pub fn loops(setup: &Setup) -> Result<Loops, Error> {
    let pressure = |sign: f64| Sine { offset: 2.5e5, amplitude: sign * 1e5, frequency: 0.1, phase: 0.0 };
    let cycle = Cycle {
        component: "plant",
        drives: vec![("plant.p1_cmd", pressure(1.0)), ("plant.p2_cmd", pressure(-1.0))],
        period: 10.0,
        settings: vec![("plant.valve", Value::si(2.0))],
        x: vec![("plant.p1", 1.0), ("plant.p2", -1.0)],
        y: vec![("plant.phi", 1.0)],
    };
    Loops::run(setup, &cycle)
}
