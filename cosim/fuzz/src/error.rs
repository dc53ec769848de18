//! What can stop the fuzzer (a finding is not an error: it is reported).
//! Each Display is the one line `fmu-fuzz` prints.

use std::path::{Path, PathBuf};

/// A failure of the fuzzer itself: an FMU that does not load, a corpus
/// that does not read, an instance that cannot be set up.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Loading an FMU failed.
    #[error(transparent)]
    Host(#[from] fmi2_host::Error),
    /// A name with a NUL byte.
    #[error(transparent)]
    Nul(#[from] std::ffi::NulError),
    /// Reading a file failed.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// An error in a context, which the message names before the error's own.
    #[error("{context}: {source}")]
    In { context: String, source: Box<Error> },
    /// Any other reason, as a sentence: an invalid argument or corpus line,
    /// an FMI call that failed while setting up.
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
