//! The experiments of Meller et al. 2018 on the co-simulation of its two
//! FMUs (docs/meller2018.md), on top of the generic master `cosim`:
//!
//! - `suite`: the Eq. 9 step and the sines of 1/8 … 1 Hz for the three
//!   controllers (the variants of the system declaration)
//! - `tuning`: ultimate gain and period, Tyreus–Luyben gains, by
//!   linearisation and by the paper's P-only experiment
//! - `paper`: the published numbers; `report` (text and CSV), `html`
//!   (report.html) and `plots` set ours beside them
//! - `identify`: α0 and c_v as in the paper's section 4, on the plant FMU
//!   or from measurements; `idreport` writes what it finds
//! - `sweep`: the system as a sweep's evaluator (step and 1 Hz metrics
//!   per controller); `robustness`: the Monte Carlo campaign and its report;
//!   `tail`: the failures, worst plants and magnitude split it reports
//! - `hysteresis`: the muscles' quasi-static loop, friction off and on
//! - `cli`: the `cosim meller` command
//!
//! The system itself (FMUs, connections, parameter sets, signals,
//! experiments, variants) is declared once, in `systems/meller2018.toml`.
#![forbid(unsafe_code)]

pub mod cli;
pub mod entry;
pub mod html;
pub mod hysteresis;
pub mod identify;
pub mod idreport;
pub mod paper;
pub mod plots;
pub mod report;
pub mod robustness;
pub mod suite;
pub mod sweep;
pub mod tail;
pub mod tuning;

/// The experiments fail with the master's error: every reason they give is one
/// it already has (a declaration, a file, an FMI call, an invalid argument).
pub use cosim::Error;

use system_spec::SystemSpec;

/// The declaration, compiled in.
pub const DECLARATION: &str = include_str!("../../../../systems/meller2018.toml");

pub fn system() -> SystemSpec {
    SystemSpec::parse(DECLARATION, "systems/meller2018.toml").expect("the declaration is checked by the tests")
}

/// Loads the system's FMUs from `dist` with the plant's parameter set `set`
/// (M-CAL or M-STIFF).
pub fn setup(dist: &std::path::Path, set: &str) -> Result<cosim::Setup, Error> {
    cosim::Setup::load(system(), dist, &[("plant", set)])
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_declaration_reads() {
        let s = super::system();
        assert_eq!(s.name, "MuscleArmClosedLoop");
        assert_eq!(s.variants.iter().map(|v| v.key.as_str()).collect::<Vec<_>>(), ["pi", "piff", "pipff"]);
    }
}
