//! The interface of PneumaticMusclePair: the one declaration from which
//! value references, modelDescription.xml and the documentation come. Names
//! are a contract. The physical parameters are the table of `muscle-pair`,
//! their defaults the set P-CAL (see docs/takosoglu2020.md for their
//! sources); the FMU adds its inputs, outputs, start and tolerance.

use fmi2_plant::{sensors, supply};
use fmi2_slave::units::display;
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use muscle_pair::PairParameters;
use parameters::{Declared, Parameter, split};

/// Sonic conductance (ISO 6358), shown in the catalogues' L/(s bar).
pub const CONDUCTANCE: Unit = Unit::new("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0, 0, 0], &[display("L/(s.bar)", 1e8)]);

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::V,
    si::PA,
    si::RAD,
    si::RAD_PER_S,
    si::ONE,
    si::N,
    si::KG_PER_S,
    si::M,
    si::M2,
    si::N_PER_M,
    si::M3,
    si::KG_M2,
    si::N_M_S_PER_RAD,
    CONDUCTANCE,
    si::S,
    si::J_PER_KG_K,
    si::K,
    si::N_M,
];

pub const U: Vr = 0;
pub const P1_CMD: Vr = 1;
pub const P2_CMD: Vr = 2;
pub const PHI: Vr = 3;
pub const PHI_M: Vr = 4;
pub const OMEGA: Vr = 5;
pub const P1: Vr = 6;
pub const P2: Vr = 7;
pub const S: Vr = 8;
pub const F1: Vr = 9;
pub const F2: Vr = 10;
pub const MDOT1: Vr = 11;
pub const MDOT2: Vr = 12;
/// The first physical parameter.
pub const FIRST_PHYSICS: Vr = 13;
pub const U_START: Vr = FIRST_PHYSICS + BEFORE_VALVE.len() as Vr;
pub const VALVE: Vr = U_START + 1;
pub const TAU_F: Vr = VALVE + parameters::position(FROM_VALVE, "tau_f") as Vr;
pub const V_LINE: Vr = VALVE + parameters::position(FROM_VALVE, "V_line") as Vr;
pub const G_V: Vr = VALVE + parameters::position(FROM_VALVE, "g_v") as Vr;
pub const P_START: Vr = VALVE + FROM_VALVE.len() as Vr;
pub const RTOL: Vr = P_START + 1;
/// Added after the parameters (value references are never renumbered).
pub const TAU_LOAD: Vr = RTOL + 1;
pub const SENSOR_NOISE: Vr = TAU_LOAD + 1;
pub const NOISE_SEED: Vr = TAU_LOAD + 2;
pub const SD_PHI_M: Vr = TAU_LOAD + 3;
pub const RES_PHI_M: Vr = TAU_LOAD + 4;
pub const HYSTERESIS: Vr = RES_PHI_M + 1;
pub const P_SUPPLY: Vr = HYSTERESIS + FRICTION.len() as Vr;
pub const USE_P_SUPPLY: Vr = P_SUPPLY + 1;
pub const COUNT: usize = USE_P_SUPPLY as usize + 1;

/// The pair's table around `u_start`, which the FMU numbered before the
/// valve mode and the elements added with it, and the friction, added
/// after the FMU's own parameters.
const BEFORE_VALVE: &[Parameter<PairParameters>] = split(PairParameters::PARAMETERS, "valve").0;
const FROM_VALVE: &[Parameter<PairParameters>] = split(split(PairParameters::PARAMETERS, "valve").1, "hysteresis").0;
const FRICTION: &[Parameter<PairParameters>] = split(PairParameters::PARAMETERS, "hysteresis").1;

/// Values of `valve`.
pub const VALVE_MPYE: i32 = 1;
pub const VALVE_REGULATORS: i32 = 2;

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

