//! The identification of [M18 §4], as virtual experiments on the plant FMU
//! or from a user's measurements, fitted with `cosim::fit`:
//!
//! - **α0** (§4.1, Eq. 8): the oil volume delivered to the muscles against
//!   the arm angle. Virtual experiment: the plant alone, starting at rest
//!   0.5° above its lower stop θ0, with a small constant valve command
//!   (`ALPHA0_COMMAND`, 0.05 V: the muscles fill slowly, about 2.5 ml/s,
//!   so the arm rises quasi-statically through Fig. 6's range in about 40
//!   s), recording θ and V_m every 0.1 s up to +20°. The delivered volume
//!   is V_m − V_m(first sample); a flowmeter would read ∫q_v dt = V_in,
//!   which also holds the oil compressed by the rising pressure (with
//!   M-CAL's soft β_e about 8 ml over the range, section 5 of
//!   docs/meller2018.md), so fitting V_in would bias α0. The model: Eq. 8
//!   with Eq. 2, relative to the first sample's angle, the other geometry
//!   (N, r0, l0, R, θ0) the plant's own.
//! - **c_v** (§4.2, Eq. 5): the no-load test, the plant with `load` = 1
//!   (valve ports A and B connected), the command cycled sinusoidally over
//!   ±10 V at 0.25 Hz for two periods at each supply pressure 50 … 250 psi.
//!   At each pressure: the saturation flow q_sat = max |q_v|, the mean
//!   commands at which q_v crosses +40 % and −40 % of it (rising and
//!   falling crossings averaged, which cancels the spool's lag), the gain
//!   the slope between them. Then K_q0 = c_v √(p_s/2) [M18 Eq. 5] by least
//!   squares.

use crate::Error;
use cosim::fit::{self, Options, Solution};
use cosim::format::{fixed, sig};
use cosim::recorded::Recorded;
use cosim::system::{System, Value};
use cosim::{Order, Setup};
use fmi2_schema::ssv::ParameterValue;
use mckibben::MuscleArmGeometry;
use parameters::Declared;
use signals::Sine;
use std::f64::consts::PI;
use std::sync::Arc;

const DEG: f64 = PI / 180.0;
/// The valve command of the virtual α0 experiment, V.
pub const ALPHA0_COMMAND: f64 = 0.05;
/// The upper end of Fig. 6.
pub const ALPHA0_TOP: f64 = 20.0 * DEG;
/// The supply pressures of the no-load test [M18 §4.2]: 50 … 250 psi.
pub fn no_load_pressures() -> Vec<f64> {
    (1..=5).map(|k| k as f64 * 50.0 * 6_894.757_293_168_361).collect()
}
/// The command of the no-load test: ±10 V at 0.25 Hz [M18 §4.2].
pub const NO_LOAD_AMPLITUDE: f64 = 10.0;
pub const NO_LOAD_FREQUENCY: f64 = 0.25;
/// Two periods; the crossings of the second are measured (the first
/// settles the spool's lag).
pub const NO_LOAD_DURATION: f64 = 8.0;
pub const NO_LOAD_FROM: f64 = 4.0;
/// The flow levels of the gain, a fraction of the saturation flow.
pub const LEVEL: f64 = 0.4;

/// The plant alone, with its parameter set, as the experiments use it.
fn plant_system(setup: &Setup) -> Result<System, Error> {
    let mut sys = System::new();
    sys.add("plant", setup.fmu("plant")?)?;
    for (name, v) in setup.set("plant").map(|(_, v)| v.as_slice()).unwrap_or(&[]) {
        let value = match v {
            ParameterValue::Real(x) => Value::si(*x),
            ParameterValue::Integer(i) => Value::si(f64::from(*i)),
            ParameterValue::Boolean(b) => Value::Boolean(*b),
            ParameterValue::String(s) => Value::Text(s.clone()),
        };
        sys.set(&format!("plant.{name}"), &value)?;
    }
    Ok(sys)
}

