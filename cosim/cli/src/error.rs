//! What can fail in a `cosim` command. `main` prints each as one line,
//! `cosim: {e}`, the text it printed when the errors were strings.

use std::path::{Path, PathBuf};

/// A failure of a command: the master's (the papers' experiments fail with
/// it too), or the command line's own.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The master failed: loading, wiring or running a system, a fit, a
    /// sweep, a paper's experiment.
    #[error(transparent)]
    Cosim(#[from] cosim::Error),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// An error of an argument, which the message names before the
    /// error's own (`--param plant.x=1: ...`).
    #[error("{context}: {source}")]
    In { context: String, source: Box<Error> },
    /// Any other reason, as a sentence: an invalid argument.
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

/// Back into the master's error, for the closures the master calls (a
/// fit's system builder): the master's own errors as they were, the others
/// by their message.
impl From<Error> for cosim::Error {
    fn from(e: Error) -> cosim::Error {
        match e {
            Error::Cosim(e) => e,
            Error::Io { path, source } => cosim::Error::Io { path, source },
            other => cosim::Error::Invalid(other.to_string()),
        }
    }
}
