//! HydraulicMuscleArm as an FMI model: parameters → plant, equilibrium
//! start, integration of one communication step, outputs. The physics is
//! `hydraulics`; the integrators are `ode`.

use crate::variables::*;
use fmi2_plant::sensors::{Resolution, Sensor, Sensors};
use fmi2_plant::{Continuous, ContinuousPlant};
use fmi2_slave::{ModelError, ModelInfo, Values};
use hydraulics::arm::{self as plant, Driven, HydraulicArm, PlantParameters, Ports, State};
use mckibben::ALPHA_NEUTRAL;
use ode::{IntegrationError, Limits, Tolerance};
use parameters::Declared;
use std::borrow::Cow;
use std::f64::consts::PI;

/// Scales of the states for the absolute tolerance: θ, ω, p_m, x_v, V_in,
/// F_h.
const NOMINAL: State = [1.0, 1.0, 1e5, 1.0, 1e-4, 10.0];
/// The most substeps a fixed-step solver takes in one doStep, so that every
/// call returns in bounded time (1e5 RODAS substeps take about 0.2 s).
const MAX_FIXED_SUBSTEPS: f64 = 1e5;
/// First step proposal of the adaptive integrators.
const H_START: f64 = 1e-4;

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "HydraulicMuscleArm",
        "One-degree-of-freedom arm lifting 4.54 kg with six parallel oil-hydraulic McKibben muscles and one \
         servovalve (Meller et al. 2018); states theta, omega, p_m, x_v",
        &VARIABLES,
        UNITS,
    )
};

fn parameters(v: &Values) -> PlantParameters {
    // Every name is declared (a test checks it), so the lookup cannot fail.
    PlantParameters::from_lookup(INFO.lookup(v)).expect("the plant declares every parameter of the physics")
}

/// The plant: the arm's ODE on the layer's continuous-plant adapter.
pub type Plant = Continuous<Arm, { plant::N }>;

/// The arm's part of the plant (see [`ContinuousPlant`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Arm;

/// The arm with the supply of the input `p_supply` when `use_p_supply` is
/// on (the valve's flows and the start's holding-pressure check see it).
/// Borrowed while the switch is off: no copy on the step's path.
fn supplied<'a>(arm: &'a HydraulicArm, v: &Values) -> Cow<'a, HydraulicArm> {
    if v.boolean(USE_P_SUPPLY) { Cow::Owned(arm.with_supply(v.real(P_SUPPLY))) } else { Cow::Borrowed(arm) }
}

fn write_outputs(arm: &HydraulicArm, y: &State, v: &mut Values) {
    let o = supplied(arm, v).observe(y);
    let q = 2.0 * PI / v.integer(ENC_COUNTS) as f64;
    v.set_real(THETA, y[plant::THETA]);
    v.set_real(THETA_ENC, (y[plant::THETA] / q).round() * q);
    v.set_real(OMEGA, y[plant::OMEGA]);
    v.set_real(P_M, y[plant::P_M]);
    v.set_real(Q_V, o.q_v);
    v.set_real(X_V, y[plant::X_V]);
    v.set_real(V_M, o.volume);
    v.set_real(F_M, o.force);
    v.set_real(V_IN, y[plant::V_IN]);
}

