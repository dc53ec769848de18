//! A pneumatic muscle described by identified polynomials of its
//! contraction z = (l_n − l)/l_n (Hildebrandt et al. 2005, Eq. 4 and 5):
//!
//! ```text
//! V(z) = c0 + c1 z + c2 z² + c3 z³                    inner volume (Eq. 4)
//! A(z) = A0 + A1 z + A2 z²                            virtual piston area
//! F(z) = f1 z + f2 z² + f3 z³ + f4 max(z, 0)^f5       membrane ("spring") force
//! F_m  = max(p A(z) − F(z), 0)                        pulling force (Eq. 5), p gauge
//! ```
//!
//! The paper states Eq. 5 with the absolute pressure; with the gauge
//! pressure p the atmosphere's share p_atm·A(z) is part of F(z). The power
//! term gives the steep force change at small contraction that a plain
//! polynomial would need a very high order for; it is taken as 0 below z = 0
//! so that the force stays finite and continuous for a stretched muscle.
//! The muscle only pulls. A second force law, F_m = max(p A(z), 0), is the
//! proportional model the paper argues against (its zero-force contraction
//! does not depend on the pressure).

use parameters::{Choice, Choices};

/// Which force law the muscle follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceModel {
    /// F_m = max(p A(z) − F(z), 0): Eq. 5 of Hildebrandt et al. 2005.
    AreaMinusMembrane,
    /// F_m = max(p A(z), 0): force proportional to pressure.
    Proportional,
}

impl ForceModel {
    /// The codes of the `force_model` parameter.
    pub const CHOICES: Choices = Choices {
        type_name: "ForceLaw",
        description: "The muscle's force law",
        items: &[
            Choice { value: 1, name: "area_minus_membrane", label: "F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005)" },
            Choice { value: 2, name: "proportional", label: "F = p A(z), proportional to the pressure" },
        ],
    };

    /// From the interface's Integer `force_model`: 1 or 2.
    pub fn from_parameter(m: i32) -> Option<ForceModel> {
        match m {
            1 => Some(ForceModel::AreaMinusMembrane),
            2 => Some(ForceModel::Proportional),
            _ => None,
        }
    }

    /// The code of [`ForceModel::from_parameter`].
    pub fn code(self) -> f64 {
        match self {
            ForceModel::AreaMinusMembrane => 1.0,
            ForceModel::Proportional => 2.0,
        }
    }
}

/// The muscle's polynomials (SI: m³, m², N) and its force law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolynomialMuscle {
    /// A0, A1, A2 of the area.
    pub a: [f64; 3],
    /// c0 … c3 of the volume.
    pub c: [f64; 4],
    /// f1 … f5 of the membrane force (f5 is the exponent).
    pub f: [f64; 5],
    pub model: ForceModel,
}

impl PolynomialMuscle {
    /// Virtual piston area A(z), m².
    pub fn area(&self, z: f64) -> f64 {
        self.a[0] + z * (self.a[1] + z * self.a[2])
    }

    /// dA/dz, m².
    pub fn area_slope(&self, z: f64) -> f64 {
        self.a[1] + 2.0 * z * self.a[2]
    }

    /// Inner volume V(z), m³.
    pub fn volume(&self, z: f64) -> f64 {
        self.c[0] + z * (self.c[1] + z * (self.c[2] + z * self.c[3]))
    }

    /// dV/dz, m³.
    pub fn volume_slope(&self, z: f64) -> f64 {
        self.c[1] + z * (2.0 * self.c[2] + 3.0 * z * self.c[3])
    }

    /// The power term f4·max(z, 0)^f5, skipped when f4 = 0 (the default),
    /// since powf is the dearest operation of the force.
    fn power_term(&self, z: f64) -> f64 {
        if self.f[3] == 0.0 || z <= 0.0 { 0.0 } else { self.f[3] * z.powf(self.f[4]) }
    }

    /// Membrane force F(z), N.
    pub fn membrane(&self, z: f64) -> f64 {
        z * (self.f[0] + z * (self.f[1] + z * self.f[2])) + self.power_term(z)
    }

    /// dF/dz, N; at z ≤ 0 the power term contributes nothing (it is 0 there).
    pub fn membrane_slope(&self, z: f64) -> f64 {
        let power = if self.f[3] == 0.0 || z <= 0.0 { 0.0 } else { self.f[3] * self.f[4] * z.powf(self.f[4] - 1.0) };
        self.f[0] + z * (2.0 * self.f[1] + 3.0 * z * self.f[2]) + power
    }

