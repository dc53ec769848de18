//! The paper's tuning procedure (docs/meller2018.md): the ultimate
//! gain and period, then Tyreus–Luyben gains Kp = Ku/3.2, Ti = 2.2·tu.
//!
//! (a) Linearisation: the plant's equations at −10° without Coulomb
//! friction (crate hydraulics, with the parameter values the plant FMU
//! declares and the chosen set overrides), a half-sample ZOH delay
//! e^(−jωTs/2), and the frequency where the loop phase is −180°.
//! (b) The paper's experiment on the nonlinear co-simulation of the two
//! FMUs: P-only control, a set-point step of 1°, τ_c = 0, and the gain at
//! which the oscillation neither grows nor decays.

use crate::Error;
use cosim::Setup;
use fmi2_schema::ModelDescription;
use fmi2_schema::ssv::ParameterValue;
use hydraulics::{HydraulicArm, PlantParameters};
use nalgebra::{Complex, Matrix4, Vector4};
use parameters::Declared;
use signals::Shape;
use std::f64::consts::PI;

/// Ultimate gain and period, and the Tyreus–Luyben gains from them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tuning {
    /// Ultimate gain (controller units per rad).
    pub ku: f64,
    /// Ultimate period, s.
    pub tu: f64,
    pub kp: f64,
    pub ki: f64,
}

impl Tuning {
    pub fn tyreus_luyben(ku: f64, tu: f64) -> Tuning {
        let kp = ku / 3.2;
        Tuning { ku, tu, kp, ki: kp / (2.2 * tu) }
    }
}

/// The plant's parameters as its FMU declares them (start values of its
/// model description), with the values of a parameter set on top, and
/// without Coulomb friction (left out of the linearisation, docs/meller2018.md).
pub fn plant_parameters(md: &ModelDescription, set: &[(String, ParameterValue)]) -> Result<PlantParameters, Error> {
    // The physics crate's lookup reports its reasons as text.
    let get = |name: &str| -> Result<f64, String> {
        if let Some((_, v)) = set.iter().find(|(n, _)| n == name) {
            return v.as_f64().ok_or(format!("`{name}` in the parameter set is not a number"));
        }
        let v = md.variable(name).ok_or(format!("the plant has no parameter `{name}`"))?;
        v.numeric_start().ok_or(format!("`{name}` has no start value"))
    };
    Ok(PlantParameters { tau_c: 0.0, ..PlantParameters::from_lookup(get).map_err(Error::Invalid)? })
}

type C64 = Complex<f64>;

/// c (jωI − A)⁻¹ b.
fn transfer(a: &Matrix4<f64>, b: &Vector4<f64>, c: &Vector4<f64>, w: f64) -> C64 {
    let m = Matrix4::<C64>::from_fn(|i, j| C64::new(-a[(i, j)], if i == j { w } else { 0.0 }));
    let x = m.lu().solve(&b.map(|v| C64::new(v, 0.0))).unwrap_or_else(|| Vector4::repeat(C64::new(f64::NAN, f64::NAN)));
    (0..4).fold(C64::new(0.0, 0.0), |acc, i| acc + x[i] * c[i])
}

/// Frequency (rad/s) where the unwrapped phase of `g` first reaches −180°,
/// and |g| there.
fn phase_crossover(g: impl Fn(f64) -> C64) -> Result<(f64, f64), Error> {
    let phase = |w: f64| g(w).arg();
    let mut unwrapped = phase(0.1);
    let mut w_prev = 0.1;
    let mut w = 0.1;
    while w < 1e4 {
        w *= 1.01;
        let mut p = phase(w);
        while p - unwrapped > PI {
            p -= 2.0 * PI;
        }
        while p - unwrapped < -PI {
            p += 2.0 * PI;
        }
        if p <= -PI {
            // Bisection on the unwrapped phase between w_prev and w.
            let offset = p - phase(w);
            let (mut lo, mut hi) = (w_prev, w);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let mut pm = phase(mid) + offset;
                while pm - unwrapped > PI {
                    pm -= 2.0 * PI;
                }
                if pm <= -PI { hi = mid } else { lo = mid }
            }
            return Ok((hi, g(hi).norm()));
        }
        unwrapped = p;
        w_prev = w;
    }
    Err(Error::Invalid("the loop phase never reaches -180 deg".into()))
}

fn delay(w: f64, ts: f64) -> C64 {
    C64::new((w * ts / 2.0).cos(), -(w * ts / 2.0).sin())
}

