//! What can fail in the master. Each Display is the one line the command
//! line prints (`cosim: {e}`), as it was when the errors were strings.

use crate::identify::IdentifyError;
use fmi2_host::FmiError;
use std::path::{Path, PathBuf};

/// A failure of the master: loading, wiring, running, reading and writing.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An FMI call returned fmi2Error or worse (with what the FMU logged).
    #[error(transparent)]
    Fmi(#[from] FmiError),
    /// Loading or instantiating an FMU failed.
    #[error(transparent)]
    Host(#[from] fmi2_host::Error),
    /// The system's declaration is inconsistent, or lacks what was asked.
    #[error(transparent)]
    Spec(#[from] system_spec::Error),
    /// A step response that cannot be identified.
    #[error(transparent)]
    Identify(#[from] IdentifyError),
    /// No instance of that name in the system (`suggestion`: "; did you
    /// mean `x`?" or empty).
    #[error("no instance named `{instance}`{suggestion}")]
    NoInstance { instance: String, suggestion: String },
    /// The instance's FMU has no variable of that name.
    #[error("`{instance}` has no variable `{name}`{suggestion}")]
    NoVariable { instance: String, name: String, suggestion: String },
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// Drawing a plot failed (plotters' reason).
    #[error("{0}")]
    Plot(String),
    /// An error in a context (a component, a parameter, an input), which
    /// the message names before the error's own.
    #[error("{context}: {source}")]
    In { context: String, source: Box<Error> },
    /// Any other reason, as a sentence: an invalid argument, table or
    /// specification.
    #[error("{0}")]
    Invalid(String),
}

impl Error {
    /// An I/O failure on `path`.
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Error {
        Error::Io { path: path.as_ref().to_owned(), source }
    }

    /// This error in `context` (shown as `{context}: {self}`).
    pub fn within(self, context: impl Into<String>) -> Error {
        Error::In { context: context.into(), source: Box::new(self) }
    }
}

/// Results of the master.
pub type Result<T> = std::result::Result<T, Error>;
