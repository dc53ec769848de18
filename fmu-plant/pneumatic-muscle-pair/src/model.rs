//! PneumaticMusclePair as an FMI model: parameters → pair, the state of rest
//! at the start, integration of one communication step, outputs. The
//! physics is `muscle-pair`; the integrator is `ode`'s Dormand–Prince.

use crate::variables::*;
use fmi2_plant::sensors::{Resolution, Sensor, Sensors};
use fmi2_plant::{Continuous, ContinuousPlant};
use fmi2_slave::{ModelError, ModelInfo, Values};
use mckibben::ALPHA_NEUTRAL;
use muscle_pair::pair::{self, N, State};
use muscle_pair::{Command, Driven, MusclePair, PairParameters, Rest, ValveMode, steady_state};
use ode::{IntegrationError, Limits, Tolerance};
use parameters::Declared;
use std::borrow::Cow;

/// Scales of the states for the absolute tolerance: φ, ω, p1, p2, s, the
/// line pressures, the two filter stages, the regulator pressures, the
/// friction.
const NOMINAL: State = [1.0, 1.0, 1e5, 1e5, 1.0, 1e5, 1e5, 1.0, 1.0, 1e5, 1e5, 10.0];
const NAMES: [&str; N] = [
    "phi",
    "omega",
    "p1",
    "p2",
    "s",
    "line pressure 1",
    "line pressure 2",
    "filter stage 1",
    "phi_m",
    "regulator pressure 1",
    "regulator pressure 2",
    "friction H",
];
/// First step proposal of the integrator.
const H_START: f64 = 1e-4;
/// The most integrator steps one doStep may take: about 20 ms of work, so
/// that a call stays well inside the 100 ms a bench proxy waits for it.
/// Any communication step of a moving pair needs far fewer (P-CAL: 2.5 a
/// millisecond; at rest the step size grows without bound).
const LIMITS: Limits = Limits { max_steps: 20_000, h_min: 1e-12 };
/// Smallest switched-on sensor filter and line volume: below them the
/// element is stiffer than an explicit integrator can follow in bounded
/// time (time constants under about 0.1 ms).
const TAU_F_MIN: f64 = 1e-4;
const V_LINE_MIN: f64 = 1e-7;

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "PneumaticMusclePair",
        "Pivot arm driven by an antagonistic pair of pneumatic McKibben muscles (PAM-20-330) through one 5/3 \
         proportional flow valve or two pressure regulators (Takosoglu 2020); states phi, omega, p1, p2, s",
        &VARIABLES,
        UNITS,
    )
};

pub fn parameters(v: &Values) -> PairParameters {
    // Every name is declared (a test checks it) and `valve` is range-checked
    // by the layer, so the lookup cannot fail.
    PairParameters::from_lookup(INFO.lookup(v)).expect("the plant declares every parameter of the physics")
}

fn rest(v: &Values) -> Rest {
    match v.integer(VALVE) {
        VALVE_REGULATORS => Rest::Regulators { p_gauge: v.real(P_START) },
        _ => Rest::Valve { u: v.real(U_START) },
    }
}

/// The plant: the pair's ODE on the layer's continuous-plant adapter.
pub type Plant = Continuous<Pair, N>;

/// The pair's part of the plant (see [`ContinuousPlant`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Pair;

/// The pair with the supply of the input `p_supply` when `use_p_supply`
/// is on (valve, regulators and the state of rest at the start see it).
/// Borrowed while the switch is off: no copy on the step's path.
fn supplied<'a>(pair: &'a MusclePair, v: &Values) -> Cow<'a, MusclePair> {
    if v.boolean(USE_P_SUPPLY) { Cow::Owned(pair.with_supply(v.real(P_SUPPLY))) } else { Cow::Borrowed(pair) }
}

fn start_error(v: &Values, why: &str) -> ModelError {
    match v.integer(VALVE) {
        VALVE_REGULATORS => ModelError::parameter("p_start", v.real(P_START), &format!("no state of rest: {why}")),
        _ => ModelError::parameter("u_start", v.real(U_START), &format!("no state of rest: {why}")),
    }
}

/// A switched element: 0 (off) or at least `min`.
fn off_or_at_least(v: &Values, vr: u32, name: &str, min: f64, what: &str) -> Result<(), ModelError> {
    let x = v.real(vr);
    if x != 0.0 && x < min {
        return Err(ModelError::parameter(name, x, &format!("must be 0 ({what} off) or at least {min:e}")));
    }
    Ok(())
}

