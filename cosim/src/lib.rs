//! A co-simulation master for FMI 2.0 co-simulation FMUs, and the Meller
//! 2018 experiments on this project's two FMUs.
//!
//! - `fmu`, `model_description`, `ffi`: load any FMU (zip, quick-xml,
//!   libloading) and call it (`ffi` is the only unsafe code)
//! - `system`: couple instances by variable name and run them in a defined
//!   order with a fixed communication step
//! - `signals`: Eq. 9 step, steps, sines, chirps, CSV tables
//! - `metrics`: the metric definitions of MODEL_SPEC.md §3.3
//! - `experiments`, `tuning`, `report`, `plots`, `paper`: the main job
//! - `bench`: a test-bench emulator that answers HydraulicMuscleArmProxy
//!   over UDP with a plant FMU

pub mod bench;
pub mod experiments;
pub mod ffi;
pub mod fmu;
pub mod metrics;
pub mod model_description;
pub mod paper;
pub mod plots;
pub mod report;
pub mod signals;
pub mod ssv;
pub mod system;
pub mod tuning;

pub use fmu::Fmu;
pub use system::{System, Trace};
