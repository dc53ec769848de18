//! Units as a model declares them for the UnitDefinitions element: each
//! model lists the units its variables use (`ModelInfo::units` of
//! fmi2-slave); the layer only checks and writes them. Display value =
//! factor · SI value + offset.
//!
//! [`si`] is a catalogue of SI units with the display units engineers read
//! (deg, bar, ml, L/min). A model takes what it needs from it and declares
//! the rest itself (its gains, its valve coefficients).

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// Exponents of the SI base units, in the order of the FMI 2.0 BaseUnit
/// element: kg, m, s, A, K, mol, cd, rad.
pub type Exponents = [i32; 8];

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// `None` where the unit has no integer-exponent SI form (FMI 2.0 allows
    /// a Unit without BaseUnit).
    pub base: Option<Exponents>,
    pub display: &'static [DisplayUnit],
}

impl Unit {
    pub const fn new(name: &'static str, base: Exponents, display: &'static [DisplayUnit]) -> Unit {
        Unit { name, base: Some(base), display }
    }
}

/// A display unit with a factor and no offset.
pub const fn display(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset: 0.0 }
}

/// A display unit with a factor and an offset (display = factor · SI +
/// offset): degC = K − 273.15.
pub const fn display_with_offset(name: &'static str, factor: f64, offset: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset }
}

/// Finds `name` in a model's unit list.
pub fn find<'a>(units: &'a [Unit], name: &str) -> Option<&'a Unit> {
    units.iter().find(|u| u.name == name)
}

/// Whether `unit` is in `units` and `display` (if any) is one of its display units.
pub fn is_known(units: &[Unit], unit: &str, display: Option<&str>) -> bool {
    match find(units, unit) {
        None => false,
        Some(u) => display.is_none_or(|d| u.display.iter().any(|x| x.name == d)),
    }
}

/// SI units with common display units.
pub mod si {
    use super::{Unit, display, display_with_offset};
    use std::f64::consts::PI;

    pub const DEG_PER_RAD: f64 = 180.0 / PI;

