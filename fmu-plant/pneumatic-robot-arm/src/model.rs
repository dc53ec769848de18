//! PneumaticRobotArm as an FMI model: parameters → plant, start at rest,
//! integration of one communication step, outputs. The physics is
//! `pneumatic_robot`; the integrator is `ode`'s Dormand–Prince 5(4).

use crate::variables::*;
use fmi2_plant::sensors::{Resolution, Sensor, Sensors};
use fmi2_plant::{Continuous, ContinuousPlant};
use fmi2_slave::{ModelError, ModelInfo, Values, Vr};
use ode::{IntegrationError, Limits, Tolerance};
use parameters::Declared;
use pneumatic_robot::robot::{self as plant, Driven, Inputs, Robot, RobotParameters, State};
use std::borrow::Cow;
use std::f64::consts::PI;

/// Scales of the states for the absolute tolerance: q, q̇, p (1 bar), s.
const NOMINAL: State = [1.0, 1.0, 1.0, 1.0, 1e5, 1e5, 1e5, 1e5, 1.0, 1.0, 1.0, 1.0, 10.0, 10.0];
/// First step proposal.
const H_START: f64 = 1e-4;
/// Steps of the integrator per doStep at most (about 30 ms of work; a
/// communication step of a few seconds of violent motion), so that every
/// call returns in bounded time, also to a bench proxy waiting on this
/// plant; more gives fmi2Discard.
const MAX_STEPS: u32 = 20_000;
/// The muscle polynomials are checked, and the joints must stay, within
/// this multiple of the stop angle.
const RANGE_FACTOR: f64 = 2.0;

pub static INFO: ModelInfo = ModelInfo {
    ..ModelInfo::new(
        "PneumaticRobotArm",
        "Two-axis planar robot driven by four pneumatic muscles in two antagonistic pairs, each muscle with its own \
         3/3 proportional valve (Hildebrandt et al. 2005); states q, dq, four pressures, four spools",
        &VARIABLES,
        UNITS,
    )
};

fn parameters(v: &Values) -> Result<RobotParameters, ModelError> {
    RobotParameters::from_lookup(INFO.lookup(v)).map_err(ModelError::Error)
}

/// The plant: the robot's ODE on the layer's continuous-plant adapter.
pub type Plant = Continuous<Arm, { plant::N }>;

/// The robot's part of the plant (see [`ContinuousPlant`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Arm;

/// The robot with the supply of the input `p_supply` when `use_p_supply`
/// is on (the valves' flows see it; the muscles' forces do not depend on it).
/// Borrowed while the switch is off: no copy on the step's path.
fn supplied<'a>(robot: &'a Robot, v: &Values) -> Cow<'a, Robot> {
    if v.boolean(USE_P_SUPPLY) { Cow::Owned(robot.with_supply(v.real(P_SUPPLY))) } else { Cow::Borrowed(robot) }
}

/// The robot's physics and whether its joints are clamped.
#[derive(Clone, Debug, PartialEq)]
pub struct Physics {
    pub robot: Robot,
    pub clamped: bool,
}

/// Why a state left the domain where the model holds, if it did.
fn outside(robot: &Robot, y: &State) -> Option<String> {
    let q_lim = RANGE_FACTOR * robot.parameters.stops.q_max;
    for j in 0..2 {
        let q = y[plant::Q + j];
        if q.is_nan() || q.abs() > q_lim {
            return Some(format!(
                "joint {} reached q{} = {q} rad, beyond {RANGE_FACTOR} q_max = {q_lim} rad where the muscle polynomials \
                 were checked (softer stops or larger external torques than the model is set up for)",
                j + 1,
                j + 1
            ));
        }
    }
    for i in 0..4 {
        let p = y[plant::P + i];
        if p.is_nan() || p <= 0.0 {
            return Some(format!("the absolute pressure in muscle {} fell to {p} Pa", i + 1));
        }
    }
    None
}