/// (a) for the angle PI: G(s) = θ/u_v with the half-sample delay.
pub fn linear_pi(p: &PlantParameters, theta: f64, ts: f64) -> Result<Tuning, Error> {
    let a = HydraulicArm::new(p).linearise(theta);
    let b = Vector4::new(0.0, 0.0, 0.0, 1.0 / p.valve.tau_v);
    let (w, mag) = phase_crossover(|w| transfer(&a, &b, &Vector4::x(), w) * delay(w, ts))?;
    Ok(Tuning::tyreus_luyben(1.0 / mag, 2.0 * PI / w))
}

/// (a) for the cascade's outer loop: θ/p_ref with the inner P loop closed
/// (u_v = Kp_inner (p_ref − p_m)), the half-sample delay in the outer loop.
pub fn linear_outer(p: &PlantParameters, theta: f64, ts: f64, kp_inner: f64) -> Result<Tuning, Error> {
    let mut a = HydraulicArm::new(p).linearise(theta);
    let bu = 1.0 / p.valve.tau_v;
    a[(3, 2)] -= bu * kp_inner;
    let b = Vector4::new(0.0, 0.0, 0.0, bu * kp_inner);
    let (w, mag) = phase_crossover(|w| transfer(&a, &b, &Vector4::x(), w) * delay(w, ts))?;
    Ok(Tuning::tyreus_luyben(1.0 / mag, 2.0 * PI / w))
}

/// Growth of the oscillation after a 1° set-point step under P-only control
/// with gain `k` (per rad): the ratio of late to early peak-to-peak
/// amplitude per period (1 = sustained), and the mean period.
pub fn p_only_response(setup: &Setup, controller: &str, k: f64) -> Result<(f64, f64), Error> {
    let (t_step, t_end) = (1.0, 6.0);
    let from = -10.0 * (PI / 180.0);
    let to = -9.0 * (PI / 180.0);
    let (kp, ki) = if cascade(setup, controller)? { ("Kp_outer", "Ki_outer") } else { ("Kp", "Ki") };
    let trace = setup
        .run("step")?
        .variant(controller)?
        .shape("theta_ref", Shape::Step { from, to, t0: t_step })
        .set("plant.tau_c", 0.0) // Coulomb friction kills small oscillations (docs/meller2018.md)
        .set("plant.theta_start", from)
        .set(&format!("controller.{kp}"), k)
        .set(&format!("controller.{ki}"), 0.0)
        .stop_time(t_end)
        .log("plant.theta", "theta")
        .execute()?;
    let (t, y) = (&trace.time, trace.column("theta"));
    // Extrema after the first second of the response.
    let from = t.partition_point(|&x| x < t_step + 0.5);
    let mut peaks = Vec::new();
    for i in from + 1..y.len() - 1 {
        if (y[i] > y[i - 1] && y[i] >= y[i + 1]) || (y[i] < y[i - 1] && y[i] <= y[i + 1]) {
            peaks.push((t[i], y[i]));
        }
    }
    if peaks.len() < 6 {
        return Ok((0.0, f64::NAN)); // no oscillation: well damped
    }
    let swings: Vec<f64> = peaks.windows(2).map(|w| (w[1].1 - w[0].1).abs()).collect();
    let n = swings.len();
    let periods = (n - 1) as f64 / 2.0;
    let ratio = (swings[n - 1] / swings[0]).powf(1.0 / periods);
    let period = 2.0 * (peaks[peaks.len() - 1].0 - peaks[0].0) / (peaks.len() - 1) as f64;
    Ok((ratio, period))
}

/// (b) bisection on the P gain for a sustained oscillation (growth ratio 1
/// per period), starting from a bracket around `guess`.
pub fn nonlinear(setup: &Setup, controller: &str, guess: f64) -> Result<Tuning, Error> {
    let (mut lo, mut hi) = (0.5 * guess, 2.0 * guess);
    let mut period = f64::NAN;
    for _ in 0..14 {
        let mid = (lo * hi).sqrt();
        let (ratio, p) = p_only_response(setup, controller, mid)?;
        if ratio >= 1.0 {
            hi = mid;
            period = p;
        } else {
            lo = mid;
            if p.is_finite() {
                period = p;
            }
        }
    }
    Ok(Tuning::tyreus_luyben((lo * hi).sqrt(), period))
}

/// Whether the variant `controller` is the cascade (mode `pi_p_ff`): its
/// outer gains are Kp_outer and Ki_outer.
pub fn cascade(setup: &Setup, controller: &str) -> Result<bool, Error> {
    Ok(setup.variant_item(controller, "controller.mode")?.as_deref() == Some("pi_p_ff"))
}
