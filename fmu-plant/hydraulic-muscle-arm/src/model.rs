//! HydraulicMuscleArm as an FMI model: parameters → plant, equilibrium
//! start, integration of one communication step, outputs. The physics is
//! `hydraulics`; the integrators are `ode`.

use crate::variables::*;
use fmi2_slave::{Experiment, Integration, Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values};
use hydraulics::arm::{self as plant, Driven, HydraulicArm, PlantParameters, Ports, State};
use mckibben::ALPHA_NEUTRAL;
use ode::{IntegrationError, Limits, Tolerance};
use std::f64::consts::PI;
use std::path::Path;

/// Scales of the states for the absolute tolerance: θ, ω, p_m, x_v, V_in.
const NOMINAL: State = [1.0, 1.0, 1e5, 1.0, 1e-4];
/// The most substeps a fixed-step solver takes in one doStep, so that every
/// call returns in bounded time (1e5 RODAS substeps take about 0.2 s).
const MAX_FIXED_SUBSTEPS: f64 = 1e5;
/// First step proposal of the adaptive integrators.
const H_START: f64 = 1e-4;

pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "HydraulicMuscleArm",
    description: "One-degree-of-freedom arm lifting 4.54 kg with six parallel oil-hydraulic McKibben muscles and one \
                  servovalve (Meller et al. 2018); states theta, omega, p_m, x_v",
    author: "McKibben muscle FMUs",
    copyright: "Copyright (c) 2026 the McKibben muscle FMUs authors",
    license: concat!(env!("CARGO_PKG_LICENSE"), " (the texts: documentation/licenses/ of this FMU)"),
    variables: &VARIABLES,
    units: UNITS,
    default_start_time: 0.0,
    default_stop_time: 10.0,
    default_step_size: 1e-3,
    can_interpolate_inputs: false,
    outputs_depend_on_inputs: false,
};

fn parameters(v: &Values) -> PlantParameters {
    // Every name is declared (a test checks it), so the lookup cannot fail.
    PlantParameters::from_lookup(INFO.lookup(v)).expect("the plant declares every parameter of the physics")
}

#[derive(Clone, Debug, PartialEq)]
pub struct Plant {
    y: State,
    /// Step proposal of the adaptive integrators, carried between steps.
    h: f64,
    /// Derived from the parameters at initialization and after a restore.
    arm: Option<HydraulicArm>,
    tolerance: Tolerance<{ plant::N }>,
    master_tolerance: Option<f64>,
}

impl Default for Plant {
    fn default() -> Self {
        Plant {
            y: [0.0; plant::N],
            h: H_START,
            arm: None,
            tolerance: Tolerance { rtol: 1e-8, atol: NOMINAL },
            master_tolerance: None,
        }
    }
}

impl Plant {
    fn derive(&mut self, v: &Values) {
        let ports = if v.integer(LOAD) == LOAD_PORTS_CONNECTED { Ports::Connected } else { Ports::Muscles };
        self.arm = Some(HydraulicArm::new(&parameters(v)).with_ports(ports));
        let rtol = self.master_tolerance.map_or(v.real(RTOL), |t| t.min(v.real(RTOL)));
        let mut atol = NOMINAL;
        for a in &mut atol {
            *a *= rtol;
        }
        self.tolerance = Tolerance { rtol, atol };
    }

