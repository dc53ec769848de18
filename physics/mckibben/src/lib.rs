//! McKibben muscle geometry, pure Rust, SI units, no FMI.
//!
//! - [`braid`]: N identical muscles with inextensible fibres on a moment
//!   arm (Meller 2018, Eq. 1-3): stroke, volume, effective area, flow
//!   demand. The hydraulic plant and the controller's feedforward use the
//!   same functions, so they cannot disagree.
//! - [`hysteresis`]: the muscles' friction and hysteresis, a Dahl element
//!   with a pressure-dependent level, for every plant.
#![forbid(unsafe_code)]

pub mod braid;
pub mod hysteresis;
pub mod polynomial;
pub mod tondu;

pub use braid::{ALPHA_NEUTRAL, Kinematics, MuscleArmGeometry, MusclePoint, sin_cos};
