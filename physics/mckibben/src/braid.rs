//! Stroke, volume, effective area and flow demand of N identical muscles
//! attached at moment arm R (Meller et al. 2018, Eq. 1-3; docs/meller2018.md).

/// The braid angle at which a muscle produces no force: cos²α = 1/3
/// (54.7356°). The initial braid angle must be below it.
pub const ALPHA_NEUTRAL: f64 = 0.955_316_618_124_509_3;

use parameters::{Declared, Meta, Parameter, field};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// Geometry shared by plant and feedforward. Angles in rad, lengths in m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MuscleArmGeometry {
    /// Number of muscles in parallel.
    pub n: f64,
    /// Active (rest) length l0.
    pub l0: f64,
    /// Initial radius r0.
    pub r0: f64,
    /// Initial braid angle α0.
    pub alpha0: f64,
    /// Moment arm R of the muscle attachment.
    pub r: f64,
    /// Arm angle θ0 at which the muscles are at rest length (x = 0).
    pub theta0: f64,
}

impl MuscleArmGeometry {
    /// The M-CAL values of Meller 2018 as the project sets them (docs/meller2018.md).
    pub const M_CAL: MuscleArmGeometry =
        MuscleArmGeometry { n: 6.0, l0: 0.1778, r0: 6.35e-3, alpha0: 29.7 * DEG, r: 0.034, theta0: -40.0 * DEG };

    /// The formulas with the parameter-only factors computed once, for use
    /// at every sample or integration stage.
    pub fn kinematics(&self) -> Kinematics {
        let area0 = self.n * std::f64::consts::PI * self.r0 * self.r0;
        let (s, t) = (self.alpha0.sin(), self.alpha0.tan());
        Kinematics {
            r: self.r,
            l0: self.l0,
            sin_theta0: self.theta0.sin(),
            a_lin: area0 / (s * s),
            a_cub: area0 / (self.l0 * self.l0 * t * t),
        }
    }
}

/// The geometry's parameters with the names the FMUs give them (the
/// paper's symbols), SI; the defaults are M-CAL.
impl Declared for MuscleArmGeometry {
    const DEFAULTS: MuscleArmGeometry = MuscleArmGeometry::M_CAL;
    const PARAMETERS: &'static [Parameter<MuscleArmGeometry>] = &[
        Meta::integer("N").range(1.0, 1000.0).describe("Number of muscles in parallel").source("[M18 p. 5]").of(field!(Self::DEFAULTS, n)),
        Meta::real("l0", "m")
            .display("mm")
            .range(1e-3, 10.0)
            .describe("Active muscle length at rest")
            .source("[M18 p. 5] (7 in)")
            .of(field!(Self::DEFAULTS, l0)),
        Meta::real("r0", "m")
            .display("mm")
            .range(1e-4, 1.0)
            .describe("Initial muscle radius")
            .source(
                "[ASSUMED] half the bladder's outer diameter, 12.7 mm [M18 p. 5]: Fig. 6's delivered volume then reaches about \
                 90 ml at +20° (inside its 0–100 ml axis) and 9.07 kg can be held over the range at p_s. The inner radius \
                 4.76 mm fails the 9.07 kg condition unless R ≤ 17 mm, and then gives only 30 ml",
            )
            .of(field!(Self::DEFAULTS, r0)),
        Meta::real("alpha0", "rad")
            .display("deg")
            // Both ends are open; the plant and the controller say so with
            // the neutral angle's exact value.
            .range(0.0, 54.735_610_317_245_35 * DEG)
            .describe("Initial braid angle, below the neutral 54.7 deg")
            .source("[M18 §4.1] fitted to Fig. 6 (Eq. 8)")
            .of(field!(Self::DEFAULTS, alpha0)),
        Meta::real("R", "m")
            .display("mm")
            .range(1e-3, 10.0)
            .describe("Moment arm of the muscle attachment")
            .source("[ASSUMED] 33.5 mm stroke (18.8 %) over −40…+20° and 90 ml delivered, as in Fig. 6")
            .of(field!(Self::DEFAULTS, r)),
        Meta::real("theta0", "rad")
            .display("deg")
            .range(-90.0 * DEG, 90.0 * DEG)
            .describe("Angle at rest length of the muscles; lower end stop")
            .source("[ASSUMED] lower end of Fig. 6: muscles at rest length, arm on its lower stop")
            .of(field!(Self::DEFAULTS, theta0)),
    ];
}

/// Stroke, volume, effective area and flow demand with the geometry folded
/// into three constants: V(x) = a_lin·l − a_cub·l³ with l = l0 − x,
/// A_eff = dV/dx = 3·a_cub·l² − a_lin.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinematics {
    r: f64,
    l0: f64,
    sin_theta0: f64,
    /// N π r0² / sin²α0
    a_lin: f64,
    /// N π r0² / (l0² tan²α0)
    a_cub: f64,
}

/// Everything the plant needs of the geometry at one arm angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MusclePoint {
    pub sin: f64,
    pub cos: f64,
    /// Contraction x.
    pub stroke: f64,
    /// dx/dθ = R cos θ.
    pub stroke_rate: f64,
    /// Muscle volume V_m(x).
    pub volume: f64,
    /// A_eff(x) = dV/dx.
    pub effective_area: f64,
    /// dA_eff/dθ.
    pub effective_area_rate: f64,
}

