//! Friction and hysteresis of a McKibben muscle: a Dahl friction element
//! in the muscle's contraction, with a Coulomb level that grows with the
//! pressure (docs/muscle-hysteresis.md).
//!
//! ```text
//! dF_h/dt = (F_c(p) v − |v| F_h) / δ_h        v = dx/dt, x the contraction (m)
//! F_c(p)  = F_h0 + a_h · max(p, 0)             p gauge
//! ```
//!
//! F_h is the friction force (N), positive while the muscle contracts; it
//! is taken off the muscle's pull. Per unit of travel dF_h/dx = (F_c sgn v
//! − F_h)/δ_h: the element is rate-independent, and after a reversal the
//! friction crosses over from −F_c to +F_c within a few δ_h of travel. At
//! a constant pressure the force–contraction loop is therefore 2 F_c wide
//! (in the muscle's pull) once the travel exceeds a few δ_h.
//!
//! Why Dahl: the muscle literature attributes the hysteresis mainly to
//! dry friction (strand on strand, braid on bladder), which grows with
//! the pressure and is mostly rate-independent at these speeds (Chou and
//! Hannaford 1996; Tondu 2012). Dahl's element is that friction with a
//! smooth (Lipschitz) presliding transition instead of a sign function,
//! so an error-controlled integrator steps through a reversal; it is
//! the one-element case of the Maxwell-slip models identified on real
//! muscles (Capace et al. 2019).
//!
//! Lumping: two muscles of an antagonistic pair move with opposite speeds.
//! With the same δ_h, the difference of their friction forces Z = F_h,a −
//! F_h,b obeys the same law with v = v_a and the level F_c(p_a) + F_c(p_b)
//! exactly; N muscles in parallel at one pressure have the level N F_c(p).
//! A plant therefore carries one state per joint.

use parameters::Meta;

/// The friction element's parameters, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Friction {
    /// Whether the muscles have friction at all (false: the ideal muscle).
    pub on: bool,
    /// Coulomb level of one muscle at zero gauge pressure, N.
    pub f_h0: f64,
    /// Growth of the level with the gauge pressure, N/Pa (m²).
    pub a_h: f64,
    /// Presliding travel, m.
    pub delta_h: f64,
}

/// The rate of the friction force and its partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rate {
    /// dF_h/dt, N/s.
    pub value: f64,
    /// ∂/∂F_h, 1/s.
    pub d_force: f64,
    /// ∂/∂v, N/m.
    pub d_speed: f64,
    /// ∂/∂(level), 1/s.
    pub d_level: f64,
}

impl Friction {
    /// Coulomb level of one muscle at gauge pressure `p`, N: zero with the
    /// friction off.
    pub fn level(&self, p: f64) -> f64 {
        if self.on { self.f_h0 + self.a_h * p.max(0.0) } else { 0.0 }
    }

    /// d(level)/dp at gauge pressure `p`.
    pub fn level_slope(&self, p: f64) -> f64 {
        if self.on && p > 0.0 { self.a_h } else { 0.0 }
    }

    /// dF_h/dt of the element at friction force `force`, contraction speed
    /// `v` and Coulomb level `level` (of all the muscles it stands for);
    /// zero with the friction off, so that the ideal muscle stays exact.
    pub fn rate(&self, force: f64, v: f64, level: f64) -> Rate {
        if !self.on {
            return Rate { value: 0.0, d_force: 0.0, d_speed: 0.0, d_level: 0.0 };
        }
        let k = 1.0 / self.delta_h;
        Rate { value: (level * v - v.abs() * force) * k, d_force: -v.abs() * k, d_speed: (level - v.signum() * force) * k, d_level: v * k }
    }
}

/// The declarations of the four parameters, with the sources of their
/// first estimates; each plant binds them to its own field and value (a
/// calibration overrides the source).
pub const HYSTERESIS: Meta = Meta::boolean("hysteresis")
    .describe("Friction and hysteresis of the muscles (a Dahl element per joint); false: the ideal muscle")
    .source("[ASSUMED] off until calibrated; the Dahl element (Dahl 1968) with a level growing with the pressure, after Chou and Hannaford 1996 and Tondu 2012");