pub static VARIABLES: [Variable; COUNT] = Declaration::new()
    .variables(&[
    Variable::real(U, "u")
        .input(5.0)
        .range(-100.0, 100.0)
        .unit("V")
        .describe("Valve voltage (valve = 1); 5 V closes every way, below 5 V muscle 1 fills; clipped to the valve's 0..10 V (the declared range refuses only what no command source delivers)"),
    Variable::real(P1_CMD, "p1_cmd")
        .input(2.5e5)
        .range(-1e7, 1e7)
        .unit("Pa")
        .display("bar")
        .nominal(1e5)
        .describe("Gauge pressure command of muscle 1's regulator (valve = 2; ignored otherwise); clipped to 0..p_s"),
    Variable::real(P2_CMD, "p2_cmd")
        .input(2.5e5)
        .range(-1e7, 1e7)
        .unit("Pa")
        .display("bar")
        .nominal(1e5)
        .describe("Gauge pressure command of muscle 2's regulator (valve = 2; ignored otherwise); clipped to 0..p_s"),
    out(PHI, "phi", "rad", "Arm angle, positive when muscle 1 contracts").display("deg"),
    out(PHI_M, "phi_m", "rad", "Arm angle as the angle sensor reports it (after its filter; phi when tau_f = 0)").display("deg"),
    out(OMEGA, "omega", "rad/s", "Angular velocity of the arm").display("deg/s"),
    out(P1, "p1", "Pa", "Gauge pressure in muscle 1 (on valve port 2)").display("bar").nominal(1e5),
    out(P2, "p2", "Pa", "Gauge pressure in muscle 2 (on valve port 4)").display("bar").nominal(1e5),
    out(S, "s", "1", "Normalised spool position: -1 at 0 V, 0 at 5 V, 1 at 10 V (0 with valve = 2)"),
    out(F1, "F1", "N", "Pulling force of muscle 1"),
    out(F2, "F2", "N", "Pulling force of muscle 2"),
    out(MDOT1, "mdot1", "kg/s", "Net mass flow into muscle 1").display("g/s").nominal(1e-3),
    out(MDOT2, "mdot2", "kg/s", "Net mass flow into muscle 2").display("g/s").nominal(1e-3),
    ])
    .parameters(BEFORE_VALVE)
    .variables(&[
    Variable::real(U_START, "u_start")
        .parameter(5.0)
        .unit("V")
        .describe("Valve voltage the pair rests at when initialization ends (valve = 1)")
        .range(0.0, 10.0),
    ])
    .parameters(FROM_VALVE)
    .variables(&[
    Variable::real(P_START, "p_start")
        .parameter(2.5e5)
        .unit("Pa")
        .describe("Gauge pressure both muscles rest at when initialization ends (valve = 2)")
        .display("bar")
        .nominal(1e5)
        .range(0.0, 5e5),
    Variable::real(RTOL, "rtol")
        .parameter(1e-8)
        .unit("1")
        .range(1e-12, 1e-3)
        .describe(
            "Relative tolerance of the integrator (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1); a smaller tolerance \
             from fmi2SetupExperiment wins",
        ),
    ])
    .variables(&[Variable::real(TAU_LOAD, "tau_load")
        .input(0.0)
        .range(-1e4, 1e4)
        .unit("N.m")
        .describe(
            "External torque on the arm, positive towards positive phi (a disturbance; 0 by default). The pair starts \
             at its rest without it: a load set before initialization ends acts from the first step",
        )])
    .variables(&[
        sensors::switch(
            SENSOR_NOISE,
            "Sensor noise and resolution on the measured outputs (phi_m) (true: on); the true-state outputs stay noise-free",
        ),
        sensors::seed(NOISE_SEED),
        Variable::real(SD_PHI_M, "sd_phi_m")
            .parameter(3.5e-4)
            .range(0.0, 1.0)
            .unit("rad")
            .display("deg")
            .describe("Standard deviation of the angle sensor's noise, after its filter")
            .source("[ASSUMED] 0.02 deg"),
        Variable::real(RES_PHI_M, "res_phi_m")
            .parameter(3.5e-4)
            .range(0.0, 1.0)
            .unit("rad")
            .display("deg")
            .describe("Resolution of the angle reading (0: none)")
            .source("[ASSUMED] 0.02 deg"),
    ])
    .parameters(FRICTION)
    .variables(&supply::variables(P_SUPPLY, PairParameters::P_CAL.valve.p_s, 1e3, 5e5))
    .done();
