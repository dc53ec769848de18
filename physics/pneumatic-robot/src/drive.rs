//! What plant and controller share about the drives: the pair geometry,
//! the muscle polynomials, the valves and the air around them. Both read it
//! with the same names from their interfaces, so they cannot disagree.

use crate::pair::Pair;
use crate::valve::{Ports, ProportionalValve};
use mckibben::polynomial::{ForceModel, PolynomialMuscle};
use parameters::{Declared, Meta, Parameter, field};
use pneumatics::{Gas, P_ATM};

/// One muscle drive of the robot (all four are alike).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    pub pair: Pair,
    pub muscle: PolynomialMuscle,
    pub valve: ProportionalValve,
    pub ports: Ports,
    /// Supply pressure, gauge (Pa).
    pub p_s: f64,
}

impl Drive {
    /// The drives of the set H-SPEC (docs/hildebrandt2005.md).
    pub const H_SPEC: Drive = Drive {
        pair: Pair { r: 0.1, l_n: 0.4, z0: 0.1 },
        muscle: PolynomialMuscle {
            a: [3.000e-3, -9.9425e-3, 4.9712e-3],
            c: [1.2566e-4, 1.2000e-3, -1.9885e-3, 6.6283e-4],
            f: [1980.0, 0.0, 0.0, 0.0, 0.5],
            model: ForceModel::AreaMinusMembrane,
        },
        valve: ProportionalValve { c_max: 1.36e-8, u_ov: 0.05, c_l: 1.36e-10, b: 0.32 },
        ports: Ports { p_supply: 6e5 + P_ATM, p_atm: P_ATM, gas: Gas::AIR },
        p_s: 6e5,
    };

    /// Atmospheric pressure, Pa absolute.
    pub fn p_atm(&self) -> f64 {
        self.ports.p_atm
    }
}

const D: Drive = Drive::H_SPEC;