pub const F_H0: Meta = Meta::real("F_h0", "N")
    .range(0.0, 1e5)
    .describe("Coulomb friction level of one muscle at zero gauge pressure (Dahl element)")
    .source("[ASSUMED] small beside the pressure part (Chou and Hannaford 1996: a Coulomb-type friction that grows with the pressure)");
pub const A_H: Meta = Meta::real("a_h", "m2")
    .display("cm2")
    .range(0.0, 1.0)
    .describe("Growth of one muscle's friction level with its gauge pressure, F_c = F_h0 + a_h p")
    .source("[ASSUMED] about 3 % of the muscle's pressure force, the order of the loops of Chou and Hannaford 1996");
pub const DELTA_H: Meta = Meta::real("delta_h", "m")
    .display("mm")
    .above(0.0, 1.0)
    .describe("Presliding travel of the friction: after a reversal the friction crosses over within a few delta_h of contraction")
    .source("[ASSUMED] a travel far below the stroke, so that the loop is rate-independent and nearly square");

#[cfg(test)]
mod tests {
    use super::*;

    const F: Friction = Friction { on: true, f_h0: 2.0, a_h: 1e-5, delta_h: 5e-4 };

    /// Integrates the element along a contraction path x(s) (explicit Euler
    /// in small travel steps; rate-independence makes time irrelevant).
    fn along(path: &[f64], level: f64) -> Vec<f64> {
        let (mut z, mut out) = (0.0, vec![0.0]);
        for w in path.windows(2) {
            let n = 2000;
            let dx = (w[1] - w[0]) / n as f64;
            for _ in 0..n {
                z += F.rate(z, dx, level).value; // dt = 1, v = dx
            }
            out.push(z);
        }
        out
    }

    #[test]
    fn the_level_grows_with_pressure_and_is_zero_when_off() {
        assert_eq!(F.level(3e5), 2.0 + 3.0);
        assert_eq!(F.level(-1e4), 2.0);
        assert_eq!(Friction { on: false, ..F }.level(3e5), 0.0);
        assert_eq!(Friction { on: false, ..F }.rate(1.0, 0.3, 5.0).value, 0.0);
    }

    #[test]
    fn after_a_long_travel_the_friction_is_the_coulomb_level_with_the_sign_of_the_motion() {
        let z = along(&[0.0, 0.01, 0.0], 5.0);
        assert!((z[1] - 5.0).abs() < 1e-6, "{z:?}");
        assert!((z[2] + 5.0).abs() < 1e-6, "{z:?}");
    }

    #[test]
    fn the_element_is_rate_independent() {
        // The same travel at two speeds: the same friction.
        let slow = F.rate(1.0, 1e-3, 5.0).value / 1e-3;
        let fast = F.rate(1.0, 1.0, 5.0).value;
        assert!((slow - fast).abs() < 1e-9 * fast.abs());
    }

    #[test]
    fn a_short_reversal_stays_inside_the_loop() {
        // A travel shorter than δ_h reverses before the level is reached.
        let z = along(&[0.0, 0.01, 0.0098], 5.0);
        assert!(z[2] < z[1] && z[2] > -5.0 && z[2] > 0.0, "{z:?}");
        // Exactly: F_h − F_c sgn v decays as e^(−|Δx|/δ).
        let want = -5.0 + (z[1] + 5.0) * (-0.0002f64 / F.delta_h).exp();
        assert!((z[2] - want).abs() < 1e-3, "{} vs {want}", z[2]);
    }

    #[test]
    fn partials_match_finite_differences() {
        for (z, v, l) in [(1.0, 0.3, 5.0), (-2.0, -0.1, 4.0), (4.9, 2.0, 5.0)] {
            let r = F.rate(z, v, l);
            let h = 1e-7;
            let fd = |g: &dyn Fn(f64) -> f64, x: f64| (g(x + h) - g(x - h)) / (2.0 * h);
            assert!((fd(&|x| F.rate(x, v, l).value, z) - r.d_force).abs() < 1e-5 * r.d_force.abs().max(1.0));
            assert!((fd(&|x| F.rate(z, x, l).value, v) - r.d_speed).abs() < 1e-5 * r.d_speed.abs().max(1.0));
            assert!((fd(&|x| F.rate(z, v, x).value, l) - r.d_level).abs() < 1e-5 * r.d_level.abs().max(1.0));
        }
    }
}
