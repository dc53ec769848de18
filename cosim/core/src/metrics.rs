//! Metrics of closed-loop runs, defined once for every system: step-response
//! times and overshoot, the Bode point and RMS error of a sine test. Inputs
//! and results are SI (a caller shows degrees where it wants them).

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// Step metrics of a normalised response y = (θ − from)/(to − from),
/// measured from t0. `None` where the response never gets there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepMetrics {
    /// First t ≥ t0 with y ≥ 1, minus t0.
    pub rise: Option<f64>,
    /// From y ≥ 0.1 to y ≥ 0.9.
    pub rise_10_90: Option<f64>,
    /// First t ≥ t0 with y ≥ 0.5, minus t0.
    pub delay: Option<f64>,
    /// Smallest T with |y − 1| ≤ band for all samples at t ≥ t0 + T.
    pub settling: Option<f64>,
    /// (max y − 1)·100 % over t ≥ t0.
    pub overshoot: f64,
}

pub fn step_metrics(t: &[f64], response: &[f64], from: f64, to: f64, t0: f64, band: f64) -> StepMetrics {
    let start = t.partition_point(|&x| x < t0);
    let (t, y): (&[f64], Vec<f64>) = (&t[start..], response[start..].iter().map(|x| (x - from) / (to - from)).collect());
    let first = |level: f64| y.iter().position(|&v| v >= level).map(|i| t[i]);
    let last_out = y.iter().rposition(|&v| (v - 1.0).abs() > band);
    let settling = match last_out {
        None => Some(0.0),
        Some(i) if i + 1 < t.len() => Some(t[i + 1] - t0),
        Some(_) => None,
    };
    StepMetrics {
        rise: first(1.0).map(|x| x - t0),
        rise_10_90: first(0.9).zip(first(0.1)).map(|(a, b)| a - b),
        delay: first(0.5).map(|x| x - t0),
        settling,
        overshoot: (y.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - 1.0) * 100.0,
    }
}

/// Least-squares fit c0 + c1 sin ωt + c2 cos ωt: (amplitude, phase = atan2(c2, c1)).
pub fn sine_fit(t: &[f64], y: &[f64], frequency: f64) -> (f64, f64) {
    let w = 2.0 * PI * frequency;
    // Normal equations of the 3-parameter fit, solved by LU with partial
    // pivoting.
    let mut m = Matrix3::<f64>::zeros();
    let mut r = Vector3::<f64>::zeros();
    for (&ti, &yi) in t.iter().zip(y) {
        let b = [1.0, (w * ti).sin(), (w * ti).cos()];
        for i in 0..3 {
            for j in 0..3 {
                m[(i, j)] += b[i] * b[j];
            }
            r[i] += b[i] * yi;
        }
    }
    let c = m.lu().solve(&r).unwrap_or_else(|| Vector3::repeat(f64::NAN));
    ((c[1] * c[1] + c[2] * c[2]).sqrt(), c[2].atan2(c[1]))
}

/// One frequency of the Bode plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyPoint {
    pub frequency: f64,
    pub magnitude_db: f64,
    /// Wrapped to (−270°, +90°].
    pub phase_deg: f64,
    /// RMS of reference − response over the window, in the signals' unit.
    pub rms_error: f64,
}

/// The first sample of the analysis window of a sine test: the samples
/// after `t_end − window` (whole periods of the test frequency).
pub fn analysis_window(t: &[f64], t_end: f64, window: f64) -> usize {
    t.partition_point(|&x| x <= t_end - window + 1e-9)
}

/// Magnitude and phase of `response` relative to `reference` and the RMS
/// error, over the last `window` seconds before `t_end`.
pub fn frequency_point(t: &[f64], reference: &[f64], response: &[f64], frequency: f64, t_end: f64, window: f64) -> FrequencyPoint {
    let s = analysis_window(t, t_end, window);
    let (a_ref, ph_ref) = sine_fit(&t[s..], &reference[s..], frequency);
    let (a, ph) = sine_fit(&t[s..], &response[s..], frequency);
    let mut phase = (ph - ph_ref).to_degrees();
    while phase > 90.0 {
        phase -= 360.0;
    }
    while phase <= -270.0 {
        phase += 360.0;
    }
    let n = (t.len() - s) as f64;
    let rms = (reference[s..].iter().zip(&response[s..]).map(|(r, y)| (r - y) * (r - y)).sum::<f64>() / n).sqrt();
    FrequencyPoint { frequency, magnitude_db: 20.0 * (a / a_ref).log10(), phase_deg: phase, rms_error: rms }
}