/// The drives' parameters with the names of the robot's FMU interfaces:
/// pulley, muscle polynomials (Eq. 4, 5 of Hildebrandt et al. 2005), valves
/// (Eq. 2, 3) and the air (Eq. 1). The ranges are physical and keep the
/// models free of divisions by zero (areas and volumes positive, the
/// exponent f5 positive, b < 1). The supply's absolute pressure follows
/// p_s and p_atm; the ISO 6358 reference conditions are those of
/// [`Gas::AIR`].
impl Declared for Drive {
    const DEFAULTS: Drive = D;
    const PARAMETERS: &'static [Parameter<Drive>] = &[
        Meta::real("r", "m")
            .display("mm")
            .range(1e-3, 1.0)
            .describe("Pulley radius of both joints' muscle pairs")
            .source("[ASSUMED] ±15° turn each muscle by ±6.5 %")
            .of(field!(D, pair.r)),
        Meta::real("l_n", "m")
            .display("mm")
            .range(0.01, 10.0)
            .describe("Rated (nominal) muscle length")
            .source("[ASSUMED] rated length")
            .of(field!(D, pair.l_n)),
        Meta::real("z0", "1")
            .display("%")
            .range(0.0, 0.3)
            .describe("Contraction of both muscles of a pair at the neutral pose")
            .source("[ASSUMED] mid-stroke, so that ±15° stay within 3.5…16.5 %")
            .of(field!(D, pair.z0)),
        Meta::real("A0", "m2")
            .display("cm2")
            .range(1e-6, 0.1)
            .describe("Virtual piston area A(z) = A0 + A1 z + A2 z^2: constant term")
            .source(
                "[DERIVED] the ideal braided cylinder (Chou and Hannaford): A(z) = π r0² [a (1 − z)² − b] with a = 3/tan²α0, \
                 b = 1/sin²α0; α0 = 23.53° makes 6 bar · A(0) = 1800 N [H05]. A quadratic, the order [H05] uses",
            )
            .of(field!(D, muscle.a[0])),
        Meta::real("A1", "m2")
            .display("cm2")
            .range(-1.0, 1.0)
            .describe("Virtual piston area: coefficient of z")
            .source("[DERIVED] braided cylinder, r0 = 10 mm")
            .of(field!(D, muscle.a[1])),
        Meta::real("A2", "m2")
            .display("cm2")
            .range(-1.0, 1.0)
            .describe("Virtual piston area: coefficient of z^2")
            .source("[DERIVED] braided cylinder, r0 = 10 mm")
            .of(field!(D, muscle.a[2])),
        Meta::real("c0", "m3")
            .display("ml")
            .range(1e-8, 0.1)
            .nominal(1e-4)
            .describe("Muscle volume V(z) = c0 + c1 z + c2 z^2 + c3 z^3 (Eq. 4): constant term")
            .source(
                "[DERIVED] the same cylinder: V(z) = π r0² l_n [(b − a/3) + (a − b) z − a z² + (a/3) z³], a cubic as Eq. 4; \
                 dV/dz = l_n A(z), so that energy balances (b − a/3 = 1 for any braid)",
            )
            .of(field!(D, muscle.c[0])),
        Meta::real("c1", "m3")
            .display("ml")
            .range(-1.0, 1.0)
            .nominal(1e-3)
            .describe("Muscle volume: coefficient of z")
            .source("[DERIVED] dV/dz = l_n A")
            .of(field!(D, muscle.c[1])),
        Meta::real("c2", "m3")
            .display("ml")
            .range(-1.0, 1.0)
            .nominal(1e-3)
            .describe("Muscle volume: coefficient of z^2")
            .source("[DERIVED] dV/dz = l_n A")
            .of(field!(D, muscle.c[2])),
        Meta::real("c3", "m3")
            .display("ml")
            .range(-1.0, 1.0)
            .nominal(1e-3)
            .describe("Muscle volume: coefficient of z^3")
            .source("[DERIVED] dV/dz = l_n A")
            .of(field!(D, muscle.c[3])),
        Meta::real("f1", "N")
            .range(-1e6, 1e6)
            .describe("Membrane force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5: coefficient of z")
            .source(
                "[ASSUMED] a placeholder: f1 makes the force vanish at 25 % and 6 bar (the paper's largest contraction); the \
                 cubic and the power term are left at zero until the muscle is identified. The free contraction then grows \
                 with the pressure, as [H05] requires",
            )
            .of(field!(D, muscle.f[0])),
        Meta::real("f2", "N")
            .range(-1e6, 1e6)
            .describe("Membrane force: coefficient of z^2")
            .source("[ASSUMED]")
            .of(field!(D, muscle.f[1])),
        Meta::real("f3", "N")
            .range(-1e6, 1e6)
            .describe("Membrane force: coefficient of z^3")
            .source("[ASSUMED]")
            .of(field!(D, muscle.f[2])),
        Meta::real("f4", "N")
            .range(-1e6, 1e6)
            .describe("Membrane force: factor of the power term f4 max(z, 0)^f5")
            .source("[ASSUMED]")
            .of(field!(D, muscle.f[3])),
        Meta::real("f5", "1")
            .range(0.01, 10.0)
            .describe("Membrane force: exponent of the power term")
            .source("[ASSUMED]")
            .of(field!(D, muscle.f[4])),
        Meta::choice("force_model", &ForceModel::CHOICES)
            .describe(
                "Muscle force law: 1 = F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005), 2 = F = p A(z), proportional to the \
                 pressure (the simpler law that paper argues against); both only pull",
            )
            .source("[H05 Eq. 5]; 2 is the proportional law for comparison")
            .of((
                1.0,
                |d| d.muscle.model.code(),
                |d, x| d.muscle.model = ForceModel::from_parameter(x as i32).unwrap_or(ForceModel::AreaMinusMembrane),
            )),
        Meta::real("p_s", "Pa")
            .display("bar")
            .range(1e4, 1e6)
            .describe("Supply pressure, gauge")
            .source("[ASSUMED] the highest pressure Festo allows its muscles [EXT, recalled]")
            .of((
                D.p_s,
                |d| d.p_s,
                |d, x| {
                    d.p_s = x;
                    d.ports.p_supply = x + d.ports.p_atm;
                },
            )),
        Meta::real("p_atm", "Pa").display("bar").range(5e4, 1.2e5).describe("Atmospheric pressure, absolute").source("[EXT]").of((
            D.ports.p_atm,
            |d| d.ports.p_atm,
            |d, x| {
                d.ports.p_atm = x;
                d.ports.p_supply = d.p_s + x;
            },
        )),
        Meta::real("C_max", "m3/(s.Pa)")
            .display("L/(min.bar)")
            .range(1e-12, 1e-6)
            .nominal(1e-8)
            .describe("Sonic conductance of a fully open valve edge (ISO 6358)")
            .source(
                "[DERIVED] 350 L/min (ANR) from 6 to 5 bar(g) with b = 0.32, the nominal flow of a Festo MPYE-5-1/8-LF [EXT, \
                 recalled]; [H05 Fig. 2] peaks near 1.4e-8",
            )
            .of(field!(D, valve.c_max)),
        Meta::real("u_ov", "V")
            .range(0.0, 0.5)
            .describe("Overlap of the valve edges around the centre (normalised spool)")
            .source("[ASSUMED] after the collapse of C near 0 V in [H05 Fig. 2]")
            .of(field!(D, valve.u_ov)),
        Meta::real("C_l", "m3/(s.Pa)")
            .display("L/(min.bar)")
            .range(0.0, 1e-7)
            .nominal(1e-10)
            .describe("Leakage conductance of each valve edge")
            .source("[ASSUMED] the loose spool's leakage [H05], 1 % of C_max")
            .of(field!(D, valve.c_l)),
        Meta::real("b", "1")
            .range(0.0, 0.99)
            .describe("Critical pressure ratio of both valve edges")
            .source("[H05 Fig. 3] 0.32 at large openings, for both edges")
            .of(field!(D, valve.b)),
        Meta::real("chi", "1")
            .range(1.0, 1.67)
            .describe("Polytropic exponent of the air in the muscles")
            .source("[H05] identified 1.26")
            .of(field!(D, ports.gas.chi)),
        Meta::real("R_air", "J/(kg.K)")
            .range(100.0, 5000.0)
            .describe("Specific gas constant")
            .source("[EXT] air")
            .of(field!(D, ports.gas.r)),
        Meta::real("T_air", "K")
            .display("degC")
            .range(200.0, 400.0)
            .describe("Temperature of the air")
            .source("[ASSUMED] 20 degC")
            .of(field!(D, ports.gas.t)),
    ];
}

#[cfg(test)]
mod declaration {
    #[test]
    fn the_table_declares_every_field_once() {
        // The supply's absolute pressure and the ISO 6358 reference
        // conditions are derived, not parameters.
        parameters::testing::check_table::<super::Drive>(&["p_supply", "rho0", "t0"]);
    }
}
