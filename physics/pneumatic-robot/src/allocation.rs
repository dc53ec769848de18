//! A joint torque turned into the two pressure references of its pair,
//! with the pair's mean pressure as the second degree of freedom.
//!
//! The force law is affine in the pressure, tension = p A(z) − F₀(z), so a
//! torque τ at joint angle q fixes a line in the (p_a, p_b) plane:
//!
//! ```text
//! p_a A(z_a) − p_b A(z_b) = τ/r + F₀(z_a) − F₀(z_b)
//! p_a + p_b = 2 p_m
//! ⇒ p_a = α + β p_m,  p_b = 2 p_m − p_a
//!   α = (τ/r + F₀(z_a) − F₀(z_b)) / (A(z_a) + A(z_b)),  β = 2 A(z_b) / (A(z_a) + A(z_b))
//! ```
//!
//! The joint's stiffness grows with p_m (`Pair::stiffness`), so the
//! stiffest allocation is the largest p_m that keeps both pressures in
//! their bounds. Since both are affine and increasing in p_m (0 < β < 2),
//! that is a closed form: p_m = min((hi − α)/β, (hi + α)/(2 − β)). Each
//! muscle's lower bound is the larger of p_min and the pressure below
//! which it goes slack (F₀/A), so that the affine law holds for every
//! allocation. A torque beyond what the bounds allow is first limited to
//! the nearest one they allow.

use crate::drive::Drive;

/// Bounds of the pressure references, gauge (Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PressureRange {
    pub p_min: f64,
    pub p_max: f64,
}

/// How the mean pressure of a pair is chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MeanPressure {
    /// The largest the bounds allow: maximum joint stiffness.
    Stiffest,
    /// This value (gauge, Pa), as far as the bounds allow.
    Fixed(f64),
}

/// The pressure references of one pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Gauge pressure references of muscle a and b, Pa.
    pub p_a: f64,
    pub p_b: f64,
    /// Their mean, Pa.
    pub p_mean: f64,
    /// The torque they give, N m: the demand, limited to what the bounds allow.
    pub torque: f64,
    /// Whether the demand had to be limited.
    pub saturated: bool,
}

/// The affine pair law at one joint angle.
struct Line {
    area_a: f64,
    area_b: f64,
    offset_a: f64,
    offset_b: f64,
    lo_a: f64,
    lo_b: f64,
    hi: f64,
}

impl Line {
    fn alpha_beta(&self, r: f64, tau: f64) -> (f64, f64) {
        let sum = self.area_a + self.area_b;
        ((tau / r + self.offset_a - self.offset_b) / sum, 2.0 * self.area_b / sum)
    }
}

impl Drive {
    fn line(&self, q: f64, range: &PressureRange) -> Line {
        let m = &self.muscle;
        let (za, zb) = self.pair.contractions(q);
        let hi = range.p_max;
        let lo = |z: f64| range.p_min.max(m.slack_pressure(z)).min(hi);
        Line { area_a: m.area(za), area_b: m.area(zb), offset_a: m.offset(za), offset_b: m.offset(zb), lo_a: lo(za), lo_b: lo(zb), hi }
    }

    /// The gauge pressures (p_a, p_b) that make torque τ at joint angle q
    /// with mean pressure p_m, by the affine law (no bounds).
    pub fn holding_pressures(&self, q: f64, tau: f64, p_mean: f64) -> (f64, f64) {
        let m = &self.muscle;
        let (za, zb) = self.pair.contractions(q);
        let sum = m.area(za) + m.area(zb);
        let pa = (tau / self.pair.r + m.offset(za) - m.offset(zb) + 2.0 * p_mean * m.area(zb)) / sum;
        (pa, 2.0 * p_mean - pa)
    }

    /// The torques (τ_lo, τ_hi) the pair can make at q with pressures in `range`.
    pub fn torque_range(&self, q: f64, range: &PressureRange) -> (f64, f64) {
        let l = self.line(q, range);
        let r = self.pair.r;
        let pull = |p: f64, area: f64, offset: f64| p * area - offset;
        (
            r * (pull(l.lo_a, l.area_a, l.offset_a) - pull(l.hi, l.area_b, l.offset_b)),
            r * (pull(l.hi, l.area_a, l.offset_a) - pull(l.lo_b, l.area_b, l.offset_b)),
        )
    }

