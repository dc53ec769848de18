//! Identification of a first-order-plus-dead-time model (FOPDT)
//! `G(s) = k e^(−T0 s)/(T s + 1)` from a recorded step response, and the
//! Ziegler–Nichols step-response tuning rules built on it.
//!
//! Two fits of the same record:
//! - [`tangent`]: the reaction-curve construction of Ziegler and Nichols
//!   (1942): the tangent at the inflection point (the steepest point of the
//!   response) crosses the initial value T0 after the step and the final
//!   value T later; k = Δy/Δu.
//! - [`least_squares`]: k, T and T0 that minimise the squared error between
//!   the record and the FOPDT's step response, by Levenberg–Marquardt on
//!   the three parameters with T0 ≥ 0 (a 3×3 system per iteration: a
//!   dedicated crate such as `argmin` would add a dependency for 60 lines).
//!
//! [`ziegler_nichols`] gives P, PI and PID settings from a fit, in the form
//! Åström and Hägglund state the rule (PI: Ti = 3 T0) or in the original
//! 1942 form (PI: Ti = T0/0.3 = 3.33 T0). Gains keep the sign of k: a plant
//! whose output falls when its input rises gets negative gains.

use crate::Error;
use std::fmt;

/// A first-order-plus-dead-time model: gain `k` (output per input),
/// time constant `t`, dead time `t0` (both in the record's time unit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fopdt {
    pub k: f64,
    pub t: f64,
    pub t0: f64,
}

impl Fopdt {
    /// The response to a step of `du` at time 0, `dt` after it (0 before
    /// the dead time has passed).
    pub fn step_response(&self, du: f64, dt: f64) -> f64 {
        let tau = dt - self.t0;
        if tau <= 0.0 { 0.0 } else { self.k * du * (1.0 - (-tau / self.t).exp()) }
    }
}

/// Where the input steps and by how much.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// Time of the first sample at the new input value.
    pub time: f64,
    pub size: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub enum IdentifyError {
    /// The arrays differ in length or hold fewer than `min` samples.
    Shape { t: usize, u: usize, y: usize, min: usize },
    /// A sample is NaN or infinite, or time does not increase.
    BadSample { index: usize, why: &'static str },
    /// The input does not change.
    NoStep,
    /// The output does not change after the step, or has no point where it
    /// moves towards its final value.
    NoResponse,
}

impl fmt::Display for IdentifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IdentifyError::Shape { t, u, y, min } => {
                write!(f, "a step response needs equally long t, u, y with at least {min} samples (got {t}, {u}, {y})")
            }
            IdentifyError::BadSample { index, why } => write!(f, "sample {index}: {why}"),
            IdentifyError::NoStep => write!(f, "the input does not change: no step to identify"),
            IdentifyError::NoResponse => write!(f, "the output does not respond to the step"),
        }
    }
}

impl std::error::Error for IdentifyError {}

/// The fewest samples a record must hold.
const MIN_SAMPLES: usize = 8;

fn check(t: &[f64], u: &[f64], y: &[f64]) -> Result<(), IdentifyError> {
    if t.len() != u.len() || t.len() != y.len() || t.len() < MIN_SAMPLES {
        return Err(IdentifyError::Shape { t: t.len(), u: u.len(), y: y.len(), min: MIN_SAMPLES });
    }
    for i in 0..t.len() {
        if !(t[i].is_finite() && u[i].is_finite() && y[i].is_finite()) {
            return Err(IdentifyError::BadSample { index: i, why: "not a finite number" });
        }
        if i > 0 && t[i] <= t[i - 1] {
            return Err(IdentifyError::BadSample { index: i, why: "time does not increase" });
        }
    }
    Ok(())
}

/// The step in `u`: its largest jump between two samples, and the size of
/// the change from the first to the last value.
pub fn detect_step(t: &[f64], u: &[f64]) -> Result<Step, IdentifyError> {
    let (mut at, mut jump) = (0, 0.0);
    for i in 1..u.len().min(t.len()) {
        let d = (u[i] - u[i - 1]).abs();
        if d > jump {
            (at, jump) = (i, d);
        }
    }
    let size = u[u.len() - 1] - u[0];
    if jump == 0.0 || size == 0.0 {
        return Err(IdentifyError::NoStep);
    }
    Ok(Step { time: t[at], size })
}

