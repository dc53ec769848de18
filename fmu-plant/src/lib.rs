//! HydraulicMuscleArm: the plant of Meller 2018 as an FMI 2.0 co-simulation
//! FMU. `variables` is the interface, `model` the wiring of the physics in
//! `muscle-physics` (equations, integrators) to the FMI layer.

pub mod model;
pub mod parameter_sets;
pub mod variables;

pub use model::Plant;

/// Equations and integration for documentation/index.html.
pub const DOCUMENTATION: &str = include_str!("documentation.html");

fmi2_slave::export_fmu!(crate::Plant);
