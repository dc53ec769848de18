//! The 5/3 proportional flow valve (Festo MPYE) with Takosoglu's wiring:
//! port 1 supply, ports 2 and 4 the muscles, 3 and 5 exhaust. Below 5 V the
//! spool opens 1→2 and 4→5, above 5 V 1→4 and 2→3; at 5 V every edge is
//! closed but leaks.
//!
//! ```text
//! s_cmd = (clamp(u, 0, 10 V) − 5 V)/5 V              spool command, −1 … 1
//! o(x)  = clamp(g_v (x − u_db/5 V), 0, 1)             opening of an edge
//! C_1→2 = C_max o(−s) + C_l     C_2→3 = C_max o(s) + C_l
//! C_1→4 = C_max o(s) + C_l      C_4→5 = C_max o(−s) + C_l,    C_l = g_v ε_L C_max
//! ṁ_2 = ṁ(C_1→2, p_sup → p) − ṁ(C_2→3, p → p_atm)            net flow out of port 2
//! ```

use crate::parameters::PairParameters;
use pneumatics::{Gas, iso6358};

/// Spool command for a valve voltage: −1 at 0 V, 0 at 5 V, 1 at 10 V;
/// voltages outside 0–10 V are clipped as the valve's input stage does.
pub fn spool_command(u: f64) -> f64 {
    (u.clamp(0.0, 10.0) - 5.0) / 5.0
}

/// The valve with its derived constants.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mpye {
    c_max: f64,
    b: f64,
    /// Leakage conductance of each edge, g_v ε_L C_max.
    c_leak: f64,
    g_v: f64,
    /// Dead band in spool units, u_db/5 V.
    s_db: f64,
    /// Absolute supply and exhaust pressures.
    p_sup: f64,
    p_ex: f64,
}

/// The four edge conductances at one spool position, m³/(s Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edges {
    pub c12: f64,
    pub c23: f64,
    pub c14: f64,
    pub c45: f64,
}

impl Mpye {
    pub fn new(p: &PairParameters) -> Mpye {
        let v = &p.valve;
        Mpye {
            c_max: v.c_max,
            b: v.b_cr,
            c_leak: v.g_v * v.eps_leak * v.c_max,
            g_v: v.g_v,
            s_db: v.u_db / 5.0,
            p_sup: p.p_atm + v.p_s,
            p_ex: p.p_atm,
        }
    }

    fn opening(&self, x: f64) -> f64 {
        (self.g_v * (x - self.s_db)).clamp(0.0, 1.0)
    }

    pub fn edges(&self, s: f64) -> Edges {
        let (open_neg, open_pos) = (self.c_max * self.opening(-s), self.c_max * self.opening(s));
        Edges { c12: open_neg + self.c_leak, c23: open_pos + self.c_leak, c14: open_pos + self.c_leak, c45: open_neg + self.c_leak }
    }

    /// Net mass flows (kg/s) out of ports 2 and 4 into what is connected
    /// there, at absolute port pressures `q2`, `q4`.
    pub fn port_flows(&self, e: &Edges, q2: f64, q4: f64, gas: &Gas) -> (f64, f64) {
        let m2 = iso6358::mass_flow(e.c12, self.b, self.p_sup, q2, gas) - iso6358::mass_flow(e.c23, self.b, q2, self.p_ex, gas);
        let m4 = iso6358::mass_flow(e.c14, self.b, self.p_sup, q4, gas) - iso6358::mass_flow(e.c45, self.b, q4, self.p_ex, gas);
        (m2, m4)
    }

    /// The absolute pressure at which port 2 (`port4 = false`) or port 4,
    /// blocked, settles with the spool at `s`: the root of its net flow,
    /// which falls strictly from p_ex to p_sup (a leaking edge is always
    /// open), by bisection to the last bit (at most 100 halvings).
    pub fn blocked_pressure(&self, s: f64, port4: bool, gas: &Gas) -> f64 {
        let e = self.edges(s);
        let net = |p: f64| {
            let (m2, m4) = self.port_flows(&e, p, p, gas);
            if port4 { m4 } else { m2 }
        };
        bisect_decreasing(net, self.p_ex, self.p_sup)
    }

    pub fn supply(&self) -> f64 {
        self.p_sup
    }

    /// The same valve with the supply at the absolute pressure `p_sup`.
    pub fn with_supply(self, p_sup: f64) -> Mpye {
        Mpye { p_sup, ..self }
    }
}

