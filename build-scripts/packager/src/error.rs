//! What can fail while packaging. Each Display is the one line
//! `fmu-packager` prints.

use std::path::{Path, PathBuf};

/// A failure of the packager: a file, a system declaration, or a
/// declaration that does not fit the FMUs.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// A system declaration that does not read.
    #[error(transparent)]
    Spec(#[from] system_spec::Error),
    /// Writing an archive failed.
    #[error("{entry}: {source}")]
    Zip { entry: String, source: zip::result::ZipError },
    /// An error in a context (an FMU, a system), which the message names
    /// before the error's own.
    #[error("{context}: {source}")]
    In { context: String, source: Box<Error> },
    /// Any other reason, as a sentence.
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

/// Results of the packager.
pub type Result<T> = std::result::Result<T, Error>;