/// The initial value (mean before the step) and the final value (mean of
/// the last `tail` share of the record, at least one sample).
fn levels(t: &[f64], y: &[f64], step: &Step, tail: f64) -> (f64, f64) {
    let before: Vec<f64> = t.iter().zip(y).filter(|(ti, _)| **ti < step.time).map(|(_, yi)| *yi).collect();
    let y0 = if before.is_empty() { y[0] } else { before.iter().sum::<f64>() / before.len() as f64 };
    let n = ((y.len() as f64 * tail).ceil() as usize).clamp(1, y.len());
    let y_end = y[y.len() - n..].iter().sum::<f64>() / n as f64;
    (y0, y_end)
}

/// Options of the tangent construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentOptions {
    /// The slope at a sample is the least-squares line through the samples
    /// within this many on either side (a wider window resists noise).
    pub half_window: usize,
    /// Share of the record at its end averaged for the final value.
    pub tail: f64,
}

impl Default for TangentOptions {
    fn default() -> Self {
        TangentOptions { half_window: 2, tail: 0.01 }
    }
}

/// The tangent construction and what it found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tangent {
    pub model: Fopdt,
    /// Time and value of the inflection point, the tangent's slope there.
    pub t_inflection: f64,
    pub y_inflection: f64,
    pub slope: f64,
    /// Initial and final value of the output.
    pub y0: f64,
    pub y_final: f64,
}

/// The slope of the least-squares line through samples lo..=hi.
fn local_slope(t: &[f64], y: &[f64], lo: usize, hi: usize) -> f64 {
    let n = (hi - lo + 1) as f64;
    let tm = t[lo..=hi].iter().sum::<f64>() / n;
    let ym = y[lo..=hi].iter().sum::<f64>() / n;
    let (mut sty, mut stt) = (0.0, 0.0);
    for i in lo..=hi {
        sty += (t[i] - tm) * (y[i] - ym);
        stt += (t[i] - tm) * (t[i] - tm);
    }
    sty / stt
}

/// Ziegler and Nichols' tangent construction on the record (t, u, y) with
/// the step `step` (from [`detect_step`], or given).
pub fn tangent(t: &[f64], u: &[f64], y: &[f64], step: Step, opts: TangentOptions) -> Result<Tangent, IdentifyError> {
    check(t, u, y)?;
    let (y0, y_final) = levels(t, y, &step, opts.tail);
    let dy = y_final - y0;
    if dy == 0.0 {
        return Err(IdentifyError::NoResponse);
    }
    let w = opts.half_window.max(1);
    let first = t.iter().position(|&ti| ti >= step.time).unwrap_or(t.len());
    // The steepest point in the direction of the final value.
    let mut best: Option<(usize, f64)> = None;
    for i in first.max(w)..t.len().saturating_sub(w) {
        let s = local_slope(t, y, i - w, i + w) * dy.signum();
        if s > 0.0 && best.is_none_or(|(_, b)| s > b) {
            best = Some((i, s));
        }
    }
    let Some((i, s)) = best else { return Err(IdentifyError::NoResponse) };
    let slope = s * dy.signum();
    // The tangent passes through the smoothed value at the inflection.
    let yi = y[i - w..=i + w].iter().sum::<f64>() / (2 * w + 1) as f64;
    let ti = t[i - w..=i + w].iter().sum::<f64>() / (2 * w + 1) as f64;
    let t_start = ti + (y0 - yi) / slope;
    let t_end = ti + (y_final - yi) / slope;
    Ok(Tangent {
        model: Fopdt { k: dy / step.size, t: t_end - t_start, t0: t_start - step.time },
        t_inflection: ti,
        y_inflection: yi,
        slope,
        y0,
        y_final,
    })
}

/// A least-squares fit and its quality.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeastSquares {
    pub model: Fopdt,
    /// Root-mean-square residual over the samples from the step on.
    pub rms: f64,
    pub iterations: u32,
    /// Whether k, T and T0 ended on a bound of the search (T0 = 0: the
    /// record shows no dead time the model can use).
    pub on_bound: [bool; 3],
}

