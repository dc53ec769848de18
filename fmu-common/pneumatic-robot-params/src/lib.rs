//! The model parameters of the Hildebrandt et al. (2005) robot that several
//! FMUs declare: the links ([`LINKS`]) and the muscle drives ([`DRIVE`]).
//! Declared once here, so that plant, controller and path generator carry
//! the same names, units, defaults (the set H-SPEC of
//! docs/hildebrandt2005.md), ranges and sources. Each FMU places them at
//! its own value references with [`place`].
//!
//! The ranges are physical, and narrow enough that no accepted value can
//! make a model divide by zero (masses, inertias, lengths, areas and
//! volumes are positive; the exponent f5 positive; b < 1); relations
//! between parameters are each model's validation.
#![forbid(unsafe_code)]

use fmi2_slave::{Unit, Variable, Vr, si};
use pneumatic_robot::RobotParameters;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const H: RobotParameters = RobotParameters::H_SPEC;

/// One parameter's declaration without its value reference.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub name: &'static str,
    pub start: f64,
    /// `None` for Integer parameters and dimensionless ones without unit.
    pub unit: Option<&'static str>,
    pub display: Option<&'static str>,
    pub min: f64,
    pub max: f64,
    pub nominal: Option<f64>,
    pub integer: bool,
    pub description: &'static str,
    pub source: &'static str,
}

impl Spec {
    /// The fixed parameter at value reference `vr`.
    pub const fn variable(&self, vr: Vr) -> Variable {
        let mut v = if self.integer { Variable::integer(vr, self.name) } else { Variable::real(vr, self.name) };
        v = v.parameter(self.start).range(self.min, self.max).describe(self.description).source(self.source);
        if let Some(u) = self.unit {
            v = v.unit(u);
        }
        if let Some(d) = self.display {
            v = v.display(d);
        }
        if let Some(n) = self.nominal {
            v = v.nominal(n);
        }
        v
    }
}

const fn real(
    name: &'static str,
    start: f64,
    unit: &'static str,
    display: Option<&'static str>,
    (min, max): (f64, f64),
    description: &'static str,
    source: &'static str,
) -> Spec {
    Spec { name, start, unit: Some(unit), display, min, max, nominal: None, integer: false, description, source }
}

const fn nominal(mut s: Spec, n: f64) -> Spec {
    s.nominal = Some(n);
    s
}

/// Writes the variables of `specs` into `vars` from index `at` on (value
/// reference = index), for building an FMU's declaration in a const.
pub const fn place<const N: usize, const K: usize>(mut vars: [Variable; N], at: usize, specs: &[Spec; K]) -> [Variable; N] {
    let mut i = 0;
    while i < K {
        vars[at + i] = specs[i].variable((at + i) as Vr);
        i += 1;
    }
    vars
}

/// A placeholder for the slots [`place`] fills.
pub const EMPTY: Variable = Variable::real(0, "");

/// The units the shared parameters use (each FMU adds its own).
pub const UNITS: [Unit; 14] =
    [si::M, si::KG, si::KG_M2, si::RAD, si::ONE, si::M2, si::M3, si::N, si::PA, si::M3_PER_S_PA, si::V, si::J_PER_KG_K, si::K, si::S];

/// The links: lengths, masses, centres of mass, inertias, payload,
/// inclination of the plane, neutral pose.
pub const LINKS: [Spec; 12] = [
    real("l1", H.links.l1, "m", Some("mm"), (0.01, 5.0), "Length of link 1 (joint 1 to joint 2)", "[ASSUMED]"),
    real("l2", H.links.l2, "m", Some("mm"), (0.01, 5.0), "Length of link 2 (joint 2 to the TCP)", "[ASSUMED]"),
    real("m1", H.links.m1, "kg", None, (0.0, 100.0), "Mass of link 1", "[ASSUMED]"),
    real("m2", H.links.m2, "kg", None, (0.0, 100.0), "Mass of link 2", "[ASSUMED]"),
    real(
        "lc1",
        H.links.lc1,
        "m",
        Some("mm"),
        (0.0, 5.0),
        "Distance of link 1's centre of mass from joint 1 (at most l1)",
        "[ASSUMED] mid-link",
    ),
    real(
        "lc2",
        H.links.lc2,
        "m",
        Some("mm"),
        (0.0, 5.0),
        "Distance of link 2's centre of mass from joint 2 (at most l2)",
        "[ASSUMED] mid-link",
    ),
    real("I1", H.links.i1, "kg.m2", None, (1e-6, 100.0), "Moment of inertia of link 1 about its centre of mass", "[DERIVED] m1 l1^2/12"),
    real("I2", H.links.i2, "kg.m2", None, (1e-6, 100.0), "Moment of inertia of link 2 about its centre of mass", "[DERIVED] m2 l2^2/12"),
    real("m_p", H.links.m_p, "kg", None, (0.0, 100.0), "Payload, a point mass at the TCP", "[ASSUMED]"),
    real(
        "incl",
        H.links.incl,
        "rad",
        Some("deg"),
        (-90.0 * DEG, 90.0 * DEG),
        "Inclination of the plane of motion: 0 = horizontal (no gravity), 90 deg = vertical (gravity g along -y)",
        "[ASSUMED] horizontal",
    ),
    real(
        "q1_neutral",
        H.links.q1_neutral,
        "rad",
        Some("deg"),
        (-180.0 * DEG, 180.0 * DEG),
        "Absolute angle of link 1 against the x axis at q1 = 0",
        "[ASSUMED] the angle plots of Hildebrandt et al. 2005 sit near 90 deg",
    ),
    real(
        "q2_neutral",
        H.links.q2_neutral,
        "rad",
        Some("deg"),
        (-180.0 * DEG, 180.0 * DEG),
        "Angle of link 2 against link 1 at q2 = 0",
        "[ASSUMED] 90 deg, away from the stretched singularity",
    ),
];