/// The plant's parameters (set over the FMU's defaults).
pub fn plant_parameters(setup: &Setup) -> Result<hydraulics::PlantParameters, Error> {
    let empty = Vec::new();
    let set = setup.set("plant").map_or(&empty, |(_, v)| v);
    let p = crate::tuning::plant_parameters(&setup.fmu("plant")?.md, set)?;
    // tuning leaves out Coulomb friction; identification needs only the
    // geometry and the valve, which it takes as they are.
    Ok(p)
}

/// The geometry a rig gives for the identification of alpha0: every
/// parameter of the arm's geometry but alpha0 itself.
pub fn rig_geometry() -> impl Iterator<Item = &'static parameters::Parameter<MuscleArmGeometry>> {
    MuscleArmGeometry::PARAMETERS.iter().filter(|p| p.meta.name != "alpha0")
}

/// Sets one geometry parameter from `NAME=VALUE[unit]`: one of
/// [`rig_geometry`], its unit one of the plant FMU's for that variable, its
/// range the declared one.
pub fn set_geometry(geometry: &mut MuscleArmGeometry, md: &fmi2_schema::ModelDescription, arg: &str) -> Result<(), Error> {
    let what = || format!("--geometry {arg}");
    let (name, value) = arg.split_once('=').ok_or_else(|| Error::Invalid(format!("{}: expected NAME=VALUE[unit]", what())))?;
    let name = name.trim();
    let names: Vec<&str> = rig_geometry().map(|p| p.meta.name).collect();
    let p = rig_geometry().find(|p| p.meta.name == name).ok_or_else(|| {
        Error::Invalid(format!(
            "{}: `{name}` is not a geometry parameter (one of {}){}",
            what(),
            names.join(", "),
            system_spec::names::suggestion(name, names.iter().copied())
        ))
    })?;
    let (x, unit) = cosim::system::number_with_unit(value).map_err(|e| Error::Invalid(format!("{}: {e}", what())))?;
    let var = md.variable(name).ok_or_else(|| Error::Invalid(format!("{}: the plant FMU has no `{name}`", what())))?;
    let si = md.to_si(var, x, &unit).map_err(|e| Error::Invalid(format!("{}: {e}", what())))?;
    if let Some(limit) = p.meta.violation(si) {
        return Err(Error::Invalid(format!("{}: `{name}` = {} (SI) {limit}", what(), sig(si, 6))));
    }
    (p.set)(geometry, si);
    Ok(())
}

/// Angle against delivered volume, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct VolumeData {
    pub theta: Vec<f64>,
    pub volume: Vec<f64>,
    /// What the flowmeter would read (∫q_v dt), where known.
    pub delivered_through_valve: Option<Vec<f64>>,
}

/// The virtual experiment of §4.1 on the plant FMU.
pub fn alpha0_virtual(setup: &Setup) -> Result<VolumeData, Error> {
    let p = plant_parameters(setup)?;
    let mut sys = plant_system(setup)?;
    sys.set("plant.theta_start", &Value::si(p.geometry.theta0 + 0.5 * DEG))?;
    sys.set("plant.u_v", &Value::si(ALPHA0_COMMAND))?;
    sys.log("plant.theta", "theta")?;
    sys.log("plant.V_m", "V_m")?;
    sys.log("plant.V_in", "V_in")?;
    let trace = sys.run_logging_every(0.0, 80.0, 1e-3, 100)?;
    let (th, vm, vin) = (trace.column("theta"), trace.column("V_m"), trace.column("V_in"));
    let end = th.iter().position(|&x| x > ALPHA0_TOP).ok_or_else(|| {
        Error::Invalid(format!(
            "the arm did not reach {} deg in 80 s at {ALPHA0_COMMAND} V (it reached {:.2} deg)",
            ALPHA0_TOP / DEG,
            th.iter().cloned().fold(f64::NEG_INFINITY, f64::max) / DEG
        ))
    })?;
    Ok(VolumeData {
        theta: th[..end].to_vec(),
        volume: vm[..end].iter().map(|v| v - vm[0]).collect(),
        delivered_through_valve: Some(vin[..end].to_vec()),
    })
}

