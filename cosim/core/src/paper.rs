//! One paper's system as the command line sees it: its subcommand
//! (`cosim meller`), its declaration, how it loads, and how a sweep
//! measures it. Each experiments crate implements [`Paper`] once; the
//! command's registry lists them, and `cosim <paper>`, `cosim sweep
//! --system <key>` and the benchmarks find every system through it.

use crate::Error;
use crate::setup::Setup;
use crate::sweep::Evaluator;
use crate::tracking::Tracking;
use std::path::Path;
use system_spec::SystemSpec;

/// A subcommand's arguments from what the command line gave it, for
/// [`Paper::run`].
pub fn arguments<A: clap::FromArgMatches>(args: &clap::ArgMatches) -> Result<A, Error> {
    A::from_arg_matches(args).map_err(|e| Error::Invalid(e.to_string()))
}

pub trait Paper: Sync {
    /// The system's key: the file stem of its declaration (`meller2018`),
    /// as `cosim sweep --system` takes it.
    fn key(&self) -> &'static str;

    /// The subcommand's name (`meller`).
    fn subcommand(&self) -> &'static str;

    /// The subcommand with its arguments and help.
    fn command(&self) -> clap::Command;

    /// Runs the subcommand with the arguments the command line gave it.
    fn run(&self, args: &clap::ArgMatches) -> Result<(), Error>;

    /// The system's declaration.
    fn declaration(&self) -> SystemSpec;

    /// The system's FMUs loaded from `dist`, the plant with the parameter
    /// set `set` (`None`: the declaration's default).
    fn setup(&self, dist: &Path, set: Option<&str>) -> Result<Setup, Error> {
        let sets: Vec<(&str, &str)> = set.map(|s| ("plant", s)).into_iter().collect();
        Setup::load(self.declaration(), dist, &sets)
    }

    /// What a sweep measures at each point: by default the declaration's
    /// tracking errors over the chosen variants and experiments (empty:
    /// all of them).
    fn evaluator<'a>(&self, setup: &'a Setup, variants: &[String], experiments: &[String]) -> Result<Box<dyn Evaluator + 'a>, Error> {
        Ok(Box::new(Tracking::new(setup, variants, experiments)?))
    }
}
