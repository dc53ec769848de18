//! What can fail on the host side: loading an .fmu and instantiating it.
//! Each Display is the one line the command line prints.

use std::path::PathBuf;

/// A failure of [`Fmu::load`](crate::Fmu::load), [`Api::load`](crate::Api::load)
/// or [`Instance::new`](crate::Instance::new).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The .fmu cannot be opened.
    #[error("{}: {source}", path.display())]
    Open { path: PathBuf, source: std::io::Error },
    /// The file is not a zip archive.
    #[error("{}: not an FMU archive: {source}", path.display())]
    NotAnArchive { path: PathBuf, source: zip::result::ZipError },
    /// An SSP archive given where an FMU is expected.
    #[error("{shown} is an SSP system, not an FMU: run it with `cosim run {shown}`", shown = path.display())]
    IsSsp { path: PathBuf },
    /// A zip archive without modelDescription.xml.
    #[error("{}: not an FMU archive (no modelDescription.xml at its root)", path.display())]
    NoModelDescription { path: PathBuf },
    /// Unzipping into the temporary folder failed.
    #[error("{}: cannot unpack: {source}", path.display())]
    Unpack { path: PathBuf, source: zip::result::ZipError },
    /// The unpacked modelDescription.xml cannot be read.
    #[error("{}: modelDescription.xml: {source}", path.display())]
    ReadModelDescription { path: PathBuf, source: std::io::Error },
    /// modelDescription.xml is not a valid model description (fmi2-schema's reason).
    #[error("{}: {reason}", path.display())]
    ModelDescription { path: PathBuf, reason: String },
    /// Not FMI 2.0.
    #[error("{}: fmiVersion {version} is not 2.0", path.display())]
    FmiVersion { path: PathBuf, version: String },
    /// No CoSimulation element.
    #[error("{}: not a co-simulation FMU (no CoSimulation element)", path.display())]
    NotCoSimulation { path: PathBuf },
    /// The binary cannot be loaded (the loader's reason, with its cause).
    #[error("{}: {reason}", path.display())]
    Library { path: PathBuf, reason: String },
    /// The binary lacks an FMI 2.0 function.
    #[error("{}: {source}", path.display())]
    Symbol { path: PathBuf, source: libloading::Error },
    /// A name, GUID or resource URI with a NUL byte.
    #[error(transparent)]
    Nul(#[from] std::ffi::NulError),
    /// fmi2Instantiate returned NULL; what the FMU logged.
    #[error("{instance}: fmi2Instantiate failed: {}", messages.join("; "))]
    Instantiate { instance: String, messages: Vec<String> },
}

/// Results of the host side.
pub type Result<T> = std::result::Result<T, Error>;