    /// ∫₀^z F(ζ) dζ, N (the membrane's strain energy per unit rated length;
    /// for z < 0 the power term adds nothing).
    pub fn membrane_integral(&self, z: f64) -> f64 {
        let f = &self.f;
        let power = if f[3] == 0.0 || z <= 0.0 { 0.0 } else { f[3] * z.powf(f[4] + 1.0) / (f[4] + 1.0) };
        z * z * (f[0] / 2.0 + z * (f[1] / 3.0 + z * f[2] / 4.0)) + power
    }

    /// The force the force law gives before the pull-only limit, N: p A − F
    /// or p A. Affine in p, which the pressure allocation relies on.
    pub fn tension(&self, z: f64, p_gauge: f64) -> f64 {
        match self.model {
            ForceModel::AreaMinusMembrane => p_gauge * self.area(z) - self.membrane(z),
            ForceModel::Proportional => p_gauge * self.area(z),
        }
    }

    /// The part of the tension that does not depend on the pressure, N:
    /// tension = p A(z) − offset(z).
    pub fn offset(&self, z: f64) -> f64 {
        match self.model {
            ForceModel::AreaMinusMembrane => self.membrane(z),
            ForceModel::Proportional => 0.0,
        }
    }

    /// d(offset)/dz, N.
    pub fn offset_slope(&self, z: f64) -> f64 {
        match self.model {
            ForceModel::AreaMinusMembrane => self.membrane_slope(z),
            ForceModel::Proportional => 0.0,
        }
    }

    /// The pulling force at contraction z and gauge pressure p, N (≥ 0).
    pub fn force(&self, z: f64, p_gauge: f64) -> f64 {
        self.tension(z, p_gauge).max(0.0)
    }

    /// The gauge pressure below which the muscle is slack at z (its force
    /// law gives no pull), Pa: offset(z)/A(z), for A(z) > 0.
    pub fn slack_pressure(&self, z: f64) -> f64 {
        self.offset(z) / self.area(z)
    }

    /// The smallest value of A(z) on [lo, hi] (exact: the ends and the vertex).
    pub fn min_area(&self, lo: f64, hi: f64) -> (f64, f64) {
        let mut candidates = [lo, hi, lo];
        if self.a[2] != 0.0 {
            candidates[2] = (-self.a[1] / (2.0 * self.a[2])).clamp(lo, hi);
        }
        lowest(&candidates, |z| self.area(z))
    }

    /// The smallest value of V(z) on [lo, hi] (exact: the ends and the
    /// zeros of dV/dz), as (z, V(z)).
    pub fn min_volume(&self, lo: f64, hi: f64) -> (f64, f64) {
        // dV/dz = c1 + 2 c2 z + 3 c3 z².
        let (qa, qb, qc) = (3.0 * self.c[3], 2.0 * self.c[2], self.c[1]);
        let mut candidates = [lo, hi, lo, lo];
        if qa != 0.0 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                candidates[2] = ((-qb + disc.sqrt()) / (2.0 * qa)).clamp(lo, hi);
                candidates[3] = ((-qb - disc.sqrt()) / (2.0 * qa)).clamp(lo, hi);
            }
        } else if qb != 0.0 {
            candidates[2] = (-qc / qb).clamp(lo, hi);
        }
        lowest(&candidates, |z| self.volume(z))
    }

    /// The contraction at which the muscle, held at gauge pressure p, pulls
    /// with no force: the first zero of the tension on (0, z_max], found by
    /// a scan of 1000 intervals and 60 bisections. `None` if the tension
    /// does not change sign there (with the proportional law it never does).
    pub fn free_contraction(&self, p_gauge: f64, z_max: f64) -> Option<f64> {
        const SCAN: usize = 1000;
        let g = |z: f64| self.tension(z, p_gauge);
        let mut lo = 0.0;
        if g(lo) <= 0.0 {
            return None;
        }
        for k in 1..=SCAN {
            let hi = z_max * k as f64 / SCAN as f64;
            if g(hi) <= 0.0 {
                let (mut a, mut b) = (lo, hi);
                for _ in 0..60 {
                    let m = 0.5 * (a + b);
                    if g(m) > 0.0 { a = m } else { b = m }
                }
                return Some(0.5 * (a + b));
            }
            lo = hi;
        }
        None
    }
}

