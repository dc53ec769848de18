//! Stroke, volume, effective area and flow demand of N identical muscles
//! attached at moment arm R (MODEL_SPEC.md §1.3, [S0 Eq. 1-3]).

/// The braid angle at which a muscle produces no force: cos²α = 1/3
/// (54.7356°). The initial braid angle must be below it.
pub const ALPHA_NEUTRAL: f64 = 0.955_316_618_124_509_3;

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
    /// The M-CAL values of spec §1.5.
    pub const M_CAL: MuscleArmGeometry = MuscleArmGeometry {
        n: 6.0,
        l0: 0.1778,
        r0: 6.35e-3,
        alpha0: 29.7 * std::f64::consts::PI / 180.0,
        r: 0.034,
        theta0: -40.0 * std::f64::consts::PI / 180.0,
    };

    /// Contraction x(θ) = R (sin θ − sin θ0) [S0 Eq. 2].
    pub fn stroke(&self, theta: f64) -> f64 {
        self.r * (theta.sin() - self.theta0.sin())
    }

    /// dx/dθ = R cos θ, the moment arm of the muscle force.
    pub fn stroke_rate(&self, theta: f64) -> f64 {
        self.r * theta.cos()
    }

    fn area0(&self) -> f64 {
        self.n * std::f64::consts::PI * self.r0 * self.r0
    }

    /// Total volume of the N muscles at contraction x [S0 Eq. 1].
    pub fn volume(&self, x: f64) -> f64 {
        let l = self.l0 - x;
        let (s, t) = (self.alpha0.sin(), self.alpha0.tan());
        self.area0() * (l / (s * s) - l * l * l / (self.l0 * self.l0 * t * t))
    }

    /// Effective piston area A_eff = dV/dx [S0 Eq. 3]; positive below the
    /// zero-force contraction.
    pub fn effective_area(&self, x: f64) -> f64 {
        let l = self.l0 - x;
        let (s, t) = (self.alpha0.sin(), self.alpha0.tan());
        self.area0() * (3.0 * l * l / (self.l0 * self.l0 * t * t) - 1.0 / (s * s))
    }

    /// Flow the muscles take in when the arm moves: Q_m = A_eff(x(θ)) R cos θ θ̇.
    pub fn flow_demand(&self, theta: f64, omega: f64) -> f64 {
        self.effective_area(self.stroke(theta)) * self.stroke_rate(theta) * omega
    }
}

/// Null flow gain of a critically centred valve, K_q0 = c_v √(p_s/2)
/// [S0 Eq. 5], in m³/(s·V).
pub fn null_flow_gain(c_v: f64, p_s: f64) -> f64 {
    c_v * (0.5 * p_s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    const DEG: f64 = std::f64::consts::PI / 180.0;
    const G: MuscleArmGeometry = MuscleArmGeometry::M_CAL;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn volume_at_rest_is_cylinder() {
        let v = G.volume(0.0);
        assert!(close(v, 6.0 * std::f64::consts::PI * G.r0 * G.r0 * G.l0, 1e-12));
    }

    #[test]
    fn spec_1_6_volumes_areas_and_stroke() {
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
        for x in [0.0, 0.01, 0.02, 0.03] {
            let h = 1e-7;
            let fd = (G.volume(x + h) - G.volume(x - h)) / (2.0 * h);
            assert!(close(G.effective_area(x), fd, 1e-6));
        }
    }

    #[test]
    fn zero_force_at_one_third_contraction() {
        // Aeff = 0 at 33.5 % contraction (alpha = 54.7 deg) [spec 1.6].
        let x0 = G.l0 * (1.0 - (1.0 / (3.0_f64.sqrt() * G.alpha0.cos())));
        assert!(G.effective_area(x0).abs() < 1e-12);
        assert!(close(x0 / G.l0, 0.335, 3e-3));
    }

    #[test]
    fn null_flow_gain_spec() {
        // 2.612 L/min/V = 4.354e-5 m3/(s V) [spec 1.3].
        assert!(close(null_flow_gain(7.062e-8, 7.6e5), 4.354e-5, 1e-3));
    }
}
