//! What the master answers a user who mistypes: a misspelt instance or
//! variable gets the closest name, and a value out of range given in a
//! display unit is refused in that unit. Needs dist/
//! (build-scripts/build-fmus.sh).
#![forbid(unsafe_code)]

use cosim::ssp::Ssp;
use std::path::Path;

fn closed_loop() -> cosim::System {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist/MuscleArmClosedLoop.ssp");
    assert!(path.exists(), "{} is missing: run build-scripts/build-fmus.sh first", path.display());
    Ssp::load(&path).unwrap().system().unwrap()
}

#[test]
fn a_misspelt_name_gets_the_closest_one() {
    let mut sys = closed_loop();
    let e = sys.parameter("plant.betae", 1e9, "").unwrap_err().to_string();
    assert_eq!(e, "`plant` has no variable `betae`; did you mean `beta_e`?");
    let e = sys.parameter("plnat.beta_e", 1e9, "").unwrap_err().to_string();
    assert_eq!(e, "no instance named `plnat`; did you mean `plant`?");
    let e = sys.parameter("plant.nothing_like_it", 1.0, "").unwrap_err().to_string();
    assert_eq!(e, "`plant` has no variable `nothing_like_it`");
}

#[test]
fn a_range_error_speaks_the_unit_the_user_typed() {
    let mut sys = closed_loop();
    let e = sys.parameter("plant.p_s", -7.0, "bar").unwrap_err().to_string();
    assert!(e.starts_with("`p_s` = -7 bar is below its minimum "), "{e}");
    assert!(e.contains(" bar (-700000 Pa < "), "{e}");
    let e = sys.parameter("plant.theta_start", 400.0, "deg").unwrap_err().to_string();
    assert!(e.starts_with("`theta_start` = 400 deg is above its maximum "), "{e}");
    // In range, and in SI, it is taken as before.
    sys.parameter("plant.p_s", 7.6, "bar").unwrap();
    sys.parameter("plant.p_s", 7.6e5, "").unwrap();
}