impl LeastSquares {
    /// One line naming the parameters that ended on a bound, if any: there
    /// the value is where the search stopped, not an estimate.
    pub fn bound_warning(&self) -> Option<String> {
        let m = self.model;
        let named: Vec<String> = [("k", m.k, ""), ("T", m.t, " s"), ("T0", m.t0, " s")]
            .iter()
            .zip(self.on_bound)
            .filter(|(_, on)| *on)
            .map(|((n, x, unit), _)| format!("{n} = {}{unit}", crate::format::sig(*x, 4)))
            .collect();
        // T0 on its lower bound 0 has a meaning of its own.
        let dead_time = if self.on_bound[2] && m.t0 == 0.0 { " (T0 = 0: no dead time the model can fit)" } else { "" };
        (!named.is_empty()).then(|| {
            format!("the least-squares FOPDT ended on the bound of {}: the record does not determine it{dead_time}", named.join(", "))
        })
    }
}

/// The FOPDT whose step response (from the pre-step mean y0) fits the
/// samples from the step on best in the least-squares sense, with
/// 0 ≤ T0 ≤ the record's span and T > 0, by the project's bounded
/// Levenberg–Marquardt ([`crate::fit`]) from `start` (the tangent fit is a
/// good start).
pub fn least_squares(t: &[f64], u: &[f64], y: &[f64], step: Step, start: Fopdt) -> Result<LeastSquares, IdentifyError> {
    check(t, u, y)?;
    let (y0, _) = levels(t, y, &step, 0.01);
    let first = t.iter().position(|&ti| ti >= step.time).unwrap_or(t.len());
    let samples: Vec<(f64, f64)> = (first..t.len()).map(|i| (t[i] - step.time, y[i] - y0)).collect();
    if samples.len() < 3 {
        return Err(IdentifyError::NoResponse);
    }
    let du = step.size;
    let t_span = samples[samples.len() - 1].0.max(f64::MIN_POSITIVE);
    // T is varied as ln T: steps in T are then relative, and the iteration
    // from a slow start does not overshoot to a vanishing T, where the
    // residuals no longer depend on T0 and the fit stalls.
    let model = |x: &[f64]| Fopdt { k: x[0], t: x[1].exp(), t0: x[2] };
    let residual = |x: &[f64]| -> Result<Vec<f64>, Error> {
        let m = model(x);
        Ok(samples.iter().map(|&(dt, dy)| dy - m.step_response(du, dt)).collect())
    };
    // k within a hundred times its start either way; T from a millionth
    // to a thousand times the span.
    let k_range = 100.0 * start.k.abs().max(f64::MIN_POSITIVE);
    let lower = [start.k - k_range, (1e-6 * t_span).ln(), 0.0];
    let upper = [start.k + k_range, (1e3 * t_span).ln(), t_span];
    let x0 = [start.k, start.t.max(f64::MIN_POSITIVE).ln().clamp(lower[1], upper[1]), start.t0.clamp(0.0, t_span)];
    let s = crate::fit::levenberg_marquardt(residual, &x0, &lower, &upper, &crate::fit::Options::default())
        .map_err(|_| IdentifyError::NoResponse)?;
    let on_bound = [s.at_bound[0], s.at_bound[1], s.at_bound[2]];
    Ok(LeastSquares {
        model: model(&s.x),
        rms: (s.sum_of_squares / samples.len() as f64).sqrt(),
        iterations: s.iterations as u32,
        on_bound,
    })
}

/// The controller a tuning rule is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    P,
    Pi,
    Pid,
}

/// Which statement of the Ziegler–Nichols step-response rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ZnForm {
    /// As Åström and Hägglund tabulate it: P kp = 1/a; PI kp = 0.9/a,
    /// Ti = 3 T0; PID kp = 1.2/a, Ti = 2 T0, Td = T0/2.
    AstromHagglund,
    /// Ziegler and Nichols 1942: the same, but PI Ti = T0/0.3 = 3.33 T0.
    Original1942,
}

/// Settings of an ideal PID u = kp (e + ∫e/Ti + Td de/dt); `None` for a
/// term the controller does not have.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidSettings {
    pub kp: f64,
    pub ti: Option<f64>,
    pub td: Option<f64>,
}

