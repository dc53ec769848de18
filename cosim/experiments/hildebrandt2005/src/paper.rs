//! What Hildebrandt 2005 states in numbers, to set the results beside.
//! The paper publishes no measured values, only aims and plots.

use std::f64::consts::PI;

/// The torque loop the paper designs for: "a control frequency of about
/// 20 Hz", read as its bandwidth (Hz).
pub const TORQUE_BANDWIDTH_AIM: f64 = 20.0;
/// The valve dynamics the paper neglects against it (Hz).
pub const VALVE_BANDWIDTH: f64 = 100.0;
/// Each joint's range (rad).
pub const JOINT_RANGE: f64 = 15.0 * PI / 180.0;
/// The measured plot: joint 2 over about 10 deg within 0-6 s, joint 1 held.
pub const JOINT2_SWING: f64 = 10.0 * PI / 180.0;
pub const JOINT2_DURATION: f64 = 6.0;
