//! Meller 2018 in the command's registry (`cosim::paper::Paper`).

use crate::Error;
use crate::sweep::MellerSweep;
use clap::Args;
use cosim::Setup;
use cosim::paper::Paper;
use cosim::sweep::Evaluator;

pub struct Meller;

impl Paper for Meller {
    fn key(&self) -> &'static str {
        "meller2018"
    }

    fn subcommand(&self) -> &'static str {
        "meller"
    }

    fn command(&self) -> clap::Command {
        crate::cli::Command::augment_args(
            clap::Command::new(self.subcommand())
                .about("Meller et al. 2018: the step and frequency-response suite (default) or the tuning (`cosim meller tune`)"),
        )
    }

    fn run(&self, args: &clap::ArgMatches) -> Result<(), Error> {
        crate::cli::run(cosim::paper::arguments(args)?)
    }

    fn declaration(&self) -> system_spec::SystemSpec {
        crate::system()
    }

    /// The suite's own figures: rise, settling and overshoot of the Eq. 9
    /// step, magnitude, phase and RMS error of the 1 Hz sine; the variants
    /// are the controllers (default: all three), the experiments `step`
    /// and `sine1` (default: both).
    fn evaluator<'a>(&self, setup: &'a Setup, variants: &[String], experiments: &[String]) -> Result<Box<dyn Evaluator + 'a>, Error> {
        let controllers = if variants.is_empty() { setup.spec.variants.iter().map(|v| v.key.clone()).collect() } else { variants.to_vec() };
        let experiments = if experiments.is_empty() { vec!["step".to_owned(), "sine1".to_owned()] } else { experiments.to_vec() };
        Ok(Box::new(MellerSweep::new(setup, controllers, Vec::new())?.experiments(&experiments)?))
    }
}
