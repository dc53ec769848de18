//! The interface of HydraulicMuscleArm: the one declaration from which value
//! references, modelDescription.xml and the documentation come. Names are a
//! contract. The physical parameters are the tables of `mckibben` (the
//! geometry) and `hydraulics` (the rest), their defaults the set M-CAL
//! (see docs/meller2018.md for their sources); the FMU adds its inputs,
//! outputs and the parameters of its integration and sensors.

use fmi2_plant::{sensors, supply};
use fmi2_slave::units::display;
use fmi2_slave::{Declaration, Unit, Variable, Vr, si};
use hydraulics::PlantParameters;
use hydraulics::servovalve::{C_V_DISPLAY, C_V_UNIT as C_V_UNIT_NAME};
use mckibben::MuscleArmGeometry;
use parameters::{Choice, Choices, Declared, Parameter};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
/// The valve flow coefficient's unit (see `hydraulics::servovalve`).
const C_V_UNIT: Unit = Unit { name: C_V_UNIT_NAME, base: None, display: &[display(C_V_DISPLAY.0, C_V_DISPLAY.1)] };

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    si::V,
    si::RAD,
    si::RAD_PER_S,
    si::PA,
    si::M3_PER_S,
    si::M3,
    si::N,
    si::M,
    si::M2,
    si::KG,
    si::M_PER_S2,
    si::N_M_S_PER_RAD,
    si::N_M,
    si::N_M_PER_RAD,
    C_V_UNIT,
    si::S,
    si::M3_PER_S_PA,
    si::ONE,
];

pub const U_V: Vr = 0;
pub const THETA: Vr = 1;
pub const THETA_ENC: Vr = 2;
pub const OMEGA: Vr = 3;
pub const P_M: Vr = 4;
pub const Q_V: Vr = 5;
pub const X_V: Vr = 6;
pub const V_M: Vr = 7;
pub const F_M: Vr = 8;
pub const V_IN: Vr = 9;
/// The first physical parameter: the geometry, then the plant's own.
pub const FIRST_PHYSICS: Vr = 10;
/// The plant's parameters declared before the FMU's own, and those added
/// after them (the friction; value references are never renumbered).
const PHYSICS: (&[Parameter<PlantParameters>], &[Parameter<PlantParameters>]) =
    parameters::split(PlantParameters::PARAMETERS, "hysteresis");
pub const ENC_COUNTS: Vr = FIRST_PHYSICS + (MuscleArmGeometry::PARAMETERS.len() + PHYSICS.0.len()) as Vr;
pub const THETA_START: Vr = ENC_COUNTS + 1;
pub const SOLVER: Vr = ENC_COUNTS + 2;
pub const RTOL: Vr = ENC_COUNTS + 3;
pub const H_FIXED: Vr = ENC_COUNTS + 4;
pub const LOAD: Vr = ENC_COUNTS + 5;
/// Added after the parameters (value references are never renumbered).
pub const TAU_LOAD: Vr = LOAD + 1;
/// The integrators of `solver`.
pub const SOLVERS: Choices = Choices {
    type_name: "Integrator",
    description: "The plant's integrator",
    items: &[
        Choice { value: 1, name: "dopri5", label: "Dormand-Prince 5(4), adaptive" },
        Choice { value: 2, name: "rodas", label: "Rosenbrock RODAS 4(3), adaptive" },
        Choice { value: 3, name: "rk4_fixed", label: "RK4, fixed step" },
        Choice { value: 4, name: "rodas_fixed", label: "RODAS, fixed step (real time)" },
    ],
};
/// What the valve feeds (`load`).
pub const LOADS: Choices = Choices {
    type_name: "ValveLoad",
    description: "What the servovalve feeds",
    items: &[
        Choice { value: 0, name: "muscles", label: "the muscles (the arm)" },
        Choice { value: 1, name: "ports_connected", label: "ports A and B connected (no-load flow test)" },
    ],
};
pub const SENSOR_NOISE: Vr = TAU_LOAD + 1;
pub const NOISE_SEED: Vr = TAU_LOAD + 2;
pub const SD_THETA_ENC: Vr = TAU_LOAD + 3;
pub const SD_P_M: Vr = TAU_LOAD + 4;
pub const RES_P_M: Vr = TAU_LOAD + 5;
pub const HYSTERESIS: Vr = RES_P_M + 1;
pub const P_SUPPLY: Vr = HYSTERESIS + PHYSICS.1.len() as Vr;
pub const USE_P_SUPPLY: Vr = P_SUPPLY + 1;
pub const COUNT: usize = USE_P_SUPPLY as usize + 1;

/// Values of `load`: what the valve's port A feeds.
pub const LOAD_MUSCLES: i32 = 0;
pub const LOAD_PORTS_CONNECTED: i32 = 1;

/// Values of `solver`.
pub const SOLVER_DOPRI5: i32 = 1;
pub const SOLVER_RODAS4: i32 = 2;
pub const SOLVER_RK4_FIXED: i32 = 3;
pub const SOLVER_RODAS4_FIXED: i32 = 4;