/// The bandwidth of a measured frequency response: the first frequency at
/// which the magnitude has fallen `drop_db` (3 for the usual -3 dB) below
/// that of the lowest frequency, interpolated linearly over log f between
/// the points (sorted by frequency). None if it never falls that far.
pub fn bandwidth(points: &[FrequencyPoint], drop_db: f64) -> Option<f64> {
    let mut p: Vec<&FrequencyPoint> = points.iter().collect();
    p.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    let level = p.first()?.magnitude_db - drop_db;
    p.windows(2).find(|w| w[1].magnitude_db < level).map(|w| {
        let (a, b) = (w[0], w[1]);
        let x = ((level - a.magnitude_db) / (b.magnitude_db - a.magnitude_db)).clamp(0.0, 1.0);
        (a.frequency.ln() + x * (b.frequency.ln() - a.frequency.ln())).exp()
    })
}

/// max |x| over the window of a sine test (or over t ≥ from).
pub fn max_abs_from(t: &[f64], x: &[f64], from: f64) -> f64 {
    let s = t.partition_point(|&v| v < from);
    x[s..].iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// The RMS of x over the samples with t ≥ from (0 if there are none).
pub fn rms_from(t: &[f64], x: &[f64], from: f64) -> f64 {
    let s = t.partition_point(|&v| v < from);
    let n = x.len().saturating_sub(s);
    if n == 0 { 0.0 } else { (x[s..].iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt() }
}

/// The integral performance indices of a control run (Takosoglu 2020,
/// Table 3), over the window `[from, end of the trace]`:
/// - `iae` = ∫|e| dt, `ise` = ∫e² dt, `itse` = ∫(t − from)·e² dt,
/// - `isc` = ∫(u − u_rest)² dt: the control effort measured from the
///   command at rest (5 V for a 5/3 proportional valve: absolute volts would
///   measure the rest command, not the effort),
/// - `settling`: time from `from` after which |e| stays within `band`
///   (None if it never does),
/// - `e_st`: the steady-state error, the mean of e over the last `tail`
///   seconds.
///
/// Trapezoidal integration over the samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Indices {
    pub iae: f64,
    pub ise: f64,
    pub itse: f64,
    pub isc: f64,
    pub settling: Option<f64>,
    pub e_st: f64,
}

pub fn indices(t: &[f64], e: &[f64], u: &[f64], u_rest: f64, from: f64, band: f64, tail: f64) -> Indices {
    let s = t.partition_point(|&x| x < from);
    let (t, e, u) = (&t[s..], &e[s..], &u[s..]);
    let trapz = |f: &dyn Fn(usize) -> f64| (1..t.len()).map(|k| 0.5 * (f(k - 1) + f(k)) * (t[k] - t[k - 1])).sum::<f64>();
    let last_out = e.iter().rposition(|x| x.abs() > band);
    let settling = match last_out {
        None => Some(0.0),
        Some(i) if i + 1 < t.len() => Some(t[i + 1] - from),
        Some(_) => None,
    };
    let end = t.last().copied().unwrap_or(from);
    let k_tail = t.partition_point(|&x| x < end - tail);
    let tail_e = &e[k_tail..];
    Indices {
        iae: trapz(&|k| e[k].abs()),
        ise: trapz(&|k| e[k] * e[k]),
        itse: trapz(&|k| (t[k] - from) * e[k] * e[k]),
        isc: trapz(&|k| (u[k] - u_rest) * (u[k] - u_rest)),
        settling,
        e_st: if tail_e.is_empty() { f64::NAN } else { tail_e.iter().sum::<f64>() / tail_e.len() as f64 },
    }
}

/// The decay ratio of a step response: (second peak − final value) over
/// (first peak − final value), the peaks being the first two local maxima
/// above the final value after `t0`. None without two such peaks.
pub fn decay_ratio(t: &[f64], y: &[f64], t0: f64, final_value: f64) -> Option<f64> {
    let s = t.partition_point(|&x| x < t0);
    let y = &y[s..];
    let peaks: Vec<f64> = (1..y.len().saturating_sub(1))
        .filter(|&k| y[k] > y[k - 1] && y[k] >= y[k + 1] && y[k] > final_value)
        .map(|k| y[k])
        .take(2)
        .collect();
    match peaks[..] {
        [a, b] => Some((b - final_value) / (a - final_value)),
        _ => None,
    }
}

/// A sustained oscillation (a limit cycle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillation {
    /// Half the peak-to-peak value over the window.
    pub amplitude: f64,
    /// The mean interval between upward crossings of the window's mean.
    pub period: f64,
}

