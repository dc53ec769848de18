//! Hildebrandt et al. 2005 in the command's registry
//! (`cosim::paper::Paper`); a sweep measures the declaration's tracking
//! error (the true tool centre point against the path's).

use crate::Error;
use clap::Args;
use cosim::paper::Paper;

pub struct Hildebrandt;

impl Paper for Hildebrandt {
    fn key(&self) -> &'static str {
        "hildebrandt2005"
    }

    fn subcommand(&self) -> &'static str {
        "hildebrandt"
    }

    fn command(&self) -> clap::Command {
        crate::cli::Command::augment_args(clap::Command::new(self.subcommand()).about(
            "Hildebrandt et al. 2005: the torque loop's bandwidth, joint and TCP tracking, the stiffness of the mean-pressure \
             choices, the modelling point of a force proportional to the pressure, and the report",
        ))
    }

    fn run(&self, args: &clap::ArgMatches) -> Result<(), Error> {
        crate::cli::run(cosim::paper::arguments(args)?)
    }

    fn declaration(&self) -> system_spec::SystemSpec {
        crate::system()
    }
}