impl ContinuousPlant<N> for Pair {
    type Physics = MusclePair;
    const INFO: &'static ModelInfo = &INFO;
    const NOMINAL: State = NOMINAL;
    const H_START: f64 = H_START;
    const STATE_NAMES: [&'static str; N] = NAMES;
    const ADVICE: &'static str = "; try a shorter communication step, a larger rtol or less stiff parameters";

    /// Without friction H stays zero (the ideal muscles, stepped exactly as
    /// before the friction existed).
    fn idle(pair: &MusclePair) -> [bool; N] {
        let mut idle = [false; N];
        idle[pair::H] = !pair.has_friction();
        idle
    }

    fn rtol(v: &Values) -> f64 {
        v.real(RTOL)
    }

    fn derive(v: &Values) -> MusclePair {
        MusclePair::new(&parameters(v))
    }

    fn validate(v: &Values) -> Result<(), ModelError> {
        let p = parameters(v);
        p.check()?;
        let m = &p.muscle;
        if !(m.alpha0 > 0.0 && m.alpha0 < ALPHA_NEUTRAL) {
            return Err(ModelError::parameter("alpha0", m.alpha0, "must lie in (0, 54.7356 deg) = (0, 0.955317 rad)"));
        }
        if m.l_n > m.l_max {
            return Err(ModelError::parameter("L_n", m.l_n, &format!("must not exceed L_max = {}", m.l_max)));
        }
        off_or_at_least(v, TAU_F, "tau_f", TAU_F_MIN, "sensor filter")?;
        off_or_at_least(v, V_LINE, "V_line", V_LINE_MIN, "line")?;
        // Each muscle must stay where its force grows with its length (so
        // that the torque balance is unique) and longer than a tenth of L_max.
        let shortest = (0.1 * m.l_max).max(m.l_max * (1.0 - 1.0 / m.k));
        if p.l_c - p.r_a <= shortest {
            return Err(ModelError::parameter(
                "r_a",
                p.r_a,
                &format!("l_c - r_a = {} m must exceed {shortest} m = max(0.1 L_max, L_max (1 - 1/k_tl))", p.l_c - p.r_a),
            ));
        }
        let longest = m.law().volume_limit();
        if p.l_c + p.r_a >= longest {
            return Err(ModelError::parameter(
                "r_a",
                p.r_a,
                &format!("l_c + r_a = {} m must stay below {longest} m, where the braid's volume vanishes", p.l_c + p.r_a),
            ));
        }
        if p.mode == ValveMode::Regulators && v.real(P_START) > p.valve.p_s {
            return Err(ModelError::parameter("p_start", v.real(P_START), &format!("must not exceed p_s = {}", p.valve.p_s)));
        }
        steady_state(&MusclePair::new(&p), rest(v)).map_err(|e| start_error(v, &e))?;
        Ok(())
    }

    /// The state of rest, from parameters that passed `validate`.
    fn start(pair: &MusclePair, v: &Values) -> Result<State, ModelError> {
        steady_state(&supplied(pair, v), rest(v)).map_err(|e| start_error(v, &e))
    }

    fn integrate(
        pair: &MusclePair,
        v: &Values,
        y: &mut State,
        h: f64,
        h_next: &mut f64,
        tolerance: &Tolerance<N>,
    ) -> Result<(), IntegrationError> {
        let command = Command { u: v.real(U), p1_cmd: v.real(P1_CMD), p2_cmd: v.real(P2_CMD) };
        let pair = &supplied(pair, v);
        let sys = Driven { pair, setpoint: pair.setpoint(&command), tau_load: v.real(TAU_LOAD) };
        ode::dopri5(&sys, y, h, h_next, tolerance, LIMITS).map(|_| ())
    }

    const SENSORS: Option<Sensors> = Some(Sensors {
        on: SENSOR_NOISE,
        seed: NOISE_SEED,
        list: &[Sensor { output: PHI_M, source: PHI_M, sd: SD_PHI_M, resolution: Resolution::Step(RES_PHI_M) }],
    });

    fn write_outputs(pair: &MusclePair, y: &State, v: &mut Values) {
        let pair = &supplied(pair, v);
        let o = pair.observe(y);
        v.set_real(PHI, y[pair::PHI]);
        v.set_real(PHI_M, o.phi_m);
        v.set_real(OMEGA, y[pair::OMEGA]);
        v.set_real(P1, y[pair::P1] - pair.p_atm);
        v.set_real(P2, y[pair::P2] - pair.p_atm);
        v.set_real(S, y[pair::S]);
        v.set_real(F1, o.f1);
        v.set_real(F2, o.f2);
        v.set_real(MDOT1, o.mdot1);
        v.set_real(MDOT2, o.mdot2);
    }

    fn check_restored(_pair: &MusclePair, y: &State) -> Option<String> {
        for k in [pair::P1, pair::P2, pair::PL1, pair::PL2, pair::PR1, pair::PR2] {
            if y[k] <= 0.0 {
                return Some(format!("state {} = {} Pa is not a positive absolute pressure", NAMES[k], y[k]));
            }
        }
        if y[pair::S].abs() > 1.0 {
            return Some(format!("spool position s = {} lies outside -1..1", y[pair::S]));
        }
        None
    }
}

#[cfg(test)]
mod tests;
