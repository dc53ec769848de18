//! A generic FMI 2.0 co-simulation slave.
//!
//! A model implements [`Model`] (its interface, initialisation, one step,
//! and its internal state for snapshots) and exports itself with one line,
//! `fmi2_slave::export_fmu!(MyModel);`. Everything FMI-specific lives here:
//! the C boundary (`boundary`, the only unsafe code of the layer), the state
//! machine (`state`), variable access rules (`variables`, `instance`),
//! modelDescription.xml (`description`, written with the types of
//! `fmi2-schema`), FMU-state snapshots (`snapshot`) and logging (`log`).
//! The layer knows no model: units, parameters and documentation are each
//! model's own declaration.
#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod boundary;
pub mod declaration;
pub mod description;
pub mod guid;
pub mod instance;
pub mod log;
pub mod model;
pub mod resource;
pub mod snapshot;
pub mod state;
pub mod values;
pub mod variables;

pub use declaration::Declaration;
/// The C types of the FMI 2.0 headers (from `fmi2-schema`).
pub use fmi2_schema::c_api as ffi;
pub use fmi2_schema::units::{self, Unit, si};
pub use instance::{Instance, LogSink, Status};
pub use model::{Experiment, Model, ModelError, ModelInfo, ParameterSet, Restored};
pub use snapshot::{Integration, SnapshotError, StateReader, StateWriter};
pub use values::{Values, Vr};
pub use variables::Variable;
