//! The experiments of Takosoglu 2020 on the co-simulation of its FMUs
//! (docs/takosoglu2020.md), on top of the generic master `cosim`:
//!
//! - `identification`: the paper's open-loop valve step on the plant FMU
//!   (or a bench through its proxy, or a recorded CSV), fitted by the
//!   tangent at the inflection point and by least squares, and the
//!   Ziegler–Nichols gains in the paper's and the original form
//! - `loops`: the black-box loop (the PID on the identified model) and the
//!   physical loop (the controller on the pair) for P, PI, PID and the
//!   two-regulator variant, the paper's indices, limit cycles and the
//!   detuning that removes them
//! - `characteristic`: the valve's blocked-port pressures over 0–10 V
//! - `hysteresis`: the muscles' quasi-static loop, friction off and on
//! - `campaign`: all of it, in parallel, for the report
//! - `paper`: the published numbers; `report`, `html` and `plots` set ours
//!   beside them; `cli`: the `cosim takosoglu` command
//!
//! The systems are declared once, in `systems/takosoglu2020.toml` (the
//! physical loop) and `systems/takosoglu2020-blackbox.toml`.
#![forbid(unsafe_code)]

pub mod campaign;
pub mod characteristic;
pub mod cli;
pub mod entry;
pub mod html;
pub mod hysteresis;
pub mod identification;
pub mod loops;
pub mod paper;
pub mod plots;
pub mod report;

/// The experiments fail with the master's error: every reason they give is one
/// it already has (a declaration, a file, an FMI call, an invalid argument).
pub use cosim::Error;

use system_spec::SystemSpec;

/// The physical loop's declaration, compiled in.
pub const DECLARATION: &str = include_str!("../../../../systems/takosoglu2020.toml");
/// The black-box loop's declaration.
pub const BLACKBOX: &str = include_str!("../../../../systems/takosoglu2020-blackbox.toml");

pub fn system() -> SystemSpec {
    SystemSpec::parse(DECLARATION, "systems/takosoglu2020.toml").expect("the declaration is checked by the tests")
}

pub fn blackbox_system() -> SystemSpec {
    SystemSpec::parse(BLACKBOX, "systems/takosoglu2020-blackbox.toml").expect("the declaration is checked by the tests")
}

/// The physical loop's FMUs from `dist` with the plant's set (P-CAL or P-NOM).
pub fn setup(dist: &std::path::Path, set: &str) -> Result<cosim::Setup, Error> {
    cosim::Setup::load(system(), dist, &[("plant", set)])
}

/// The black-box loop's FMUs from `dist`.
pub fn blackbox_setup(dist: &std::path::Path) -> Result<cosim::Setup, Error> {
    cosim::Setup::load(blackbox_system(), dist, &[])
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_declarations_read() {
        let s = super::system();
        assert_eq!(s.name, "PneumaticMusclePair");
        assert_eq!(s.variants.iter().map(|v| v.key.as_str()).collect::<Vec<_>>(), ["p", "pi", "pid", "regulators"]);
        assert_eq!(super::blackbox_system().name, "FopdtPidLoop");
    }
}