/// A unit's factor to SI, for the units a user's table may carry.
pub fn to_si(unit: &str, column: &str, source: &str) -> Result<f64, Error> {
    Ok(match unit {
        "rad" | "m3" | "Pa" | "V" | "m3/s" | "s" => 1.0,
        "deg" => DEG,
        "ml" | "mL" | "cm3" => 1e-6,
        "L" | "l" => 1e-3,
        "bar" => 1e5,
        "psi" => 6_894.757_293_168_361,
        "L/min" | "l/min" | "Lpm" => 1e-3 / 60.0,
        _ => return Err(Error::Invalid(format!("{source}: column `{column}` is in `{unit}`, which this table does not take"))),
    })
}

fn column_si(r: &Recorded, name: &str, allowed: &[&str]) -> Result<Vec<f64>, Error> {
    let v = r.column(name)?;
    let unit = r.unit(name).unwrap_or("");
    if !allowed.contains(&unit) {
        return Err(Error::Invalid(format!("{}: column `{name}` must be in one of {} (it is `[{unit}]`)", r.source, allowed.join(", "))));
    }
    let k = to_si(unit, name, &r.source)?;
    Ok(v.iter().map(|x| x * k).collect())
}

/// A user's flowmeter table: `theta [deg|rad]` (increasing) and `volume
/// [ml|L|m3]`, the volume delivered since the first row.
pub fn alpha0_from_csv(path: &std::path::Path) -> Result<VolumeData, Error> {
    let r = Recorded::read(path, None)?;
    if r.key.0 != "theta" {
        return Err(Error::Invalid(format!(
            "{}: the first column must be the arm angle `theta [deg]` (or [rad]), not `{}`",
            r.source, r.key.0
        )));
    }
    let k = match r.key.1.as_str() {
        "deg" => DEG,
        "rad" => 1.0,
        u => return Err(Error::Invalid(format!("{}: column `theta` must be in deg or rad (it is `[{u}]`)", r.source))),
    };
    let volume = column_si(&r, "volume", &["ml", "mL", "cm3", "L", "m3"])?;
    Ok(VolumeData { theta: r.time.iter().map(|t| t * k).collect(), volume, delivered_through_valve: None })
}

/// The volume delivered between θ_first and θ [M18 Eq. 8 with Eq. 2] for
/// braid angle α0, the rest of the geometry as given.
pub fn delivered_volume(geometry: &MuscleArmGeometry, alpha0: f64, theta: f64, theta_first: f64) -> f64 {
    let k = MuscleArmGeometry { alpha0, ..*geometry }.kinematics();
    k.volume(k.stroke(theta)) - k.volume(k.stroke(theta_first))
}

/// The fit of α0.
#[derive(Clone, Debug)]
pub struct Alpha0Fit {
    pub alpha0: f64,
    pub ci95: f64,
    /// RMS of data − model, m³.
    pub rms: f64,
    pub solution: Solution,
}