    /// The pressure references for torque τ at joint angle q.
    pub fn allocate(&self, q: f64, tau: f64, range: &PressureRange, mean: MeanPressure) -> Allocation {
        let l = self.line(q, range);
        let (t_lo, t_hi) = self.torque_range(q, range);
        let torque = tau.clamp(t_lo, t_hi);
        let (alpha, beta) = l.alpha_beta(self.pair.r, torque);
        // The segment of the torque line inside the bounds, as p_m interval.
        let pm_hi = ((l.hi - alpha) / beta).min((l.hi + alpha) / (2.0 - beta));
        let pm_lo = ((l.lo_a - alpha) / beta).max((l.lo_b + alpha) / (2.0 - beta)).min(pm_hi);
        let p_mean = match mean {
            MeanPressure::Stiffest => pm_hi,
            MeanPressure::Fixed(p) => p.clamp(pm_lo, pm_hi),
        };
        // Rounding can leave a pressure a few ulp outside its bounds.
        let p_a = (alpha + beta * p_mean).clamp(l.lo_a, l.hi);
        let p_b = (2.0 * p_mean - p_a).clamp(l.lo_b, l.hi);
        Allocation { p_a, p_b, p_mean: 0.5 * (p_a + p_b), torque, saturated: torque != tau }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mckibben::polynomial::{ForceModel, PolynomialMuscle};

    fn drive(model: ForceModel) -> Drive {
        Drive { muscle: PolynomialMuscle { model, ..Drive::H_SPEC.muscle }, ..Drive::H_SPEC }
    }

    const RANGE: PressureRange = PressureRange { p_min: 0.3e5, p_max: 5.5e5 };

    /// The torque the pressures make with the pull-only force law.
    fn torque(d: &Drive, q: f64, pa: f64, pb: f64) -> f64 {
        let (za, zb) = d.pair.contractions(q);
        d.pair.torque(d.muscle.force(za, pa), d.muscle.force(zb, pb))
    }

    #[test]
    fn holding_pressures_make_the_torque_with_the_mean() {
        let d = drive(ForceModel::AreaMinusMembrane);
        let (pa, pb) = d.holding_pressures(0.1, 12.0, 3e5);
        assert!((pa + pb - 6e5).abs() < 1e-6);
        assert!((torque(&d, 0.1, pa, pb) - 12.0).abs() < 1e-9);
        // At q = 0 without torque: both muscles at the mean.
        let (pa, pb) = d.holding_pressures(0.0, 0.0, 3e5);
        assert!((pa - 3e5).abs() < 1e-9 && (pb - 3e5).abs() < 1e-9);
    }

    #[test]
    fn the_closed_form_is_the_stiffest_allocation_a_brute_force_search_finds() {
        for model in [ForceModel::AreaMinusMembrane, ForceModel::Proportional] {
            let d = drive(model);
            for &q in &[-0.25, -0.1, 0.0, 0.07, 0.2] {
                let (t_lo, t_hi) = d.torque_range(q, &RANGE);
                // Inside the range (at its ends the feasible set is one point a grid misses).
                for k in 1..20 {
                    let tau = t_lo + (t_hi - t_lo) * k as f64 / 20.0;
                    let a = d.allocate(q, tau, &RANGE, MeanPressure::Stiffest);
                    assert!(!a.saturated);
                    assert!((torque(&d, q, a.p_a, a.p_b) - tau).abs() < 1e-7 * t_hi.abs().max(1.0), "{q} {tau}");
                    // Brute force: p_a on a fine grid, p_b from the torque, the largest
                    // feasible mean (both in [p_min, p_max], both muscles taut).
                    let (za, zb) = d.pair.contractions(q);
                    let mut best = f64::NEG_INFINITY;
                    let n = 200_000;
                    for i in 0..=n {
                        let pa = RANGE.p_min + (RANGE.p_max - RANGE.p_min) * i as f64 / n as f64;
                        let pb = (pa * d.muscle.area(za) - d.muscle.offset(za) - tau / d.pair.r + d.muscle.offset(zb)) / d.muscle.area(zb);
                        let taut = d.muscle.tension(za, pa) >= 0.0 && d.muscle.tension(zb, pb) >= 0.0;
                        if (RANGE.p_min..=RANGE.p_max).contains(&pb) && taut {
                            best = best.max(0.5 * (pa + pb));
                        }
                    }
                    assert!(a.p_mean >= best - 1e-9 * RANGE.p_max, "{q} {tau}: {} < brute force {best}", a.p_mean);
                    assert!(a.p_mean <= best + 30.0, "{q} {tau}: {} > brute force {best}", a.p_mean);
                    for p in [a.p_a, a.p_b] {
                        assert!((RANGE.p_min..=RANGE.p_max).contains(&p));
                    }
                }
            }
        }
    }

    #[test]
    fn a_torque_out_of_reach_is_limited_to_the_reachable_one() {
        let d = drive(ForceModel::AreaMinusMembrane);
        let (_, t_hi) = d.torque_range(0.1, &RANGE);
        let a = d.allocate(0.1, 10.0 * t_hi, &RANGE, MeanPressure::Stiffest);
        assert!(a.saturated && a.torque == t_hi);
        assert!((a.p_a - RANGE.p_max).abs() < 1e-6);
        assert!((torque(&d, 0.1, a.p_a, a.p_b) - t_hi).abs() < 1e-6);
    }

    #[test]
    fn a_fixed_mean_is_kept_where_the_bounds_allow() {
        let d = drive(ForceModel::AreaMinusMembrane);
        let a = d.allocate(0.0, 5.0, &RANGE, MeanPressure::Fixed(3e5));
        assert!((a.p_mean - 3e5).abs() < 1e-6 && (torque(&d, 0.0, a.p_a, a.p_b) - 5.0).abs() < 1e-9);
        // A mean too high for the torque: the torque wins, the mean gives way.
        let b = d.allocate(0.0, 80.0, &RANGE, MeanPressure::Fixed(5.4e5));
        assert!(b.p_mean < 5.4e5 && (torque(&d, 0.0, b.p_a, b.p_b) - 80.0).abs() < 1e-9);
        let stiff = d.allocate(0.0, 80.0, &RANGE, MeanPressure::Stiffest);
        assert!((b.p_mean - stiff.p_mean).abs() < 1e-6);
    }
}
