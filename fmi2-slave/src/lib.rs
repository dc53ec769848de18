//! A generic FMI 2.0 co-simulation slave.
//!
//! A model implements [`Model`] (its variables, initialisation, one step, and
//! its internal state for snapshots) and exports itself with one line,
//! `fmi2_slave::export_fmu!(MyModel);`. Everything FMI-specific lives here:
//! the C ABI (`abi`, the only unsafe code), the state machine (`state`),
//! variable access rules (`variables`, `instance`), modelDescription.xml
//! (`xml`), FMU-state snapshots (`snapshot`) and logging (`log`).

pub mod abi;
pub mod ffi_types;
pub mod guid;
pub mod instance;
pub mod log;
pub mod model;
pub mod resource;
pub mod snapshot;
pub mod state;
pub mod units;
pub mod values;
pub mod variables;
pub mod xml;

pub use ffi_types as ffi;
pub use instance::{Instance, LogSink, Status};
pub use model::{Experiment, Model, ModelError, ModelInfo, ParameterSet};
pub use snapshot::{SnapshotError, StateReader, StateWriter};
pub use values::{Values, Vr};
pub use variables::Variable;
