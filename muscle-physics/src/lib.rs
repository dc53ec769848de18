//! Physics of parallel McKibben muscles lifting an arm (MODEL_SPEC.md §1).
//! Pure Rust, SI units, no FMI. The controller's model-based feedforward and
//! the plant use the same functions, so they cannot disagree.
//!
//! - `kinematics`: stroke, volume, effective area, flow demand
//! - `valve`: spool lag and orifice flow
//! - `plant`: the hydraulic arm ODE (right-hand side and Jacobian)
//! - `integrators`: the ODE steppers the plant FMU uses

pub mod integrators;
pub mod kinematics;
pub mod plant;
pub mod valve;

pub use kinematics::{Kinematics, MuscleArmGeometry};
