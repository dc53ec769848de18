//! Physics of parallel McKibben muscles lifting an arm (MODEL_SPEC.md §1).
//! Pure Rust, SI units, no FMI. The controller's model-based feedforward and
//! the plant use the same functions, so they cannot disagree.

pub mod kinematics;

pub use kinematics::{Kinematics, MuscleArmGeometry};