/// The first of `checks` that is not ≤ its limit, as a parameter error.
fn at_most(v: &Values, checks: &[(Vr, &str, Vr, &str)]) -> Result<(), ModelError> {
    for &(vr, name, limit, limit_name) in checks {
        if v.real(vr) > v.real(limit) {
            return Err(ModelError::parameter(name, v.real(vr), &format!("must not exceed {limit_name} = {}", v.real(limit))));
        }
    }
    Ok(())
}

fn by_name(name: &str) -> Vr {
    INFO.variable(name).map(|v| v.vr).expect("a declared parameter")
}

/// Checks what the ranges cannot: relations between parameters, the
/// muscle polynomials over the joint range, the start.
fn check(v: &Values) -> Result<(), ModelError> {
    at_most(v, &[(by_name("lc1"), "lc1", by_name("l1"), "l1"), (by_name("lc2"), "lc2", by_name("l2"), "l2")])?;
    at_most(v, &[(P_MEAN_START, "p_mean_start", by_name("p_s"), "p_s")])?;
    let par = parameters(v)?;
    let q_max = par.stops.q_max;
    for j in 0..2 {
        let q = v.real(Q_START[j]);
        if q.abs() > q_max {
            return Err(ModelError::parameter(
                ["q1_start", "q2_start"][j],
                q,
                &format!("must lie within the stops, |q| <= q_max = {q_max} rad"),
            ));
        }
    }
    let d = &par.drive;
    let reach = d.pair.r * RANGE_FACTOR * q_max / d.pair.l_n;
    let (lo, hi) = (d.pair.z0 - reach, d.pair.z0 + reach);
    let span = format!(
        "over the contractions z0 -+ {RANGE_FACTOR} r q_max/l_n = [{lo}, {hi}] that the joints can reach (z0 = {}, r = {}, l_n = {}, q_max = {q_max})",
        d.pair.z0, d.pair.r, d.pair.l_n
    );
    let (z, a) = d.muscle.min_area(lo, hi);
    if a.is_nan() || a <= 0.0 {
        return Err(ModelError::parameter("A0", d.muscle.a[0], &format!("the area A(z) = {a} m2 at z = {z} must be positive {span}")));
    }
    let (z, vol) = d.muscle.min_volume(lo, hi);
    if vol.is_nan() || vol <= 0.0 {
        return Err(ModelError::parameter("c0", d.muscle.c[0], &format!("the volume V(z) = {vol} m3 at z = {z} must be positive {span}")));
    }
    if v.boolean(CLAMP) {
        return Ok(()); // every muscle starts at p_mean_start <= p_s
    }
    let robot = Robot::new(&par);
    let q_start = [v.real(Q_START[0]), v.real(Q_START[1])];
    let rest = robot.at_rest(q_start, v.real(P_MEAN_START));
    let gravity = robot.dynamics.gravity(q_start);
    let torque = robot.observe(&rest.state).torque;
    for j in 0..2 {
        let (pa, pb) = (rest.pressures[2 * j], rest.pressures[2 * j + 1]);
        // The pressures follow from the affine force law; a slack muscle
        // (no pull) breaks the balance unless its partner is slack too.
        let balanced = (torque[j] - gravity[j]).abs() <= 1e-9 * (1.0 + gravity[j].abs());
        if !(pa >= 0.0 && pb >= 0.0 && pa <= d.p_s && pb <= d.p_s && balanced) {
            return Err(ModelError::parameter(
                "p_mean_start",
                v.real(P_MEAN_START),
                &format!(
                    "joint {} cannot be held at rest at q = {} rad with this mean: its muscles would need {pa} and {pb} Pa \
                     (gauge), which must lie in [0, p_s = {}], and then pull {} N m against the {} N m of gravity (a slack muscle)",
                    j + 1,
                    q_start[j],
                    d.p_s,
                    torque[j],
                    gravity[j]
                ),
            ));
        }
    }
    Ok(())
}