/// Least squares for α0 in (0.5°, 54.7°) from 40°.
pub fn fit_alpha0(geometry: &MuscleArmGeometry, data: &VolumeData) -> Result<Alpha0Fit, Error> {
    if data.theta.len() < 3 {
        return Err(Error::Invalid(format!("{} angle-volume pairs cannot determine alpha0 (at least 3)", data.theta.len())));
    }
    let first = data.theta[0];
    let mean = data.volume.iter().sum::<f64>() / data.volume.len() as f64;
    let ss_tot: f64 = data.volume.iter().map(|v| ((v - mean) * 1e6).powi(2)).sum();
    if ss_tot == 0.0 {
        return Err(Error::Invalid(format!(
            "the delivered volume does not change ({} ml in every row): alpha0 cannot be identified",
            sig(mean * 1e6, 4)
        )));
    }
    // Residuals in ml, so that the sums are of order one.
    let residual = |x: &[f64]| -> Result<Vec<f64>, cosim::Error> {
        Ok(data.theta.iter().zip(&data.volume).map(|(&t, &v)| (delivered_volume(geometry, x[0], t, first) - v) * 1e6).collect())
    };
    let s = fit::levenberg_marquardt(residual, &[40.0 * DEG], &[0.5 * DEG], &[mckibben::ALPHA_NEUTRAL - 1e-6], &Options::default())?;
    if s.at_bound[0] {
        // 54.7 deg (the neutral angle, where the muscle gives no volume
        // change) or 0.5 deg: the data do not determine alpha0.
        return Err(Error::Invalid(format!(
            "the fit of alpha0 ended on its bound ({} deg): the angle-volume pairs do not determine it (too few, or no volume change)",
            fixed(s.x[0] / DEG, 2)
        )));
    }
    // The fit must explain the volume's variation, or its interval means
    // nothing (volumes that are noise alone fit near the neutral angle).
    let explained = 1.0 - s.sum_of_squares / ss_tot;
    if explained < 0.9 {
        return Err(Error::Invalid(format!(
            "Eq. 8 explains only {} % of the delivered volume's variation (the fit needs 90 %): alpha0 cannot be identified from these pairs",
            fixed(100.0 * explained, 1)
        )));
    }
    let rms = (s.sum_of_squares / s.residuals.len() as f64).sqrt() * 1e-6;
    Ok(Alpha0Fit { alpha0: s.x[0], ci95: s.ci95[0], rms, solution: s })
}

/// One no-load test at one supply pressure, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct NoLoadTest {
    pub p_s: f64,
    pub time: Vec<f64>,
    pub command: Vec<f64>,
    pub flow: Vec<f64>,
}

/// The no-load tests of §4.2 on the plant FMU (`load` = 1).
pub fn no_load_virtual(setup: &Setup, pressures: &[f64]) -> Result<Vec<NoLoadTest>, Error> {
    pressures
        .iter()
        .map(|&p_s| {
            let mut sys = plant_system(setup)?;
            sys.set("plant.load", &Value::si(1.0))?;
            sys.set("plant.p_s", &Value::si(p_s))?;
            let sine = Arc::new(Sine { offset: 0.0, amplitude: NO_LOAD_AMPLITUDE, frequency: NO_LOAD_FREQUENCY, phase: 0.0 });
            sys.drive("plant.u_v", sine.clone(), Order::Value)?;
            sys.log_signal(sine, "u_v", "V");
            sys.log("plant.q_v", "q_v")?;
            let trace = sys.run(0.0, NO_LOAD_DURATION, 1e-3)?;
            Ok(NoLoadTest { p_s, time: trace.time.clone(), command: trace.column("u_v").to_vec(), flow: trace.column("q_v").to_vec() })
        })
        .collect()
}