const fn out(vr: Vr, name: &'static str, unit: &'static str, text: &'static str) -> Variable {
    Variable::real(vr, name).output().unit(unit).describe(text)
}

pub static VARIABLES: [Variable; COUNT] = Declaration::new()
    .variables(&[
    Variable::real(U_V, "u_v")
        .input(0.0)
        .range(-100.0, 100.0)
        .unit("V")
        .describe("Valve command; beyond the valve's input range of +-10 V [M18 4.2] it saturates (clipped); the declared range refuses only what no command source delivers"),
    out(THETA, "theta", "rad", "Arm angle from horizontal, up positive").display("deg"),
    out(THETA_ENC, "theta_enc", "rad", "Arm angle as the encoder reports it (quantised to 2 pi/enc_counts)")
        .display("deg"),
    out(OMEGA, "omega", "rad/s", "Angular velocity of the arm").display("deg/s"),
    out(P_M, "p_m", "Pa", "Gauge pressure common to all muscles (sensor)").display("bar").nominal(1e5),
    out(Q_V, "q_v", "m3/s", "Valve flow into the muscles (positive = filling)").display("L/min").nominal(1e-4),
    out(X_V, "x_v", "V", "Spool position as an equivalent voltage"),
    out(V_M, "V_m", "m3", "Total volume of the muscles").display("ml").nominal(1e-4),
    out(F_M, "F_m", "N", "Total muscle tension"),
    out(V_IN, "V_in", "m3", "Oil volume delivered through the valve since initialization (integral of q_v)")
        .display("ml")
        .nominal(1e-4),
    ])
    .parameters(MuscleArmGeometry::PARAMETERS)
    .parameters(PHYSICS.0)
    .variables(&[
    Variable::integer(ENC_COUNTS, "enc_counts")
        .parameter(10000.0)
        .range(1.0, 1e9)
        .describe("Encoder counts per revolution (2500 CPR decoded x4)")
        .source("[M18 p.5], [ASSUMED x4]"),
    Variable::real(THETA_START, "theta_start")
        .parameter(-10.0 * DEG)
        .unit("rad")
        .describe("Start angle: the arm starts at rest in static equilibrium there")
        .range(-90.0 * DEG, 90.0 * DEG)
        .display("deg"),
    Variable::enumeration(SOLVER, "solver", &SOLVERS)
        .parameter(1.0)
        .describe(
            "Integrator: 1 = Dormand-Prince 5(4) adaptive, 2 = Rosenbrock RODAS 4(3) adaptive (stiff sets such as \
             M-STIFF), 3 = RK4 fixed step, 4 = RODAS fixed step (real time)",
        ),
    Variable::real(RTOL, "rtol")
        .parameter(1e-8)
        .range(1e-14, 1e-2)
        .unit("1")
        .describe("Relative tolerance of the adaptive integrators (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1 V, 0.1 L); a smaller tolerance from fmi2SetupExperiment wins"),
    Variable::real(H_FIXED, "h_fixed")
        .parameter(2.5e-4)
        .unit("s")
        .describe("Largest substep of the fixed-step integrators")
        .range(1e-7, 1.0)
        .display("ms"),
    Variable::enumeration(LOAD, "load", &LOADS)
        .parameter(0.0)
        .describe(
            "What the valve feeds: 0 = the muscles (the arm), 1 = ports A and B connected, the muscles shut off \
             (the no-load flow test of [M18 4.2]; the arm holds still and q_v is the flow from A to B)",
        )
        .source("[M18 4.2]"),
    ])
    .variables(&[Variable::real(TAU_LOAD, "tau_load")
        .input(0.0)
        .range(-1e4, 1e4)
        .unit("N.m")
        .describe(
            "External torque on the joint, positive lifting the arm (a disturbance; 0 by default). Set before \
             initialization ends, the arm starts at rest under it",
        )])
    .variables(&[
        sensors::switch(
            SENSOR_NOISE,
            "Sensor noise and resolution on the measured outputs theta_enc and p_m (true: on); theta and the other outputs \
             stay the true state",
        ),
        sensors::seed(NOISE_SEED),
        Variable::real(SD_THETA_ENC, "sd_theta_enc")
            .parameter(0.0)
            .range(0.0, 1.0)
            .unit("rad")
            .display("deg")
            .describe("Standard deviation of the encoder's noise before its counts (an incremental encoder has none: 0)")
            .source("[ASSUMED]"),
        Variable::real(SD_P_M, "sd_p_m")
            .parameter(1e3)
            .range(0.0, 1e7)
            .unit("Pa")
            .display("bar")
            .describe("Standard deviation of the pressure sensor's noise")
            .source("[ASSUMED] 0.1 % of a 10 bar transducer"),
        Variable::real(RES_P_M, "res_p_m")
            .parameter(244.0)
            .range(0.0, 1e7)
            .unit("Pa")
            .display("bar")
            .describe("Resolution of the pressure reading (0: none)")
            .source("[ASSUMED] 12 bits over 10 bar"),
    ])
    .parameters(PHYSICS.1)
    .variables(&supply::variables(P_SUPPLY, PlantParameters::M_CAL.valve.p_s, 1e3, 1e8))
    .done();