    fn write_outputs(&self, v: &mut Values) {
        let Some(arm) = &self.arm else { return };
        let y = &self.y;
        let o = arm.observe(y);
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

    fn start(&mut self, v: &mut Values) {
        self.derive(v);
        if let Some(arm) = &self.arm {
            self.y = arm.equilibrium(v.real(THETA_START));
        }
        self.h = H_START;
        self.write_outputs(v);
    }
}

fn positive(v: &Values, checks: &[(u32, &str)]) -> Result<(), ModelError> {
    for &(vr, name) in checks {
        if v.real(vr).is_nan() || v.real(vr) <= 0.0 {
            return Err(ModelError::parameter(name, v.real(vr), "must be > 0"));
        }
    }
    Ok(())
}

impl Model for Plant {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }

    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Plant::default()
    }

    fn validate(&self, v: &Values) -> Result<(), ModelError> {
        positive(
            v,
            &[
                (L0, "l0"),
                (R0, "r0"),
                (R, "R"),
                (L, "L"),
                (M_LOAD, "m_load"),
                (G, "g"),
                (W_EPS, "w_eps"),
                (P_S, "p_s"),
                (C_V, "c_v"),
                (TAU_V, "tau_v"),
                (Q_SAT, "q_sat"),
                (BETA_E, "beta_e"),
                (V_H, "V_h"),
                (DP_REG, "dp_reg"),
            ],
        )?;
        let alpha0 = v.real(ALPHA0);
        if !(alpha0 > 0.0 && alpha0 < ALPHA_NEUTRAL) {
            return Err(ModelError::parameter("alpha0", alpha0, "must lie in (0, 54.7356 deg) = (0, 0.955317 rad)"));
        }
        let (p_s, p_t, p_floor) = (v.real(P_S), v.real(P_T), v.real(P_FLOOR));
        if p_t >= p_s {
            return Err(ModelError::parameter("p_t", p_t, &format!("must be below p_s = {p_s}")));
        }
        if p_floor >= p_t {
            return Err(ModelError::parameter("p_floor", p_floor, &format!("must be below p_t = {p_t}")));
        }
        let (lo, start, hi) = (v.real(THETA0), v.real(THETA_START), v.real(THETA_MAX));
        if !(lo < start && start < hi) {
            return Err(ModelError::parameter(
                "theta_start",
                start,
                &format!("must lie strictly between theta0 = {lo} and theta_max = {hi}"),
            ));
        }
        let arm = HydraulicArm::new(&parameters(v));
        let p_hold = arm.holding_pressure(start);
        if p_hold.is_nan() || p_hold >= p_s {
            return Err(ModelError::parameter(
                "m_load",
                v.real(M_LOAD),
                &format!(
                    "the muscles cannot hold it at theta_start = {start} rad: holding pressure {p_hold} Pa is not below p_s = {p_s} Pa"
                ),
            ));
        }
        Ok(())
    }

    fn update_initial(&mut self, v: &mut Values, _time: f64) {
        self.start(v);
    }

    fn initialize(&mut self, v: &mut Values, experiment: &Experiment) -> Result<(), ModelError> {
        self.master_tolerance = experiment.tolerance;
        self.start(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let Some(arm) = &self.arm else {
            return Err(ModelError::Error("plant stepped before initialization".into()));
        };
        let sys = Driven { arm, u: v.real(U_V) };
        let (mut y, mut h_next) = (self.y, self.h);
        let substeps = ((h / v.real(H_FIXED)) * (1.0 - 1e-12)).ceil().max(1.0);
        let fixed = matches!(v.integer(SOLVER), SOLVER_RK4_FIXED | SOLVER_RODAS4_FIXED);
        if fixed && substeps > MAX_FIXED_SUBSTEPS {
            return Err(ModelError::Discard(format!(
                "the step of h = {h} s needs {substeps:e} substeps of h_fixed = {} s; at most {MAX_FIXED_SUBSTEPS:e} per step \
                 (shorter communication steps, a larger h_fixed or an adaptive solver)",
                v.real(H_FIXED)
            )));
        }
        let n_fixed = || substeps as u32;
        let result = match v.integer(SOLVER) {
            SOLVER_RODAS4 => ode::rodas4(&sys, &mut y, h, &mut h_next, &self.tolerance, Limits::default()),
            SOLVER_RK4_FIXED => ode::rk4(&sys, &mut y, h, n_fixed()),
            SOLVER_RODAS4_FIXED => ode::rodas4_fixed(&sys, &mut y, h, n_fixed()),
            _ => ode::dopri5(&sys, &mut y, h, &mut h_next, &self.tolerance, Limits::default()),
        };
        match result {
            Ok(_) => {
                self.y = y;
                self.h = h_next;
                self.write_outputs(v);
                Ok(())
            }
            // The state stays at the start of the step, so the master can retry.
            Err(e @ (IntegrationError::TooManySteps { .. } | IntegrationError::StepTooSmall { .. })) => {
                Err(ModelError::Discard(format!("{e}; try a shorter communication step or another solver")))
            }
            Err(e) => Err(ModelError::Discard(format!("{e}"))),
        }
    }

    fn save(&self, w: &mut StateWriter<'_>) {
        Integration { y: self.y, h: self.h, master_tolerance: self.master_tolerance }.save(w);
    }

    fn restore(&mut self, r: &mut StateReader<'_>, v: &Values, restored: Restored) -> Result<(), SnapshotError> {
        const NAMES: [&str; plant::N] = ["theta", "omega", "p_m", "x_v", "V_in"];
        let i = Integration::read(r, &NAMES, restored.initialized)?;
        (self.y, self.h, self.master_tolerance) = (i.y, i.h, i.master_tolerance);
        if !restored.initialized {
            return Ok(()); // initialization sets all of it again
        }
        self.derive(v);
        Ok(())
    }
}