/// Ziegler–Nichols settings from a FOPDT: with the tangent's reach
/// a = k T0/T (the slope k/T times the dead time), kp = c/a. Needs T0 > 0
/// and k ≠ 0; the rule is meant for 0.15 < T0/T < 0.6.
pub fn ziegler_nichols(m: &Fopdt, kind: ControllerKind, form: ZnForm) -> Option<PidSettings> {
    if !(m.t0 > 0.0 && m.t > 0.0 && m.k != 0.0 && m.k.is_finite()) {
        return None;
    }
    let a = m.k * m.t0 / m.t;
    Some(match (kind, form) {
        (ControllerKind::P, _) => PidSettings { kp: 1.0 / a, ti: None, td: None },
        (ControllerKind::Pi, ZnForm::AstromHagglund) => PidSettings { kp: 0.9 / a, ti: Some(3.0 * m.t0), td: None },
        (ControllerKind::Pi, ZnForm::Original1942) => PidSettings { kp: 0.9 / a, ti: Some(m.t0 / 0.3), td: None },
        (ControllerKind::Pid, _) => PidSettings { kp: 1.2 / a, ti: Some(2.0 * m.t0), td: Some(0.5 * m.t0) },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record of `f(t − t_step)` after a step of `du` at `t_step`, sampled every `dt`.
    fn record(f: impl Fn(f64) -> f64, du: f64, t_step: f64, dt: f64, t_end: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = (t_end / dt).round() as usize + 1;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let u = t.iter().map(|&ti| if ti >= t_step - 1e-12 { 5.0 + du } else { 5.0 }).collect();
        let y = t.iter().map(|&ti| 0.3 + if ti >= t_step - 1e-12 { f(ti - t_step) } else { 0.0 }).collect();
        (t, u, y)
    }

    fn within(x: f64, want: f64, rel: f64) -> bool {
        (x - want).abs() <= rel * want.abs()
    }

    const TRUE: Fopdt = Fopdt { k: -2.2, t: 0.64, t0: 0.11 };

    #[test]
    fn both_fits_recover_a_fopdt() {
        let (t, u, y) = record(|dt| TRUE.step_response(-0.1, dt), -0.1, 1.0, 1e-3, 8.0);
        let step = detect_step(&t, &u).unwrap();
        assert!((step.time - 1.0).abs() < 1e-12 && (step.size + 0.1).abs() < 1e-12);
        let tg = tangent(&t, &u, &y, step, TangentOptions::default()).unwrap();
        let m = tg.model;
        assert!(within(m.k, TRUE.k, 0.02) && within(m.t, TRUE.t, 0.02) && within(m.t0, TRUE.t0, 0.02), "{m:?}");
        let ls = least_squares(&t, &u, &y, step, m).unwrap();
        let m = ls.model;
        assert!(within(m.k, TRUE.k, 1e-6) && within(m.t, TRUE.t, 1e-6) && within(m.t0, TRUE.t0, 1e-6), "{m:?}");
        assert!(ls.rms < 1e-9);
        // From a poor start too.
        let far = least_squares(&t, &u, &y, step, Fopdt { k: -1.0, t: 2.0, t0: 0.0 }).unwrap().model;
        assert!(within(far.t, TRUE.t, 1e-4) && within(far.t0, TRUE.t0, 1e-4), "{far:?}");
    }

    #[test]
    fn the_tangent_of_two_equal_lags_gives_the_textbook_numbers() {
        // y = 1 − (1 + t/τ) e^(−t/τ): inflection at τ, T = e τ, T0 = (1 − (e − 2)) τ = 0.2817 τ.
        let tau = 0.5;
        let (t, u, y) = record(|dt| 1.5 * (1.0 - (1.0 + dt / tau) * (-dt / tau).exp()), 1.0, 0.5, 1e-3, 15.0);
        let step = detect_step(&t, &u).unwrap();
        let m = tangent(&t, &u, &y, step, TangentOptions::default()).unwrap().model;
        let e = std::f64::consts::E;
        assert!(within(m.t, e * tau, 1e-3) && within(m.t0, (3.0 - e) * tau, 2e-3) && within(m.k, 1.5, 1e-4), "{m:?}");
    }

    /// Deterministic Gaussian noise (xorshift and Box–Muller).
    fn noise(seed: u64, n: usize, sigma: f64) -> Vec<f64> {
        let mut s = seed;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| {
                let (a, b) = (next().max(1e-300), next());
                sigma * (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
            })
            .collect()
    }

    #[test]
    fn noisy_records_still_identify() {
        // 1 % of the response's amplitude of white noise on every sample.
        for seed in 1..=5 {
            let (t, u, mut y) = record(|dt| TRUE.step_response(-0.1, dt), -0.1, 1.0, 1e-3, 8.0);
            for (yi, n) in y.iter_mut().zip(noise(seed, t.len(), 0.01 * 0.22)) {
                *yi += n;
            }
            let step = detect_step(&t, &u).unwrap();
            let tg = tangent(&t, &u, &y, step, TangentOptions { half_window: 40, tail: 0.1 }).unwrap().model;
            assert!(within(tg.k, TRUE.k, 0.02) && within(tg.t, TRUE.t, 0.08) && within(tg.t0, TRUE.t0, 0.25), "seed {seed}: {tg:?}");
            let ls = least_squares(&t, &u, &y, step, tg).unwrap();
            let m = ls.model;
            assert!(within(m.k, TRUE.k, 0.005) && within(m.t, TRUE.t, 0.02) && within(m.t0, TRUE.t0, 0.05), "seed {seed}: {m:?}");
            assert!(within(ls.rms, 0.01 * 0.22, 0.1), "{}", ls.rms);
        }
    }

    #[test]
    fn bad_records_are_refused_with_a_reason() {
        let (t, u, y) = record(|dt| TRUE.step_response(-0.1, dt), -0.1, 1.0, 1e-2, 2.0);
        assert!(matches!(detect_step(&t, &vec![5.0; t.len()]), Err(IdentifyError::NoStep)));
        let step = detect_step(&t, &u).unwrap();
        let e = tangent(&t[..5], &u[..5], &y[..5], step, TangentOptions::default()).unwrap_err();
        assert!(e.to_string().contains("at least 8 samples"), "{e}");
        let mut bad = y.clone();
        bad[7] = f64::NAN;
        assert_eq!(
            tangent(&t, &u, &bad, step, TangentOptions::default()),
            Err(IdentifyError::BadSample { index: 7, why: "not a finite number" })
        );
        let flat = vec![1.0; t.len()];
        assert_eq!(tangent(&t, &u, &flat, step, TangentOptions::default()), Err(IdentifyError::NoResponse));
    }

    #[test]
    fn ziegler_nichols_tables() {
        // The paper's k = 0.021, T = 0.64 s, T0 = 0.11 s: a = 0.003609.
        let m = Fopdt { k: 0.021, t: 0.64, t0: 0.11 };
        let p = ziegler_nichols(&m, ControllerKind::P, ZnForm::AstromHagglund).unwrap();
        assert!(within(p.kp, 277.06, 1e-4) && p.ti.is_none() && p.td.is_none());
        let pi = ziegler_nichols(&m, ControllerKind::Pi, ZnForm::AstromHagglund).unwrap();
        assert!(within(pi.kp, 249.35, 1e-4) && within(pi.ti.unwrap(), 0.33, 1e-12));
        let pi42 = ziegler_nichols(&m, ControllerKind::Pi, ZnForm::Original1942).unwrap();
        assert!(within(pi42.ti.unwrap(), 0.3667, 1e-3) && pi42.kp == pi.kp);
        let pid = ziegler_nichols(&m, ControllerKind::Pid, ZnForm::Original1942).unwrap();
        assert!(within(pid.kp, 332.47, 1e-4) && within(pid.ti.unwrap(), 0.22, 1e-12) && within(pid.td.unwrap(), 0.055, 1e-12));
        // A falling plant gets negative gains; no dead time, no rule.
        let neg = ziegler_nichols(&Fopdt { k: -0.021, ..m }, ControllerKind::Pid, ZnForm::AstromHagglund).unwrap();
        assert_eq!(neg.kp, -pid.kp);
        assert!(ziegler_nichols(&Fopdt { t0: 0.0, ..m }, ControllerKind::P, ZnForm::AstromHagglund).is_none());
    }
}
