//! The master side of FMI 2.0 co-simulation, for any FMU.
//!
//! - [`fmu`]: an .fmu on disk, unpacked, its modelDescription.xml read
//!   (`fmi2-schema`), its binary for this platform loaded
//! - [`ffi`]: the C functions of a loaded binary and one instance of it
//!   (the only unsafe code of the crate), and [`logger`], the callbacks
//!   that collect what an FMU logs
#![deny(unsafe_code)]

mod error;
#[allow(unsafe_code)]
pub mod ffi;
pub mod fmu;

pub use error::{Error, Result};
pub use ffi::logger;
pub use ffi::{Api, FmiError, Instance, LogMessage};
pub use fmu::Fmu;