/// A user's no-load tests: `time [s]`, `u_v [V]`, `q_v [L/min|m3/s]`,
/// `p_s [bar|psi|Pa]`; consecutive rows whose supply pressure agrees to 2 %
/// with the first row of their group form one test.
pub fn no_load_from_csv(path: &std::path::Path) -> Result<Vec<NoLoadTest>, Error> {
    let r = Recorded::read(path, Some(("time", "s")))?;
    let u = column_si(&r, "u_v", &["V"])?;
    let q = column_si(&r, "q_v", &["L/min", "l/min", "Lpm", "m3/s"])?;
    let p = column_si(&r, "p_s", &["bar", "psi", "Pa"])?;
    let mut tests: Vec<NoLoadTest> = Vec::new();
    for k in 0..r.time.len() {
        match tests.last_mut() {
            Some(t) if (p[k] / t.p_s - 1.0).abs() <= 0.02 => {
                t.time.push(r.time[k]);
                t.command.push(u[k]);
                t.flow.push(q[k]);
            }
            _ => {
                if p[k] <= 0.0 {
                    return Err(Error::Invalid(format!("{}: line {}: the supply pressure {} Pa must be above 0", r.source, k + 2, p[k])));
                }
                tests.push(NoLoadTest { p_s: p[k], time: vec![r.time[k]], command: vec![u[k]], flow: vec![q[k]] })
            }
        }
    }
    if tests.len() < 2 {
        return Err(Error::Invalid(format!("{}: tests at {} supply pressure(s); c_v needs at least 2", r.source, tests.len())));
    }
    Ok(tests)
}

/// The flow gain at one pressure, as [M18 §4.2] measures it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainPoint {
    pub p_s: f64,
    /// The saturation flow, max |q|.
    pub q_sat: f64,
    /// The mean commands at +40 % and −40 % of q_sat.
    pub u_plus: f64,
    pub u_minus: f64,
    /// The slope between the two points, m³/(s·V).
    pub gain: f64,
    /// How many crossings were averaged at each level.
    pub crossings: (usize, usize),
}

/// The commands (interpolated) where `flow` crosses `level`, either way.
fn crossings(command: &[f64], flow: &[f64], level: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..flow.len() {
        let (a, b) = (flow[k - 1] - level, flow[k] - level);
        if (a < 0.0) != (b < 0.0) {
            let w = a / (a - b);
            out.push(command[k - 1] + w * (command[k] - command[k - 1]));
        }
    }
    out
}