    //                                           kg  m   s  A  K mol cd rad
    pub const ONE: Unit = Unit::new("1", [0, 0, 0, 0, 0, 0, 0, 0], &[display("%", 100.0)]);
    pub const RAD: Unit = Unit::new("rad", [0, 0, 0, 0, 0, 0, 0, 1], &[display("deg", DEG_PER_RAD)]);
    pub const RAD_PER_S: Unit = Unit::new("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[display("deg/s", DEG_PER_RAD)]);
    pub const RAD_PER_S2: Unit = Unit::new("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], &[display("deg/s2", DEG_PER_RAD)]);
    pub const HZ: Unit = Unit::new("Hz", [0, 0, -1, 0, 0, 0, 0, 0], &[]);
    pub const S: Unit = Unit::new("s", [0, 0, 1, 0, 0, 0, 0, 0], &[display("ms", 1e3)]);
    pub const M: Unit = Unit::new("m", [0, 1, 0, 0, 0, 0, 0, 0], &[display("mm", 1e3)]);
    pub const M_PER_S: Unit = Unit::new("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[display("mm/s", 1e3)]);
    pub const M2: Unit = Unit::new("m2", [0, 2, 0, 0, 0, 0, 0, 0], &[display("cm2", 1e4)]);
    pub const M3: Unit = Unit::new("m3", [0, 3, 0, 0, 0, 0, 0, 0], &[display("ml", 1e6)]);
    pub const M_PER_S2: Unit = Unit::new("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[]);
    pub const KG: Unit = Unit::new("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]);
    pub const KG_M2: Unit = Unit::new("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]);
    pub const KG_PER_S: Unit = Unit::new("kg/s", [1, 0, -1, 0, 0, 0, 0, 0], &[display("g/s", 1e3)]);
    pub const KG_PER_M3: Unit = Unit::new("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0], &[]);
    pub const K: Unit = Unit::new("K", [0, 0, 0, 0, 1, 0, 0, 0], &[display_with_offset("degC", 1.0, -273.15)]);
    pub const J_PER_KG_K: Unit = Unit::new("J/(kg.K)", [0, 2, -2, 0, -1, 0, 0, 0], &[]);
    pub const N: Unit = Unit::new("N", [1, 1, -2, 0, 0, 0, 0, 0], &[]);
    pub const N_M: Unit = Unit::new("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]);
    pub const PA: Unit = Unit::new("Pa", [1, -1, -2, 0, 0, 0, 0, 0], &[display("bar", 1e-5)]);
    pub const PA_PER_S: Unit = Unit::new("Pa/s", [1, -1, -3, 0, 0, 0, 0, 0], &[display("bar/s", 1e-5)]);
    pub const M3_PER_S: Unit = Unit::new("m3/s", [0, 3, -1, 0, 0, 0, 0, 0], &[display("L/min", 6e4)]);
    pub const V: Unit = Unit::new("V", [1, 2, -3, -1, 0, 0, 0, 0], &[]);
    pub const N_M_S_PER_RAD: Unit = Unit::new("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], &[]);
    pub const N_M_PER_RAD: Unit = Unit::new("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1], &[]);
    pub const N_PER_M: Unit = Unit::new("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[]);
    pub const N_S_PER_M: Unit = Unit::new("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]);
    /// Flow conductance (ISO 6358 sonic conductance, laminar leakage).
    pub const M3_PER_S_PA: Unit = Unit::new("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0, 0, 0], &[display("L/(min.bar)", 6e4 * 1e5)]);
    /// 1/s, for gains per second.
    pub const PER_S: Unit = Unit::new("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]);

    /// The whole catalogue, for parsing quantities.
    pub const ALL: &[Unit] = &[
        ONE,
        RAD,
        RAD_PER_S,
        RAD_PER_S2,
        HZ,
        S,
        M,
        M_PER_S,
        M2,
        M3,
        M_PER_S2,
        KG,
        KG_M2,
        KG_PER_S,
        KG_PER_M3,
        K,
        J_PER_KG_K,
        N,
        N_M,
        PA,
        PA_PER_S,
        M3_PER_S,
        V,
        N_M_S_PER_RAD,
        N_M_PER_RAD,
        N_PER_M,
        N_S_PER_M,
        M3_PER_S_PA,
        PER_S,
    ];
}

/// The SI value of `display` in a display unit of `factor` and `offset`
/// (display = factor · SI + offset). A unit whose inverse factor is a whole
/// number (bar: 1e5 Pa) is converted by multiplying with it, so that
/// `7.6 bar` is exactly 760000 Pa and not 759999.9999999999.
pub fn display_to_si(display: f64, factor: f64, offset: f64) -> f64 {
    let inverse = 1.0 / factor;
    let whole = inverse.round();
    if whole != 0.0 && (inverse - whole).abs() <= 1e-9 * whole.abs() { (display - offset) * whole } else { (display - offset) / factor }
}

/// Splits `-15 deg`, `7.6bar` or `0.04` into the number and the unit
/// after it ("" for none), without checking the unit.
pub fn split_quantity(text: &str) -> Result<(f64, &str), String> {
    let s = text.trim();
    let split = s
        .char_indices()
        .find(|&(i, c)| {
            let exponent = (c == 'e' || c == 'E') && s[i + 1..].starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+');
            !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || exponent)
        })
        .map_or(s.len(), |(i, _)| i);
    let (number, unit) = (s[..split].trim(), s[split..].trim());
    let value: f64 = number.parse().map_err(|_| format!("`{s}` is not a number with an optional unit"))?;
    Ok((value, unit))
}

/// Parses a quantity such as `-15 deg`, `7.6 bar`, `40 ms` or `0.04` (SI)
/// into its SI value, with the units of `units` (a model's list, or
/// [`si::ALL`]). The unit may follow the number with or without a space.
pub fn parse_quantity(text: &str, units: &[Unit]) -> Result<f64, String> {
    let s = text.trim();
    let (value, unit) = split_quantity(s)?;
    if unit.is_empty() || units.iter().any(|u| u.name == unit) {
        return Ok(value);
    }
    for u in units {
        if let Some(d) = u.display.iter().find(|d| d.name == unit) {
            return Ok(display_to_si(value, d.factor, d.offset));
        }
    }
    let mut known: Vec<&str> = units.iter().flat_map(|u| std::iter::once(u.name).chain(u.display.iter().map(|d| d.name))).collect();
    known.dedup();
    Err(format!("`{s}`: unknown unit `{unit}` (known: {})", known.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::si::*;
    use super::*;

    #[test]
    fn display_factors() {
        assert!((RAD.display[0].factor * std::f64::consts::PI - 180.0).abs() < 1e-12);
        assert!((PA.display[0].factor * 2.13e5 - 2.13).abs() < 1e-12);
        assert!((M3_PER_S.display[0].factor * 4.354e-5 - 2.6124).abs() < 1e-4);
        assert!(is_known(&[RAD, PA], "Pa", Some("bar")));
        assert!(!is_known(&[RAD, PA], "Pa", Some("psi")));
        assert!(!is_known(&[RAD], "Pa", None));
    }

    #[test]
    fn quantities_parse_in_si() {
        let deg = std::f64::consts::PI / 180.0;
        assert_eq!(parse_quantity("-15 deg", ALL).unwrap(), -15.0 * deg);
        assert_eq!(parse_quantity("7.6bar", ALL).unwrap(), 7.6e5);
        assert_eq!(parse_quantity("40 ms", ALL).unwrap(), 0.04);
        assert_eq!(parse_quantity("1e-3", ALL).unwrap(), 1e-3);
        assert_eq!(parse_quantity("2.5e-4 s", ALL).unwrap(), 2.5e-4);
        let e = parse_quantity("3 furlong", ALL).unwrap_err();
        assert!(e.contains("unknown unit `furlong`") && e.contains("deg"), "{e}");
        assert!(parse_quantity("abc", ALL).is_err());
        assert_eq!(parse_quantity("20 degC", ALL).unwrap(), 293.15);
        assert_eq!(parse_quantity("-273.15degC", ALL).unwrap(), 0.0);
    }
}