impl Kinematics {
    /// All geometric quantities at θ with one sin/cos evaluation.
    pub fn at(&self, theta: f64) -> MusclePoint {
        let (sin, cos) = sin_cos(theta);
        let x = self.r * (sin - self.sin_theta0);
        let l = self.l0 - x;
        let stroke_rate = self.r * cos;
        MusclePoint {
            sin,
            cos,
            stroke: x,
            stroke_rate,
            volume: self.a_lin * l - self.a_cub * l * l * l,
            effective_area: 3.0 * self.a_cub * l * l - self.a_lin,
            effective_area_rate: -6.0 * self.a_cub * l * stroke_rate,
        }
    }

    /// Contraction x(θ) = R (sin θ − sin θ0) [M18 Eq. 2].
    pub fn stroke(&self, theta: f64) -> f64 {
        self.r * (theta.sin() - self.sin_theta0)
    }

    /// dx/dθ = R cos θ, the moment arm of the muscle force.
    pub fn stroke_rate(&self, theta: f64) -> f64 {
        self.r * theta.cos()
    }

    /// Total volume of the N muscles at contraction x [M18 Eq. 1].
    pub fn volume(&self, x: f64) -> f64 {
        let l = self.l0 - x;
        self.a_lin * l - self.a_cub * l * l * l
    }

    /// Effective piston area A_eff = dV/dx [M18 Eq. 3]; positive below the
    /// zero-force contraction.
    pub fn effective_area(&self, x: f64) -> f64 {
        let l = self.l0 - x;
        3.0 * self.a_cub * l * l - self.a_lin
    }

    /// Flow the muscles take in when the arm moves: Q_m = A_eff(x(θ)) R cos θ θ̇.
    pub fn flow_demand(&self, theta: f64, omega: f64) -> f64 {
        let (sin, cos) = sin_cos(theta);
        self.effective_area(self.r * (sin - self.sin_theta0)) * self.r * cos * omega
    }
}

/// sin and cos of an arm angle. Inside ±1 rad (±57°, the whole working
/// range) cos comes from sin by a square root, which is exact to a few ulp
/// there and about twice as fast as a second libm call; outside, libm.
pub fn sin_cos(theta: f64) -> (f64, f64) {
    let s = theta.sin();
    if theta.abs() < 1.0 { (s, (1.0 - s * s).sqrt()) } else { (s, theta.cos()) }
}

#[cfg(test)]
mod tests {
    #![allow(non_snake_case)]
    use super::*;
    fn g() -> Kinematics {
        MuscleArmGeometry::M_CAL.kinematics()
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn the_table_declares_every_field_once() {
        parameters::testing::check_table::<MuscleArmGeometry>(&[]);
    }

    #[test]
    fn volume_at_rest_is_cylinder() {
        let p = MuscleArmGeometry::M_CAL;
        let v = g().volume(0.0);
        assert!(close(v, 6.0 * std::f64::consts::PI * p.r0 * p.r0 * p.l0, 1e-12));
    }

    #[test]
    fn spec_1_6_volumes_areas_and_stroke() {
        let G = g();
        // Vm at -40 / -10 deg: 135.1 / 187.8 ml; stroke -40..+20: 33.5 mm;
        // delivered volume 89.6 ml; Aeff at -10 deg: 27.11 cm2; dV/dtheta 90.8 ml/rad.
        assert!(close(G.volume(G.stroke(-40.0 * DEG)), 135.1e-6, 1e-3));
        assert!(close(G.volume(G.stroke(-10.0 * DEG)), 187.8e-6, 1e-3));
        assert!(close(G.stroke(20.0 * DEG), 33.5e-3, 2e-3));
        let dv = G.volume(G.stroke(20.0 * DEG)) - G.volume(G.stroke(-40.0 * DEG));
        assert!(close(dv, 89.6e-6, 2e-3), "{dv}");
        let x = G.stroke(-10.0 * DEG);
        assert!(close(G.effective_area(x), 27.11e-4, 1e-3));
        assert!(close(G.effective_area(x) * G.stroke_rate(-10.0 * DEG), 90.8e-6, 1e-3));
    }

    #[test]
    fn effective_area_is_the_volume_derivative() {
        let G = g();
        for x in [0.0, 0.01, 0.02, 0.03] {
            let h = 1e-7;
            let fd = (G.volume(x + h) - G.volume(x - h)) / (2.0 * h);
            assert!(close(G.effective_area(x), fd, 1e-6));
        }
    }

    #[test]
    fn zero_force_at_one_third_contraction() {
        // Aeff = 0 at 33.5 % contraction (alpha = 54.7 deg) [docs/meller2018.md].
        let p = MuscleArmGeometry::M_CAL;
        let x0 = p.l0 * (1.0 - (1.0 / (3.0_f64.sqrt() * p.alpha0.cos())));
        assert!(g().effective_area(x0).abs() < 1e-12);
        assert!(close(x0 / p.l0, 0.335, 3e-3));
    }

    #[test]
    fn flow_demand_is_the_volume_rate() {
        // Q_m = dV/dt along a trajectory, by finite differences in time.
        let k = g();
        let (theta, omega, dt) = (-0.2, 0.7, 1e-7);
        let v = |t: f64| k.volume(k.stroke(theta + omega * t));
        let fd = (v(dt) - v(-dt)) / (2.0 * dt);
        assert!(close(k.flow_demand(theta, omega), fd, 1e-6));
    }

    #[test]
    fn fast_sin_cos_matches_libm() {
        for k in -3000..=3000 {
            let th = k as f64 * 1e-3;
            let (s, c) = sin_cos(th);
            assert_eq!(s, th.sin());
            assert!((c - th.cos()).abs() <= 4.0 * f64::EPSILON, "{th}");
        }
    }
}