impl ContinuousPlant<{ plant::N }> for Arm {
    type Physics = Physics;
    const INFO: &'static ModelInfo = &INFO;
    const NOMINAL: State = NOMINAL;
    const H_START: f64 = H_START;
    const STATE_NAMES: [&'static str; plant::N] =
        ["q1", "q2", "dq1", "dq2", "p1", "p2", "p3", "p4", "s1", "s2", "s3", "s4", "friction H1", "friction H2"];
    const ADVICE: &'static str = " (the limit is 20000 steps per doStep); try a shorter communication step or a larger rtol";

    /// Without friction H1 and H2 stay zero (the ideal muscles, stepped
    /// exactly as before the friction existed).
    fn idle(physics: &Physics) -> [bool; plant::N] {
        let mut idle = [false; plant::N];
        let off = !physics.robot.parameters.friction.on;
        idle[plant::FRICTION] = off;
        idle[plant::FRICTION + 1] = off;
        idle
    }

    fn rtol(v: &Values) -> f64 {
        v.real(RTOL)
    }

    fn derive(v: &Values) -> Physics {
        // Called with validated parameters only.
        let robot = Robot::new(&parameters(v).expect("validated parameters"));
        Physics { robot, clamped: v.boolean(CLAMP) }
    }

    fn validate(v: &Values) -> Result<(), ModelError> {
        check(v)
    }

    fn start(physics: &Physics, v: &Values) -> Result<State, ModelError> {
        let q = [v.real(Q_START[0]), v.real(Q_START[1])];
        let p_mean = v.real(P_MEAN_START);
        // The clamp holds any torque: every muscle starts at the mean.
        let robot = supplied(&physics.robot, v);
        Ok(if physics.clamped { robot.with_pressures(q, [p_mean; 4]) } else { robot.at_rest(q, p_mean).state })
    }

    fn integrate(
        physics: &Physics,
        v: &Values,
        y: &mut State,
        h: f64,
        h_next: &mut f64,
        tolerance: &Tolerance<{ plant::N }>,
    ) -> Result<(), IntegrationError> {
        let inputs =
            Inputs { u: [v.real(U[0]), v.real(U[1]), v.real(U[2]), v.real(U[3])], tau_ext: [v.real(TAU_EXT[0]), v.real(TAU_EXT[1])] };
        let sys = Driven { robot: &supplied(&physics.robot, v), inputs, clamped: physics.clamped };
        let limits = Limits { max_steps: MAX_STEPS, ..Limits::default() };
        ode::dopri5(&sys, y, h, h_next, tolerance, limits).map(|_| ())
    }

    const SENSORS: Option<Sensors> = Some(Sensors {
        on: SENSOR_NOISE,
        seed: NOISE_SEED,
        list: &[
            Sensor { output: Q_ENC[0], source: Q[0], sd: SD_Q_ENC, resolution: Resolution::Counts(ENC_COUNTS) },
            Sensor { output: Q_ENC[1], source: Q[1], sd: SD_Q_ENC, resolution: Resolution::Counts(ENC_COUNTS) },
            Sensor { output: TAU[0], source: TAU[0], sd: SD_TAU, resolution: Resolution::Step(RES_TAU) },
            Sensor { output: TAU[1], source: TAU[1], sd: SD_TAU, resolution: Resolution::Step(RES_TAU) },
        ],
    });

    fn write_outputs(physics: &Physics, y: &State, v: &mut Values) {
        let robot = &physics.robot;
        let o = robot.observe(y);
        let d = 2.0 * PI / f64::from(v.integer(ENC_COUNTS));
        let p_atm = robot.parameters.drive.p_atm();
        for j in 0..2 {
            v.set_real(Q[j], y[plant::Q + j]);
            v.set_real(DQ[j], y[plant::DQ + j]);
            v.set_real(Q_ENC[j], (y[plant::Q + j] / d).round() * d);
            v.set_real(TAU[j], o.torque[j]);
        }
        for i in 0..4 {
            v.set_real(P[i], y[plant::P + i] - p_atm);
            v.set_real(F[i], o.force[i]);
        }
        v.set_real(X_TCP, o.tcp[0]);
        v.set_real(Y_TCP, o.tcp[1]);
    }

    fn outside(physics: &Physics, y: &State) -> Option<String> {
        outside(&physics.robot, y)
    }

    fn check_restored(_physics: &Physics, y: &State) -> Option<String> {
        (0..4)
            .map(|i| y[plant::S + i])
            .position(|s| s.abs() > 1.0)
            .map(|i| format!("spool s{} = {} lies outside [-1, 1]", i + 1, y[plant::S + i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_slave::{Experiment, Model};

    #[test]
    fn declaration_follows_the_rules() {
        fmi2_slave::variables::check_declaration(&VARIABLES, UNITS).unwrap();
    }

    #[test]
    fn the_set_h_spec_holds_declared_parameters_at_their_defaults() {
        for (name, value) in crate::parameter_sets::H_SPEC.values() {
            let v = INFO.variable(name).unwrap_or_else(|| panic!("{name}"));
            assert_eq!(v.start, Some(value), "{name}");
        }
    }

    const EXP: Experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None };

    fn started(setup: impl Fn(&mut Values)) -> (Plant, Values) {
        let mut v = Values::at_start(&VARIABLES);
        setup(&mut v);
        check(&v).unwrap();
        let mut p = Plant::default();
        p.initialize(&mut v, &EXP).unwrap();
        (p, v)
    }

    #[test]
    fn it_starts_at_rest_with_three_bar_in_every_muscle() {
        let (_, v) = started(|_| {});
        for (i, vr) in P.iter().enumerate() {
            assert!((v.real(*vr) - 3e5).abs() < 1e-9, "p{}", i + 1);
        }
        assert_eq!((v.real(Q[0]), v.real(DQ[0]), v.real(TAU[0]), v.real(TAU[1])), (0.0, 0.0, 0.0, 0.0));
        // TCP of the neutral pose: link 1 along +y, link 2 along -x.
        assert!((v.real(X_TCP) + 0.4).abs() < 1e-12 && (v.real(Y_TCP) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn clamped_joints_stay_and_report_the_muscle_torque() {
        let (mut p, mut v) = started(|v| {
            v.set_boolean(CLAMP, true);
            v.set_real(Q_START[0], 0.1);
        });
        v.set_real(U[0], 1.0);
        v.set_real(U[1], -1.0);
        for k in 0..200 {
            p.do_step(&mut v, k as f64 * 1e-3, 1e-3).unwrap();
        }
        assert_eq!((v.real(Q[0]), v.real(DQ[0])), (0.1, 0.0));
        let r = RobotParameters::H_SPEC.drive.pair.r;
        assert!((v.real(TAU[0]) - r * (v.real(F[0]) - v.real(F[1]))).abs() < 1e-9);
        // 6 bar against a vented muscle 2 at z = 12.5 %: 0.1 (6e5 A - 1980 z) = 85 N m.
        assert!(v.real(TAU[0]) > 80.0, "filling muscle 1 and venting 2 pulls q1 up: {}", v.real(TAU[0]));
    }

    #[test]
    fn the_encoders_quantise_to_their_counts() {
        let (_, v) = started(|v| {
            v.set_real(Q_START[0], 0.1234);
            v.set_real(Q_START[1], -0.2);
            v.set_integer(ENC_COUNTS, 1000);
        });
        let d = 2.0 * PI / 1000.0;
        assert_eq!(v.real(Q_ENC[0]), 20.0 * d);
        assert_eq!(v.real(Q_ENC[1]), -32.0 * d);
    }

    #[test]
    fn the_advice_names_the_step_limit() {
        assert!(<Arm as ContinuousPlant<{ plant::N }>>::ADVICE.contains(&format!("the limit is {MAX_STEPS} steps")));
    }

    #[test]
    fn every_physics_parameter_is_declared() {
        let v = Values::at_start(&VARIABLES);
        assert_eq!(parameters(&v).unwrap(), RobotParameters::H_SPEC);
        check(&v).unwrap();
    }
}
