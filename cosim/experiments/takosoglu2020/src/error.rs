//! What can fail in this paper's experiments. Each Display is the one line
//! the command line prints, as it was when the errors were strings.

use std::path::{Path, PathBuf};

/// A failure of an experiment, a study or a report.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The master failed: loading, wiring or running a system, a fit, a
    /// sweep, a plot.
    #[error(transparent)]
    Cosim(#[from] cosim::Error),
    /// The declaration lacks what was asked (an experiment, a variant, a
    /// parameter set).
    #[error(transparent)]
    Spec(#[from] system_spec::Error),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// Any other reason, as a sentence: an invalid argument or result.
    #[error("{0}")]
    Invalid(String),
}

impl Error {
    /// An I/O failure on `path`.
    pub fn io(path: impl AsRef<Path>, source: std::io::Error) -> Error {
        Error::Io { path: path.as_ref().to_owned(), source }
    }
}

/// Back into the master's error, for the closures and traits the master
/// calls (sweeps, fits): the master's own errors as they were, the others
/// by their message.
impl From<Error> for cosim::Error {
    fn from(e: Error) -> cosim::Error {
        match e {
            Error::Cosim(e) => e,
            Error::Spec(e) => cosim::Error::Spec(e),
            Error::Io { path, source } => cosim::Error::Io { path, source },
            Error::Invalid(s) => cosim::Error::Invalid(s),
        }
    }
}