impl ContinuousPlant<{ plant::N }> for Arm {
    type Physics = HydraulicArm;
    const INFO: &'static ModelInfo = &INFO;
    const NOMINAL: State = NOMINAL;
    const H_START: f64 = H_START;
    const STATE_NAMES: [&'static str; plant::N] = ["theta", "omega", "p_m", "x_v", "V_in", "F_h"];
    const ADVICE: &'static str = "; try a shorter communication step or another solver";

    fn rtol(v: &Values) -> f64 {
        v.real(RTOL)
    }

    fn derive(v: &Values) -> HydraulicArm {
        let ports = if v.integer(LOAD) == LOAD_PORTS_CONNECTED { Ports::Connected } else { Ports::Muscles };
        HydraulicArm::new(&parameters(v)).with_ports(ports)
    }

    fn validate(v: &Values) -> Result<(), ModelError> {
        let p = parameters(v);
        p.check()?;
        if !(p.geometry.alpha0 > 0.0 && p.geometry.alpha0 < ALPHA_NEUTRAL) {
            return Err(ModelError::parameter("alpha0", p.geometry.alpha0, "must lie in (0, 54.7356 deg) = (0, 0.955317 rad)"));
        }
        let (p_s, p_t, p_floor) = (p.valve.p_s, p.valve.p_t, p.p_floor);
        if p_t >= p_s {
            return Err(ModelError::parameter("p_t", p_t, &format!("must be below p_s = {p_s}")));
        }
        if p_floor >= p_t {
            return Err(ModelError::parameter("p_floor", p_floor, &format!("must be below p_t = {p_t}")));
        }
        let (lo, start, hi) = (p.geometry.theta0, v.real(THETA_START), p.theta_max);
        if !(lo < start && start < hi) {
            return Err(ModelError::parameter(
                "theta_start",
                start,
                &format!("must lie strictly between theta0 = {lo} and theta_max = {hi}"),
            ));
        }
        let arm = HydraulicArm::new(&p);
        let p_hold = arm.holding_pressure(start);
        if p_hold.is_nan() || p_hold >= p_s {
            return Err(ModelError::parameter(
                "m_load",
                p.m_load,
                &format!(
                    "the muscles cannot hold it at theta_start = {start} rad: holding pressure {p_hold} Pa is not below p_s = {p_s} Pa"
                ),
            ));
        }
        Ok(())
    }

    /// At rest under the load the input `tau_load` holds when
    /// initialization ends. (Inputs change during a run, so this is checked
    /// here and not in `validate`, which also judges restored states.)
    fn start(arm: &HydraulicArm, v: &Values) -> Result<State, ModelError> {
        let arm = &supplied(arm, v);
        let (start, tau_load) = (v.real(THETA_START), v.real(TAU_LOAD));
        let p_hold = arm.holding_pressure_under(start, tau_load);
        let p_s = arm.supply();
        if p_hold.is_nan() || p_hold >= p_s {
            return Err(ModelError::Error(format!(
                "input `tau_load` = {tau_load} N.m: the muscles cannot hold the arm at theta_start = {start} rad under it: \
                 holding pressure {p_hold} Pa is not below p_s = {p_s} Pa"
            )));
        }
        if p_hold < 0.0 {
            // Muscles only pull: a load that lifts more than gravity pulls
            // down leaves no state of rest.
            return Err(ModelError::Error(format!(
                "input `tau_load` = {tau_load} N.m lifts the arm harder than gravity at theta_start = {start} rad: \
                 the muscles cannot hold it (they only pull)"
            )));
        }
        Ok(arm.equilibrium_under(start, tau_load))
    }

    /// Without friction F_h stays zero (the ideal muscle, stepped exactly as
    /// before the friction existed).
    fn idle(arm: &HydraulicArm) -> [bool; plant::N] {
        let mut idle = [false; plant::N];
        idle[plant::F_H] = !arm.has_friction();
        idle
    }

    fn refuse_step(v: &Values, h: f64) -> Result<(), ModelError> {
        let substeps = ((h / v.real(H_FIXED)) * (1.0 - 1e-12)).ceil().max(1.0);
        let fixed = matches!(v.integer(SOLVER), SOLVER_RK4_FIXED | SOLVER_RODAS4_FIXED);
        if fixed && substeps > MAX_FIXED_SUBSTEPS {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s needs {substeps:e} substeps of h_fixed = {} s; at most {MAX_FIXED_SUBSTEPS:e} per step \
                 (shorter communication steps, a larger h_fixed or an adaptive solver)",
                v.real(H_FIXED)
            )));
        }
        Ok(())
    }

    fn integrate(
        arm: &HydraulicArm,
        v: &Values,
        y: &mut State,
        h: f64,
        h_next: &mut f64,
        tolerance: &Tolerance<{ plant::N }>,
    ) -> Result<(), IntegrationError> {
        let sys = Driven { arm: &supplied(arm, v), u: v.real(U_V), tau_load: v.real(TAU_LOAD) };
        let substeps = ((h / v.real(H_FIXED)) * (1.0 - 1e-12)).ceil().max(1.0) as u32;
        match v.integer(SOLVER) {
            SOLVER_RODAS4 => ode::rodas4(&sys, y, h, h_next, tolerance, Limits::default()),
            SOLVER_RK4_FIXED => ode::rk4(&sys, y, h, substeps),
            SOLVER_RODAS4_FIXED => ode::rodas4_fixed(&sys, y, h, substeps),
            _ => ode::dopri5(&sys, y, h, h_next, tolerance, Limits::default()),
        }
        .map(|_| ())
    }

    fn write_outputs(arm: &HydraulicArm, y: &State, v: &mut Values) {
        write_outputs(arm, y, v);
    }

    const SENSORS: Option<Sensors> = Some(Sensors {
        on: SENSOR_NOISE,
        seed: NOISE_SEED,
        list: &[
            Sensor { output: THETA_ENC, source: THETA, sd: SD_THETA_ENC, resolution: Resolution::Counts(ENC_COUNTS) },
            Sensor { output: P_M, source: P_M, sd: SD_P_M, resolution: Resolution::Step(RES_P_M) },
        ],
    });
}
