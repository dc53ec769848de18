//! The pressure loop of one muscle by feedback linearisation of Eq. 1: the
//! mass flow that makes the pressure error decay at rate k_p,
//!
//! ```text
//! ṁ_d = V/(χ R T)·(ṗ_d + k_p (p_d − p)) + p V̇/(R T)       p absolute
//! ```
//!
//! and the valve equation inverted for the spool that passes it
//! (`ProportionalValve::command`). The spool's own lag (about 100 Hz) is
//! neglected, as the paper does for its 20 Hz loop.

use crate::drive::Drive;

/// One muscle's measurement and reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PressureDemand {
    /// Contraction and its rate (1/s).
    pub z: f64,
    pub dz: f64,
    /// Measured and reference gauge pressure (Pa), and the reference's rate (Pa/s).
    pub p: f64,
    pub p_ref: f64,
    pub dp_ref: f64,
}

impl Drive {
    /// The mass flow the loop demands, kg/s.
    pub fn mass_flow_demand(&self, d: &PressureDemand, k_p: f64) -> f64 {
        let gas = &self.ports.gas;
        let v = self.muscle.volume(d.z);
        let dv = self.muscle.volume_slope(d.z) * d.dz;
        let rt = gas.r * gas.t;
        v / (gas.chi * rt) * (d.dp_ref + k_p * (d.p_ref - d.p)) + (d.p + self.p_atm()) * dv / rt
    }

    /// The valve command (normalised, in [−1, 1]) of the loop.
    pub fn valve_command(&self, d: &PressureDemand, k_p: f64) -> f64 {
        self.valve.command(self.mass_flow_demand(d, k_p), d.p + self.p_atm(), &self.ports)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pneumatics::P_ATM;
    use pneumatics::chamber::pressure_rate;

    #[test]
    fn the_demanded_flow_gives_the_demanded_pressure_rate() {
        let d = Drive::H_SPEC;
        let demand = PressureDemand { z: 0.12, dz: -0.3, p: 2.5e5, p_ref: 2.8e5, dp_ref: 1e5 };
        let k_p = 2.0 * std::f64::consts::PI * 20.0;
        let mdot = d.mass_flow_demand(&demand, k_p);
        let v = d.muscle.volume(demand.z);
        let dv = d.muscle.volume_slope(demand.z) * demand.dz;
        let rate = pressure_rate(demand.p + P_ATM, v, dv, mdot, &d.ports.gas);
        let want = demand.dp_ref + k_p * (demand.p_ref - demand.p);
        assert!((rate - want).abs() < 1e-9 * want.abs(), "{rate} vs {want}");
        // The valve passes it exactly (it is within reach).
        let u = d.valve_command(&demand, k_p);
        assert!((d.valve.mass_flow(u, demand.p + P_ATM, &d.ports) - mdot).abs() < 1e-12 * mdot.abs());
    }
}