/// The candidate with the smallest value, as (z, value).
fn lowest(candidates: &[f64], f: impl Fn(f64) -> f64) -> (f64, f64) {
    candidates.iter().map(|&z| (z, f(z))).fold((f64::NAN, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The values of docs/hildebrandt2005.md: a Festo-class muscle of 10 mm
    /// radius and 0.4 m rated length, membrane force 1980 N per unit z.
    fn muscle(model: ForceModel) -> PolynomialMuscle {
        PolynomialMuscle {
            a: [3.000e-3, -9.9425e-3, 4.9712e-3],
            c: [1.2566e-4, 1.2000e-3, -1.9885e-3, 6.6283e-4],
            f: [1980.0, 0.0, 0.0, 0.0, 0.5],
            model,
        }
    }

    #[test]
    fn free_contraction_grows_with_pressure_as_the_paper_requires() {
        let m = muscle(ForceModel::AreaMinusMembrane);
        let expect = [0.103, 0.157, 0.192, 0.217, 0.236, 0.250];
        for (k, want) in expect.iter().enumerate() {
            let p = (k + 1) as f64 * 1e5;
            let z = m.free_contraction(p, 0.35).unwrap();
            assert!((z - want).abs() < 5e-4, "{p} Pa: {z} vs {want}");
            assert!(m.tension(z, p).abs() < 1e-9);
        }
        // 6 bar at z = 0 pulls 1800 N, the paper's maximum force.
        assert!((m.force(0.0, 6e5) - 1800.0).abs() < 1e-9);
    }

    #[test]
    fn the_proportional_law_has_no_pressure_dependent_equilibrium() {
        let m = muscle(ForceModel::Proportional);
        assert_eq!(m.free_contraction(3e5, 0.35), None);
        assert_eq!(m.force(0.1, 3e5), 3e5 * m.area(0.1));
    }

    #[test]
    fn the_volume_grows_by_the_area_times_the_rated_length() {
        // dV/dz = l_n A(z) with l_n = 0.4 m: the two polynomials are one geometry.
        let m = muscle(ForceModel::AreaMinusMembrane);
        for k in 0..=25 {
            let z = k as f64 * 0.01;
            assert!((m.volume_slope(z) - 0.4 * m.area(z)).abs() < 1e-8, "z = {z}");
        }
    }

    #[test]
    fn slopes_and_integral_match_finite_differences() {
        let mut m = muscle(ForceModel::AreaMinusMembrane);
        m.f = [1500.0, -800.0, 2000.0, 120.0, 0.3];
        let e = 1e-6;
        for k in 1..25 {
            let z = k as f64 * 0.01;
            let fd = |g: &dyn Fn(f64) -> f64| (g(z + e) - g(z - e)) / (2.0 * e);
            assert!((fd(&|z| m.area(z)) - m.area_slope(z)).abs() < 1e-9);
            assert!((fd(&|z| m.volume(z)) - m.volume_slope(z)).abs() < 1e-9);
            assert!((fd(&|z| m.membrane(z)) - m.membrane_slope(z)).abs() < 1e-4 * m.membrane_slope(z).abs());
            assert!((fd(&|z| m.membrane_integral(z)) - m.membrane(z)).abs() < 1e-6 * m.membrane(z).abs().max(1.0));
        }
    }

    #[test]
    fn the_minima_of_area_and_volume_are_those_a_fine_grid_finds() {
        let mut m = muscle(ForceModel::AreaMinusMembrane);
        for c in [[1e-4, 2e-3, -1.5e-2, 3e-2], [1.2566e-4, 1.2e-3, -1.9885e-3, 6.6283e-4], [1e-4, -1e-3, 0.0, 0.0]] {
            m.c = c;
            m.a = [c[1], 2.0 * c[2], 3.0 * c[3]];
            for (lo, hi) in [(-0.05, 0.3), (0.0, 0.25), (0.1, 0.12)] {
                let grid = |f: &dyn Fn(f64) -> f64| (0..=100_000).map(|k| f(lo + (hi - lo) * k as f64 / 1e5)).fold(f64::INFINITY, f64::min);
                let (_, v) = m.min_volume(lo, hi);
                let (_, a) = m.min_area(lo, hi);
                assert!(v <= grid(&|z| m.volume(z)) + 1e-15 && v >= grid(&|z| m.volume(z)) - 1e-12, "{c:?} {lo} {hi}");
                assert!(a <= grid(&|z| m.area(z)) + 1e-15 && a >= grid(&|z| m.area(z)) - 1e-12, "{c:?} {lo} {hi}");
            }
        }
    }

    #[test]
    fn the_muscle_only_pulls() {
        let m = muscle(ForceModel::AreaMinusMembrane);
        assert_eq!(m.force(0.2, 0.0), 0.0);
        assert!(m.tension(0.2, 0.0) < 0.0);
        let p = m.slack_pressure(0.15);
        assert!(m.tension(0.15, p).abs() < 1e-9);
        // Stretched beyond its rated length the membrane itself pulls.
        assert!((m.force(-0.01, 0.0) - 19.8).abs() < 1e-12);
    }
}
