//! SI units with their display units, for the UnitDefinitions element.
//! Only the units a model's variables use are written to its
//! modelDescription.xml. Display value = factor * SI value + offset.

use std::f64::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// Exponents of the SI base units, in the order of the FMI 2.0 BaseUnit
/// element: kg, m, s, A, K, mol, cd, rad.
pub type Exponents = [i32; 8];

#[derive(Clone, Copy, Debug)]
pub struct Unit {
    pub name: &'static str,
    /// `None` where the unit has no integer-exponent SI form (FMI 2.0 allows
    /// a Unit without BaseUnit).
    pub base: Option<Exponents>,
    pub display: &'static [DisplayUnit],
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset: 0.0 }
}

const DEG_PER_RAD: f64 = 180.0 / PI;
const RAD_PER_DEG: f64 = PI / 180.0;

//                                     kg  m   s   A  K mol cd rad
pub const UNITS: &[Unit] = &[
    Unit { name: "1", base: Some([0, 0, 0, 0, 0, 0, 0, 0]), display: &[du("%", 100.0)] },
    Unit { name: "rad", base: Some([0, 0, 0, 0, 0, 0, 0, 1]), display: &[du("deg", DEG_PER_RAD)] },
    Unit { name: "rad/s", base: Some([0, 0, -1, 0, 0, 0, 0, 1]), display: &[du("deg/s", DEG_PER_RAD)] },
    Unit { name: "Hz", base: Some([0, 0, -1, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "s", base: Some([0, 0, 1, 0, 0, 0, 0, 0]), display: &[du("ms", 1e3)] },
    Unit { name: "m", base: Some([0, 1, 0, 0, 0, 0, 0, 0]), display: &[du("mm", 1e3)] },
    Unit { name: "m2", base: Some([0, 2, 0, 0, 0, 0, 0, 0]), display: &[du("cm2", 1e4)] },
    Unit { name: "m3", base: Some([0, 3, 0, 0, 0, 0, 0, 0]), display: &[du("ml", 1e6)] },
    Unit { name: "m/s2", base: Some([0, 1, -2, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "kg", base: Some([1, 0, 0, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "N", base: Some([1, 1, -2, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "N.m", base: Some([1, 2, -2, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "Pa", base: Some([1, -1, -2, 0, 0, 0, 0, 0]), display: &[du("bar", 1e-5)] },
    Unit { name: "m3/s", base: Some([0, 3, -1, 0, 0, 0, 0, 0]), display: &[du("L/min", 6e4)] },
    Unit { name: "V", base: Some([1, 2, -3, -1, 0, 0, 0, 0]), display: &[] },
    // Controller gains.
    Unit { name: "V/rad", base: Some([1, 2, -3, -1, 0, 0, 0, -1]), display: &[du("V/deg", RAD_PER_DEG)] },
    Unit {
        name: "V/(rad.s)",
        base: Some([1, 2, -4, -1, 0, 0, 0, -1]),
        display: &[du("V/(deg.s)", RAD_PER_DEG)],
    },
    Unit { name: "Pa/rad", base: Some([1, -1, -2, 0, 0, 0, 0, -1]), display: &[du("bar/deg", 1e-5 * RAD_PER_DEG)] },
    Unit {
        name: "Pa/(rad.s)",
        base: Some([1, -1, -3, 0, 0, 0, 0, -1]),
        display: &[du("bar/(deg.s)", 1e-5 * RAD_PER_DEG)],
    },
    Unit { name: "V/Pa", base: Some([0, 3, -1, -1, 0, 0, 0, 0]), display: &[du("V/bar", 1e5)] },
    // Valve flow coefficient: Q = c_v * x_v * sqrt(dp); Pa^0.5 has no integer
    // exponent form. Display unit as the paper states it, L/min/(V.sqrt(bar)).
    Unit { name: "m3/(s.V.Pa0.5)", base: None, display: &[du("L/(min.V.bar0.5)", 6e4 * 316.227_766_016_837_9)] },
    Unit { name: "N.m.s/rad", base: Some([1, 2, -1, 0, 0, 0, 0, -1]), display: &[] },
    Unit { name: "N.m/rad", base: Some([1, 2, -2, 0, 0, 0, 0, -1]), display: &[] },
    Unit { name: "N/m", base: Some([1, 0, -2, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "N.s/m", base: Some([1, 0, -1, 0, 0, 0, 0, 0]), display: &[] },
    Unit { name: "m3/(s.Pa)", base: Some([-1, 4, 1, 0, 0, 0, 0, 0]), display: &[du("L/(min.bar)", 6e4 * 1e5)] },
];

pub fn find(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// Whether `unit` is defined and `display` (if any) is one of its display units.
pub fn is_known(unit: &str, display: Option<&str>) -> bool {
    match find(unit) {
        None => false,
        Some(u) => display.is_none_or(|d| u.display.iter().any(|x| x.name == d)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_unique() {
        for (i, u) in UNITS.iter().enumerate() {
            assert!(UNITS[..i].iter().all(|w| w.name != u.name), "{}", u.name);
        }
    }

    #[test]
    fn display_factors() {
        let deg = find("rad").unwrap().display[0].factor;
        assert!((deg * PI - 180.0).abs() < 1e-12);
        assert!((find("Pa").unwrap().display[0].factor * 2.13e5 - 2.13).abs() < 1e-12);
        assert!((find("m3/s").unwrap().display[0].factor * 4.354e-5 - 2.6124).abs() < 1e-4);
        // 7.062e-8 m3/(s V sqrt(Pa)) is 1.34 L/min/(V sqrt(bar)) [spec 1.5].
        assert!((find("m3/(s.V.Pa0.5)").unwrap().display[0].factor * 7.062e-8 - 1.34).abs() < 1e-3);
        // 2.984 V/rad = 0.0521 V/deg [spec 2.2].
        assert!((find("V/rad").unwrap().display[0].factor * 2.984 - 0.0521).abs() < 1e-4);
    }
}
