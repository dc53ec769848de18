//! The metrics of MODEL_SPEC.md §3.3, in one place: step-response times and
//! overshoot, and the Bode point and RMS error of a sine test.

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

pub fn step_metrics(t: &[f64], theta: &[f64], from: f64, to: f64, t0: f64, band: f64) -> StepMetrics {
    let start = t.partition_point(|&x| x < t0);
    let (t, y): (&[f64], Vec<f64>) = (&t[start..], theta[start..].iter().map(|th| (th - from) / (to - from)).collect());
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
    // Normal equations of the 3-parameter fit.
    let mut m = [[0.0; 3]; 3];
    let mut r = [0.0; 3];
    for (&ti, &yi) in t.iter().zip(y) {
        let b = [1.0, (w * ti).sin(), (w * ti).cos()];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += b[i] * b[j];
            }
            r[i] += b[i] * yi;
        }
    }
    let c = solve3(m, r);
    ((c[1] * c[1] + c[2] * c[2]).sqrt(), c[2].atan2(c[1]))
}

fn solve3(mut m: [[f64; 3]; 3], mut r: [f64; 3]) -> [f64; 3] {
    for k in 0..3 {
        let p = (k..3).max_by(|&a, &b| m[a][k].abs().total_cmp(&m[b][k].abs())).unwrap_or(k);
        m.swap(k, p);
        r.swap(k, p);
        for i in k + 1..3 {
            let f = m[i][k] / m[k][k];
            for j in k..3 {
                m[i][j] -= f * m[k][j];
            }
            r[i] -= f * r[k];
        }
    }
    let mut x = [0.0; 3];
    for k in (0..3).rev() {
        let s: f64 = (k + 1..3).map(|j| m[k][j] * x[j]).sum();
        x[k] = (r[k] - s) / m[k][k];
    }
    x
}

/// One frequency of the Bode plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyPoint {
    pub frequency: f64,
    pub magnitude_db: f64,
    /// Wrapped to (−270°, +90°].
    pub phase_deg: f64,
    pub rms_error_deg: f64,
}

/// The window of a sine test: the last 16·f whole periods (16 s) before t_end.
pub fn analysis_window(t: &[f64], t_end: f64) -> usize {
    t.partition_point(|&x| x <= t_end - 16.0 + 1e-9)
}

pub fn frequency_point(t: &[f64], reference: &[f64], theta: &[f64], frequency: f64, t_end: f64) -> FrequencyPoint {
    let s = analysis_window(t, t_end);
    let (a_ref, ph_ref) = sine_fit(&t[s..], &reference[s..], frequency);
    let (a, ph) = sine_fit(&t[s..], &theta[s..], frequency);
    let mut phase = (ph - ph_ref).to_degrees();
    while phase > 90.0 {
        phase -= 360.0;
    }
    while phase <= -270.0 {
        phase += 360.0;
    }
    let n = (t.len() - s) as f64;
    let rms = (reference[s..].iter().zip(&theta[s..]).map(|(r, y)| (r - y) * (r - y)).sum::<f64>() / n).sqrt();
    FrequencyPoint { frequency, magnitude_db: 20.0 * (a / a_ref).log10(), phase_deg: phase, rms_error_deg: rms.to_degrees() }
}

/// max |x| over the window of a sine test (or over t ≥ from).
pub fn max_abs_from(t: &[f64], x: &[f64], from: f64) -> f64 {
    let s = t.partition_point(|&v| v < from);
    x[s..].iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_recovers_amplitude_and_phase() {
        let t: Vec<f64> = (1..=40000).map(|k| k as f64 * 1e-3).collect();
        let r: Vec<f64> = t.iter().map(|&x| -0.17 + 0.087 * (2.0 * PI * 0.25 * x).sin()).collect();
        let y: Vec<f64> = t.iter().map(|&x| -0.1 + 0.5 * 0.087 * (2.0 * PI * 0.25 * x - 1.0).sin()).collect();
        let p = frequency_point(&t, &r, &y, 0.25, 40.0);
        assert!((p.magnitude_db - 20.0 * 0.5f64.log10()).abs() < 1e-9);
        assert!((p.phase_deg + 1f64.to_degrees()).abs() < 1e-9);
    }

    #[test]
    fn step_metrics_of_a_known_response() {
        // Second-order-like response sampled at 1 kHz from t0 = 1.
        let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&x| if x < 1.0 { 0.0 } else { 1.0 - (-(x - 1.0) * 3.0).exp() * (10.0 * (x - 1.0)).cos() })
            .collect();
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
