//! What can be wrong with a declaration, or asked of it. Each Display is
//! the one line the command line prints.

/// A failure of [`SystemSpec`](crate::SystemSpec) parsing, checking or look-up.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Not `instance.variable`.
    #[error("`{path}` must be instance.variable")]
    NotAPath { path: String },
    /// The file is not TOML of the declaration's form.
    #[error("{origin}: {source}")]
    Toml { origin: String, source: Box<toml::de::Error> },
    /// The declaration `origin` is inconsistent (the reason, itself an error).
    #[error("{origin}: {source}")]
    Declaration { origin: String, source: Box<Error> },
    /// No component of that name.
    #[error("no component `{component}`")]
    NoComponent { component: String },
    /// No experiment of that name; the ones there are.
    #[error("{system} has no experiment `{name}` (it has: {}){}", has.join(", "), crate::names::suggestion(name, has.iter().map(String::as_str)))]
    NoExperiment { system: String, name: String, has: Vec<String> },
    /// No variant of that key; the ones there are.
    #[error("unknown variant `{key}` of {system} (choose from: {}){}", keys.join(", "), crate::names::suggestion(key, keys.iter().map(String::as_str)))]
    NoVariant { system: String, key: String, keys: Vec<String> },
    /// A parameter set the component does not offer; the ones it offers.
    #[error("`{set}` is not a parameter set of {component} (choose from: {}){}", offered.join(", "), crate::names::suggestion(set, offered.iter().map(String::as_str)))]
    NoParameterSet { component: String, set: String, offered: Vec<String> },
    /// Any other inconsistency, as a sentence.
    #[error("{0}")]
    Invalid(String),
}

/// Results of this crate.
pub type Result<T> = std::result::Result<T, Error>;