/// The root of a non-increasing function on [lo, hi] with f(lo) ≥ 0 ≥
/// f(hi), to the last bit of f64 (at most 100 halvings: every call ends).
/// A non-positive f(lo) gives lo, a non-negative f(hi) gives hi.
pub fn bisect_decreasing(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    if f(lo) <= 0.0 {
        return lo;
    }
    if f(hi) >= 0.0 {
        return hi;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let v = f(mid);
        if v == 0.0 {
            return mid;
        }
        if v > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gas(p: &PairParameters) -> Gas {
        Gas { r: p.r_air, t: p.t_air, chi: p.chi, ..Gas::AIR }
    }

    #[test]
    fn wiring_below_and_above_five_volt() {
        let p = PairParameters::P_NOM;
        let v = Mpye::new(&p);
        let cl = 0.015 * 2.72e-8;
        let e = v.edges(spool_command(0.0));
        assert_eq!((e.c12, e.c23, e.c14, e.c45), (2.72e-8 + cl, cl, cl, 2.72e-8 + cl));
        let e = v.edges(spool_command(10.0));
        assert_eq!((e.c12, e.c23, e.c14, e.c45), (cl, 2.72e-8 + cl, 2.72e-8 + cl, cl));
        let e = v.edges(0.0);
        assert_eq!((e.c12, e.c23, e.c14, e.c45), (cl, cl, cl, cl));
        assert_eq!(spool_command(-3.0), -1.0);
        assert_eq!(spool_command(12.0), 1.0);
        assert!((spool_command(4.9) + 0.02).abs() < 1e-15);
    }

    #[test]
    fn blocked_ports_give_the_4_8_to_5_2_volt_band() {
        // 4.853 / 3.563 / 0.754 bar(g) at 4.8 / 5.0 / 5.2 V on port 2, and the
        // mirror image on port 4.
        let p = PairParameters::P_NOM;
        let (v, g) = (Mpye::new(&p), gas(&p));
        for (u, want) in [(4.8, 4.853e5), (5.0, 3.563e5), (5.2, 0.754e5)] {
            let p2 = v.blocked_pressure(spool_command(u), false, &g) - p.p_atm;
            let p4 = v.blocked_pressure(spool_command(10.0 - u), true, &g) - p.p_atm;
            assert!((p2 - want).abs() < 1e-3 * want.max(1e5), "{u} V: {p2}");
            assert_eq!(p2, p4);
        }
    }

    #[test]
    fn the_null_gain_keeps_the_pressure_band_and_the_dead_band_widens_it() {
        let nom = PairParameters::P_NOM;
        let g = gas(&nom);
        let fast = PairParameters { valve: crate::ValveParameters { g_v: 4.0, ..nom.valve }, ..nom };
        for u in [4.8, 4.9, 5.0, 5.1, 5.2] {
            let a = Mpye::new(&nom).blocked_pressure(spool_command(u), false, &g);
            let b = Mpye::new(&fast).blocked_pressure(spool_command(u), false, &g);
            assert!((a - b).abs() < 1e-9 * a, "{u} V");
        }
        let db = PairParameters { valve: crate::ValveParameters { u_db: 0.05, ..nom.valve }, ..nom };
        let at = |p: &PairParameters, u: f64| Mpye::new(p).blocked_pressure(spool_command(u), false, &g);
        // Inside the dead band the port sits at the 5 V pressure; beyond it
        // the characteristic is shifted by the dead band.
        assert_eq!(at(&db, 4.96), at(&nom, 5.0));
        assert!((at(&db, 4.85) - at(&nom, 4.9)).abs() < 1e-6 * at(&nom, 4.9));
    }

    #[test]
    fn bisection_finds_roots_and_handles_the_ends() {
        let r = bisect_decreasing(|x| 2.0 - x, 0.0, 10.0);
        assert_eq!(r, 2.0);
        assert_eq!(bisect_decreasing(|x| -x, 1.0, 2.0), 1.0);
        assert_eq!(bisect_decreasing(|x| 5.0 - x, 1.0, 2.0), 2.0);
        let r = bisect_decreasing(|x| 1.0 / 3.0 - x, 0.0, 1.0);
        assert!((r - 1.0 / 3.0).abs() <= f64::EPSILON);
    }
}
