//! A co-simulation master for FMI 2.0 co-simulation FMUs. Nothing here
//! names a system: the papers' experiments build on it (cosim/experiments).
//!
//! - [`system`]: couple instances by variable name and run them in a
//!   defined order with a fixed communication step, in simulated or wall-
//!   clock time
//! - [`bare`]: the same system stepped by the plainest loop, the yardstick
//!   of the master's own cost
//! - [`setup`]: runs of a declared system (`systems/*.toml`): FMUs and
//!   parameter sets loaded once, each run wired from the declaration
//! - [`ssp`]: any SSP 1.0 system, from its .ssp archive
//! - [`metrics`]: step-response and frequency-response metrics, the
//!   integral performance indices, limit cycles
//! - [`identify`]: a first-order-plus-dead-time model from a step response
//!   (tangent and least squares), Ziegler-Nichols tables
//! - [`hysteresis`]: the quasi-static loop of a plant, with the muscles'
//!   friction on and off, and its width
//! - [`fit`]: Levenberg–Marquardt least squares with confidence intervals,
//!   and the fit of any system's parameters to a recorded run
//! - [`recorded`]: checked `name [unit]` CSV tables a user brings
//! - [`sweep`]: grids and Monte Carlo over parameters, on threads,
//!   resumable, bit-identical whatever the thread count
//! - [`stats`]: quantiles and the summary of a sample
//! - [`format`](mod@format): how numbers and CSV columns are written (`name [unit]`)
//! - [`plot`]: SVG panels in one style for every system
//! - [`report`]: a system's report as one self-contained HTML page
//! - [`table`]: a table of results for the terminal, a CSV file and a page
//! - [`progress`]: a progress bar in a terminal, one line per run in a log
//! - [`parallel`]: independent runs on threads, results in order
//! - [`bench`](mod@bench): a test-bench emulator that answers a plant's proxy FMU
//! - [`relay`](mod@relay): a seeded UDP relay that loses, duplicates, reorders and
//!   delays datagrams (a network emulator in user space)
//!
//! Loading FMUs and calling them is `fmi2-host`; reference signals are the
//! `signals` crate.
#![forbid(unsafe_code)]

pub mod bare;
pub mod bench;
mod error;
pub mod fit;
pub mod format;
pub mod hysteresis;
pub mod identify;
pub mod metrics;
pub mod paper;
pub mod parallel;
pub mod plot;
pub mod progress;
pub mod recorded;
pub mod relay;
pub mod report;
pub mod setup;
pub mod ssp;
pub mod stats;
pub mod sweep;
pub mod system;
pub mod table;
pub mod tracking;

pub use error::{Error, Result};
pub use fmi2_host::{Fmu, Instance};
pub use setup::{Run, Setup};
pub use system::{Order, System, Trace, Value};
