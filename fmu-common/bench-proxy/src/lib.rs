//! The bench proxy: an FMU with a plant's inputs and outputs whose doStep
//! is answered by a test bench over UDP. A master swaps the plant FMU for
//! `<Plant>Proxy.fmu` and keeps the controller FMU.
//!
//! One binary serves every plant: the packager writes each proxy's
//! modelDescription.xml from its plant's declaration (`interface`), and the
//! binary reads it back when an instance is created (`model`). Why a proxy
//! FMU rather than an adapter inside our master: it works in every master
//! the plant FMU works in (fmpy, libcosim, Ecos, containers), so the
//! hardware-in-the-loop setup is the simulation setup with one FMU
//! exchanged. The link's policy (sessions, retransmission, hold and count,
//! stale replies, fmi2Discard after `max_lost`) is described in `model`.
#![forbid(unsafe_code)]

pub mod interface;
pub mod model;

pub use interface::proxy_info;
pub use model::Proxy;

fmi2_slave::export_fmu!(crate::Proxy);