/// The oscillation of `y` over the last `window` seconds of the trace, if it
/// is sustained: half the peak-to-peak value is at least `threshold`, the
/// second half of the window swings at least 70 % as wide as the first (it
/// does not die out), and the mean is crossed upwards at least three times.
pub fn oscillation(t: &[f64], y: &[f64], window: f64, threshold: f64) -> Option<Oscillation> {
    let end = *t.last()?;
    let s = t.partition_point(|&x| x < end - window);
    let mid = t.partition_point(|&x| x < end - window / 2.0);
    let half = |a: usize, b: usize| {
        let (lo, hi) = y[a..b].iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        (hi - lo) / 2.0
    };
    if mid <= s + 1 || y.len() <= mid + 1 {
        return None;
    }
    let (first, second) = (half(s, mid), half(mid, y.len()));
    let amplitude = half(s, y.len());
    if amplitude < threshold || second < 0.7 * first {
        return None;
    }
    let mean = y[s..].iter().sum::<f64>() / (y.len() - s) as f64;
    let ups: Vec<f64> = (s + 1..y.len()).filter(|&k| y[k - 1] < mean && y[k] >= mean).map(|k| t[k]).collect();
    if ups.len() < 3 {
        return None;
    }
    Some(Oscillation { amplitude, period: (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rms_from_an_instant_counts_only_the_samples_after_it() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let x = [100.0, 3.0, -4.0, 0.0];
        assert!((rms_from(&t, &x, 1.0) - (25.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(rms_from(&t, &x, 4.0), 0.0);
    }

    #[test]
    fn the_bandwidth_of_a_first_order_lag_is_its_corner() {
        // |H| of 1/(1 + j f/20) at 1 ... 100 Hz: -3.01 dB at the corner.
        let points: Vec<FrequencyPoint> = [1.0, 5.0, 10.0, 19.0, 21.0, 50.0, 100.0]
            .iter()
            .map(|&f: &f64| FrequencyPoint {
                frequency: f,
                magnitude_db: -10.0 * (1.0 + (f / 20.0).powi(2)).log10(),
                phase_deg: 0.0,
                rms_error: 0.0,
            })
            .collect();
        let b = bandwidth(&points, 3.0).unwrap();
        assert!((b - 20.0).abs() < 0.1, "{b}");
        assert_eq!(bandwidth(&points[..3], 3.0), None);
    }

    #[test]
    fn a_limit_cycle_is_told_from_a_decaying_oscillation() {
        let t: Vec<f64> = (0..=10000).map(|k| k as f64 * 1e-3).collect();
        let cycle: Vec<f64> = t.iter().map(|&x| 0.5 + 0.2 * (2.0 * PI * 1.25 * x).sin()).collect();
        let o = oscillation(&t, &cycle, 4.0, 0.01).unwrap();
        assert!((o.amplitude - 0.2).abs() < 1e-4 && (o.period - 0.8).abs() < 2e-3, "{o:?}");
        let dying: Vec<f64> = t.iter().map(|&x| 0.2 * (-x).exp() * (2.0 * PI * 1.25 * x).sin()).collect();
        assert_eq!(oscillation(&t, &dying, 4.0, 1e-6), None);
        assert_eq!(oscillation(&t, &vec![1.0; t.len()], 4.0, 1e-6), None);
    }

    #[test]
    fn indices_of_a_decaying_error_match_their_integrals() {
        // e = exp(-t) on [0, 5] at 1 ms, u = 5 V + e.
        let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
        let e: Vec<f64> = t.iter().map(|&x| (-x).exp()).collect();
        let u: Vec<f64> = e.iter().map(|x| 5.0 + x).collect();
        let i = indices(&t, &e, &u, 5.0, 0.0, 0.05, 1.0);
        let big_t: f64 = 5.0;
        assert!((i.iae - (1.0 - (-big_t).exp())).abs() < 1e-6);
        assert!((i.ise - (1.0 - (-2.0 * big_t).exp()) / 2.0).abs() < 1e-6);
        assert!((i.itse - 0.25 * (1.0 - (-2.0 * big_t).exp() * (2.0 * big_t + 1.0))).abs() < 1e-6);
        assert!((i.isc - i.ise).abs() < 1e-12);
        // |e| <= 0.05 from t = ln 20 on.
        assert!((i.settling.unwrap() - 20f64.ln()).abs() < 1.5e-3);
        // Mean of exp(-t) over [4, 5].
        assert!((i.e_st - ((-4.0f64).exp() - (-5.0f64).exp())).abs() < 1e-5);
    }

    #[test]
    fn decay_ratio_of_a_damped_oscillation() {
        // 1 - exp(-a t) cos(w t): peaks one period apart, ratio exp(-a 2 pi / w).
        let (a, w) = (1.0, 2.0 * PI);
        let t: Vec<f64> = (0..=10000).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = t.iter().map(|&x| 1.0 - (-a * x).exp() * (w * x).cos()).collect();
        let r = decay_ratio(&t, &y, 0.0, 1.0).unwrap();
        assert!((r - (-a * 2.0 * PI / w).exp()).abs() < 1e-3, "{r}");
        assert_eq!(decay_ratio(&t, &vec![0.0; t.len()], 0.0, 1.0), None);
    }

    #[test]
    fn fit_recovers_amplitude_and_phase() {
        let t: Vec<f64> = (1..=40000).map(|k| k as f64 * 1e-3).collect();
        let r: Vec<f64> = t.iter().map(|&x| -0.17 + 0.087 * (2.0 * PI * 0.25 * x).sin()).collect();
        let y: Vec<f64> = t.iter().map(|&x| -0.1 + 0.5 * 0.087 * (2.0 * PI * 0.25 * x - 1.0).sin()).collect();
        let p = frequency_point(&t, &r, &y, 0.25, 40.0, 16.0);
        assert!((p.magnitude_db - 20.0 * 0.5f64.log10()).abs() < 1e-9);
        assert!((p.phase_deg + 1f64.to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn step_metrics_of_a_known_response() {
        // Second-order-like response sampled at 1 kHz from t0 = 1.
        let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> =
            t.iter().map(|&x| if x < 1.0 { 0.0 } else { 1.0 - (-(x - 1.0) * 3.0).exp() * (10.0 * (x - 1.0)).cos() }).collect();
        let m = step_metrics(&t, &y, 0.0, 1.0, 1.0, 0.05);
        // First crossing of 1: cos(10 τ) = 0 → τ = π/20.
        assert!((m.rise.unwrap() - PI / 20.0).abs() < 1.5e-3);
        assert!(m.overshoot > 30.0 && m.overshoot < 60.0);
        assert!(m.settling.unwrap() > 0.8 && m.settling.unwrap() < 1.1);
        assert!(m.delay.unwrap() < m.rise.unwrap());
        // A response that never arrives.
        let flat = vec![0.0; t.len()];
        let n = step_metrics(&t, &flat, 0.0, 1.0, 1.0, 0.05);
        assert_eq!((n.rise, n.delay, n.settling), (None, None, None));
    }
}
