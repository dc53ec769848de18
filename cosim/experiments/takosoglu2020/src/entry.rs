//! Takosoglu 2020 in the command's registry (`cosim::paper::Paper`); a
//! sweep measures the declaration's tracking error (the arm's true angle).

use crate::Error;
use clap::Args;
use cosim::paper::Paper;

pub struct Takosoglu;

impl Paper for Takosoglu {
    fn key(&self) -> &'static str {
        "takosoglu2020"
    }

    fn subcommand(&self) -> &'static str {
        "takosoglu"
    }

    fn command(&self) -> clap::Command {
        crate::cli::Command::augment_args(clap::Command::new(self.subcommand()).about(
            "Takosoglu 2020: identification, Ziegler-Nichols tuning, the black-box and the physical loops, the report (default), \
             or the identification alone (`cosim takosoglu identify`)",
        ))
    }

    fn run(&self, args: &clap::ArgMatches) -> Result<(), Error> {
        crate::cli::run(cosim::paper::arguments(args)?)
    }

    fn declaration(&self) -> system_spec::SystemSpec {
        crate::system()
    }
}