const D: pneumatic_robot::Drive = H.drive;

/// The muscle drives: pulley, muscle polynomials (Eq. 4, 5), valves (Eq. 2,
/// 3) and the air (Eq. 1).
pub const DRIVE: [Spec; 25] = [
    real(
        "r",
        D.pair.r,
        "m",
        Some("mm"),
        (1e-3, 1.0),
        "Pulley radius of both joints' muscle pairs",
        "[ASSUMED] +-15 deg = +-6.5 % contraction",
    ),
    real("l_n", D.pair.l_n, "m", Some("mm"), (0.01, 10.0), "Rated (nominal) muscle length", "[ASSUMED]"),
    real("z0", D.pair.z0, "1", Some("%"), (0.0, 0.3), "Contraction of both muscles of a pair at the neutral pose", "[ASSUMED] mid-stroke"),
    real(
        "A0",
        D.muscle.a[0],
        "m2",
        Some("cm2"),
        (1e-6, 0.1),
        "Virtual piston area A(z) = A0 + A1 z + A2 z^2: constant term",
        "[DERIVED] 6 bar A(0) = 1800 N [H05]",
    ),
    real(
        "A1",
        D.muscle.a[1],
        "m2",
        Some("cm2"),
        (-1.0, 1.0),
        "Virtual piston area: coefficient of z",
        "[DERIVED] braided cylinder, r0 = 10 mm",
    ),
    real(
        "A2",
        D.muscle.a[2],
        "m2",
        Some("cm2"),
        (-1.0, 1.0),
        "Virtual piston area: coefficient of z^2",
        "[DERIVED] braided cylinder, r0 = 10 mm",
    ),
    nominal(
        real(
            "c0",
            D.muscle.c[0],
            "m3",
            Some("ml"),
            (1e-8, 0.1),
            "Muscle volume V(z) = c0 + c1 z + c2 z^2 + c3 z^3 (Eq. 4): constant term",
            "[DERIVED] dV/dz = l_n A",
        ),
        1e-4,
    ),
    nominal(real("c1", D.muscle.c[1], "m3", Some("ml"), (-1.0, 1.0), "Muscle volume: coefficient of z", "[DERIVED] dV/dz = l_n A"), 1e-3),
    nominal(real("c2", D.muscle.c[2], "m3", Some("ml"), (-1.0, 1.0), "Muscle volume: coefficient of z^2", "[DERIVED] dV/dz = l_n A"), 1e-3),
    nominal(real("c3", D.muscle.c[3], "m3", Some("ml"), (-1.0, 1.0), "Muscle volume: coefficient of z^3", "[DERIVED] dV/dz = l_n A"), 1e-3),
    real(
        "f1",
        D.muscle.f[0],
        "N",
        None,
        (-1e6, 1e6),
        "Membrane force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5: coefficient of z",
        "[ASSUMED] no force at 25 % and 6 bar",
    ),
    real("f2", D.muscle.f[1], "N", None, (-1e6, 1e6), "Membrane force: coefficient of z^2", "[ASSUMED]"),
    real("f3", D.muscle.f[2], "N", None, (-1e6, 1e6), "Membrane force: coefficient of z^3", "[ASSUMED]"),
    real("f4", D.muscle.f[3], "N", None, (-1e6, 1e6), "Membrane force: factor of the power term f4 max(z, 0)^f5", "[ASSUMED]"),
    real("f5", D.muscle.f[4], "1", None, (0.01, 10.0), "Membrane force: exponent of the power term", "[ASSUMED]"),
    Spec {
        name: "force_model",
        start: 1.0,
        unit: None,
        display: None,
        min: 1.0,
        max: 2.0,
        nominal: None,
        integer: true,
        description: "Muscle force law: 1 = F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005), 2 = F = p A(z), proportional to the \
                      pressure (the simpler law that paper argues against); both only pull",
        source: "[H05 Eq. 5]",
    },
    real("p_s", D.p_s, "Pa", Some("bar"), (1e4, 1e6), "Supply pressure, gauge", "[ASSUMED] Festo muscles: 6 bar max"),
    real("p_atm", D.ports.p_atm, "Pa", Some("bar"), (5e4, 1.2e5), "Atmospheric pressure, absolute", "[EXT]"),
    nominal(
        real(
            "C_max",
            D.valve.c_max,
            "m3/(s.Pa)",
            Some("L/(min.bar)"),
            (1e-12, 1e-6),
            "Sonic conductance of a fully open valve edge (ISO 6358)",
            "[DERIVED] 350 L/min MPYE-5-1/8-LF, b = 0.32; [H05 Fig. 2] 1.4e-8",
        ),
        1e-8,
    ),
    real(
        "u_ov",
        D.valve.u_ov,
        "V",
        None,
        (0.0, 0.5),
        "Overlap of the valve edges around the centre (normalised spool)",
        "[ASSUMED] after [H05 Fig. 2]",
    ),
    nominal(
        real(
            "C_l",
            D.valve.c_l,
            "m3/(s.Pa)",
            Some("L/(min.bar)"),
            (0.0, 1e-7),
            "Leakage conductance of each valve edge",
            "[ASSUMED] 1 % of C_max",
        ),
        1e-10,
    ),
    real("b", D.valve.b, "1", None, (0.0, 0.99), "Critical pressure ratio of both valve edges", "[H05 Fig. 3] 0.32 at large openings"),
    real("chi", D.ports.gas.chi, "1", None, (1.0, 1.67), "Polytropic exponent of the air in the muscles", "[H05] identified 1.26"),
    real("R_air", D.ports.gas.r, "J/(kg.K)", None, (100.0, 5000.0), "Specific gas constant", "[EXT] air"),
    real("T_air", D.ports.gas.t, "K", Some("degC"), (200.0, 400.0), "Temperature of the air", "[ASSUMED] 20 degC"),
];