/// The period of a test's command: the mean spacing of its upward
/// crossings of its mean; `None` with fewer than two.
pub fn command_period(test: &NoLoadTest) -> Option<f64> {
    let u = &test.command;
    let mean = u.iter().sum::<f64>() / u.len().max(1) as f64;
    let ups: Vec<f64> = (1..u.len())
        .filter(|&k| u[k - 1] < mean && u[k] >= mean)
        .map(|k| {
            let w = (mean - u[k - 1]) / (u[k] - u[k - 1]);
            test.time[k - 1] + w * (test.time[k] - test.time[k - 1])
        })
        .collect();
    (ups.len() >= 2).then(|| (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64)
}

/// Where the analysis of a recorded test starts, and its command's
/// period: one period after its first sample, so that the valve's start-up
/// transient (the spool and the flow settling from rest) stays out of the
/// gain. Refused unless a whole period is left after it.
pub fn recorded_start(test: &NoLoadTest) -> Result<(f64, f64), Error> {
    let bar = test.p_s / 1e5;
    let period = command_period(test).ok_or_else(|| {
        Error::Invalid(format!("the test at {bar:.2} bar: its command u_v has fewer than two periods; c_v needs at least two (the first is skipped as start-up)"))
    })?;
    let (t0, t1) = (test.time[0], test.time[test.time.len() - 1]);
    let periods = (t1 - t0) / period;
    if periods < 2.0 - 1e-6 {
        return Err(Error::Invalid(format!(
            "the test at {bar:.2} bar lasts {} periods of its command ({} s each); c_v needs at least 2 (the first is skipped as start-up)",
            fixed(periods, 2),
            fixed(period, 3)
        )));
    }
    Ok((t0 + period, period))
}

/// Why a gain may be unreliable, if it may: the averaging of the crossings
/// cancels the valve's lag only if, in every period analysed, the flow
/// crosses +40 % and −40 % of its saturation flow exactly once each way.
/// Noise (several crossings per edge) or a record too coarse to resolve an
/// edge breaks that. `period` is the command's.
pub fn crossing_warning(test: &NoLoadTest, g: &GainPoint, from: f64, period: f64) -> Option<String> {
    let t1 = test.time[test.time.len() - 1];
    let periods = ((t1 - from.max(test.time[0])) / period + 1e-6).floor() as usize;
    let expected = 2 * periods;
    let (up, down) = g.crossings;
    let spacing = (t1 - test.time[0]) / (test.time.len() - 1).max(1) as f64;
    let per_period = period / spacing;
    let bar = test.p_s / 1e5;
    if up != expected || down != expected {
        Some(format!(
            "the test at {bar:.2} bar crosses +40 % of q_sat {up} times and -40 % {down} times in {periods} periods (expected {expected} \
             each): the averaging of the edges assumes one crossing per edge, so its gain may be biased (noise? filter q_v first)"
        ))
    } else if per_period < 200.0 {
        Some(format!(
            "the test at {bar:.2} bar has {} samples per period of its command; the crossings need at least 200 to resolve the edges",
            fixed(per_period, 0)
        ))
    } else {
        None
    }
}

/// The gain of one test, from the samples at t ≥ `from`.
pub fn flow_gain(test: &NoLoadTest, from: f64) -> Result<GainPoint, Error> {
    let s = test.time.partition_point(|&t| t < from);
    let (u, q) = (&test.command[s..], &test.flow[s..]);
    let q_sat = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let bar = test.p_s / 1e5;
    if q_sat.is_nan() || q_sat <= 0.0 {
        return Err(Error::Invalid(format!("the test at {bar:.2} bar has no flow")));
    }
    let up = crossings(u, q, LEVEL * q_sat);
    let down = crossings(u, q, -LEVEL * q_sat);
    if up.is_empty() || down.is_empty() {
        return Err(Error::Invalid(format!(
            "the flow of the test at {bar:.2} bar never crosses +-40 % of its saturation flow after {from} s"
        )));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (u_plus, u_minus) = (mean(&up), mean(&down));
    if u_plus.is_nan() || u_minus.is_nan() || u_plus <= u_minus {
        return Err(Error::Invalid(format!(
            "the test at {bar:.2} bar: the flow does not rise with the command (+40 % at {u_plus} V, -40 % at {u_minus} V)"
        )));
    }
    Ok(GainPoint {
        p_s: test.p_s,
        q_sat,
        u_plus,
        u_minus,
        gain: 2.0 * LEVEL * q_sat / (u_plus - u_minus),
        crossings: (up.len(), down.len()),
    })
}

/// The fit of c_v to the gains.
#[derive(Clone, Debug)]
pub struct CvFit {
    pub c_v: f64,
    pub ci95: f64,
    pub points: Vec<GainPoint>,
    pub solution: Solution,
}

/// K_q0 = c_v √(p_s/2) by least squares (residuals in L/min/V).
pub fn fit_cv(points: Vec<GainPoint>) -> Result<CvFit, Error> {
    if points.len() < 2 {
        return Err(Error::Invalid(format!("{} flow gains cannot give c_v with an interval (at least 2)", points.len())));
    }
    let scale = 6e4;
    let residual = |x: &[f64]| -> Result<Vec<f64>, cosim::Error> {
        Ok(points.iter().map(|g| (x[0] * (g.p_s / 2.0).sqrt() - g.gain) * scale).collect())
    };
    // Start from the datasheet's 1.07 L/min/(V sqrt(bar)).
    let c0 = 1.07 / hydraulics::servovalve::C_V_DISPLAY.1;
    let s = fit::levenberg_marquardt(residual, &[c0], &[1e-12], &[1e-3], &Options::default())?;
    if s.at_bound[0] {
        return Err(Error::Invalid(format!(
            "the fit of c_v ended on its bound ({} m3/(s.V.Pa0.5)): the flow gains do not determine it",
            sig(s.x[0], 4)
        )));
    }
    Ok(CvFit { c_v: s.x[0], ci95: s.ci95[0], points, solution: s })
}