/// The defaults of [`LINKS`] and [`DRIVE`] as (name, value): the shared part
/// of each FMU's parameter set H-SPEC.
pub const MODEL_DEFAULTS: [(&str, f64); LINKS.len() + DRIVE.len()] = {
    let mut out = [("", 0.0); LINKS.len() + DRIVE.len()];
    let mut i = 0;
    while i < LINKS.len() {
        out[i] = (LINKS[i].name, LINKS[i].start);
        i += 1;
    }
    while i < out.len() {
        out[i] = (DRIVE[i - LINKS.len()].name, DRIVE[i - LINKS.len()].start);
        i += 1;
    }
    out
};

/// `MODEL_DEFAULTS` followed by `more`, for a parameter set in a const.
pub const fn with<const K: usize, const N: usize>(more: [(&'static str, f64); K]) -> [(&'static str, f64); N] {
    assert!(N == MODEL_DEFAULTS.len() + K, "N must be the length of both lists");
    let mut out = [("", 0.0); N];
    let mut i = 0;
    while i < MODEL_DEFAULTS.len() {
        out[i] = MODEL_DEFAULTS[i];
        i += 1;
    }
    while i < N {
        out[i] = more[i - MODEL_DEFAULTS.len()];
        i += 1;
    }
    out
}

/// Index of a shared parameter in [`LINKS`] or [`DRIVE`], by name (for
/// FMUs that declare only some of them).
pub const fn find(specs: &[Spec], name: &str) -> Spec {
    let mut i = 0;
    while i < specs.len() {
        if eq(specs[i].name, name) {
            return specs[i];
        }
        i += 1;
    }
    panic!("no shared parameter of that name")
}

const fn eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_lies_in_its_range_and_the_names_are_unique() {
        let all: Vec<Spec> = LINKS.iter().chain(DRIVE.iter()).copied().collect();
        for (i, s) in all.iter().enumerate() {
            assert!(s.min <= s.start && s.start <= s.max, "{}", s.name);
            assert!(all[..i].iter().all(|t| t.name != s.name), "{} twice", s.name);
        }
        assert_eq!(find(&DRIVE, "C_l").start, 1.36e-10);
    }

    #[test]
    fn the_declared_defaults_read_back_as_the_set_h_spec() {
        let get = |name: &str| LINKS.iter().chain(DRIVE.iter()).find(|s| s.name == name).map(|s| s.start).ok_or(format!("no {name}"));
        let links = two_link_links(&get);
        assert_eq!(links, H.links);
        assert_eq!(pneumatic_robot::Drive::from_lookup(&get).unwrap(), H.drive);
    }

    fn two_link_links(get: &impl Fn(&str) -> Result<f64, String>) -> pneumatic_robot::two_link::Links {
        pneumatic_robot::two_link::Links::from_lookup(get).unwrap()
    }
}
