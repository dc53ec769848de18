//! The failure tail of the robustness campaign, which percentiles hide:
//! how many plants each controller fails on (past user-set thresholds, or
//! a run that failed), the worst five plants with their parameters, and
//! the magnitude at 1 Hz split into its two different outcomes,
//! attenuation (below 0 dB) and resonance (above).

use crate::robustness::badness;
use cosim::format::sig;
use cosim::stats::Summary;
use cosim::sweep::Row;

/// What counts as a controller failing on a plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thresholds {
    /// RMS error at 1 Hz, deg.
    pub rms_deg: f64,
    /// Step overshoot, %.
    pub overshoot: f64,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds { rms_deg: 5.0, overshoot: 50.0 }
    }
}

impl Thresholds {
    pub fn describe(&self) -> String {
        format!("RMS error at 1 Hz > {} deg or overshoot > {} %, or a failed run", sig(self.rms_deg, 4), sig(self.overshoot, 4))
    }
}

/// One of the worst plants: its row and what the controller did there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Worst {
    pub row: usize,
    pub rms_deg: f64,
    pub overshoot: f64,
}

/// The tail of one controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Tail {
    /// Rows (indices into the campaign's rows) past a threshold or failed.
    pub failures: Vec<usize>,
    /// The five rows with the largest RMS error at 1 Hz, worst first.
    pub worst: Vec<Worst>,
    /// Attenuation depth −magnitude (dB) over the plants where the
    /// magnitude at 1 Hz is below 0 dB.
    pub attenuation: Summary,
    /// Magnitude (dB) over the plants where it is above 0 dB.
    pub resonance: Summary,
}

/// The tail of `controller` over `rows`.
pub fn tail(rows: &[Row], outputs: &[(String, String)], controller: &str, t: &Thresholds) -> Tail {
    let rms = badness(rows, outputs, controller, "rms_1Hz", 180.0 / std::f64::consts::PI);
    let overshoot = badness(rows, outputs, controller, "overshoot", 1.0);
    let k = outputs.iter().position(|(n, _)| *n == format!("{controller}.magnitude_1Hz"));
    let magnitude: Vec<f64> = rows.iter().map(|r| k.map_or(f64::NAN, |k| r.outputs[k])).collect();
    let failures = (0..rows.len())
        .filter(|&i| !rows[i].error.is_empty() || rms[i].is_nan() || rms[i] > t.rms_deg || overshoot[i] > t.overshoot)
        .collect();
    let mut order: Vec<usize> = (0..rows.len()).filter(|&i| rms[i].is_finite()).collect();
    order.sort_by(|&a, &b| rms[b].total_cmp(&rms[a]));
    order.truncate(5);
    let worst = order.into_iter().map(|i| Worst { row: i, rms_deg: rms[i], overshoot: overshoot[i] }).collect();
    let attenuation: Vec<f64> = magnitude.iter().filter(|m| **m < 0.0).map(|m| -m).collect();
    let resonance: Vec<f64> = magnitude.iter().copied().filter(|m| *m > 0.0).collect();
    Tail { failures, worst, attenuation: Summary::of(&attenuation), resonance: Summary::of(&resonance) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(point: usize, rms_deg: f64, overshoot: f64, magnitude: f64) -> Row {
        let outputs = vec![rms_deg.to_radians(), overshoot, magnitude];
        Row { point, values: vec![point as f64], outputs, error: String::new() }
    }

    #[test]
    fn the_tail_counts_failures_ranks_the_worst_and_splits_the_magnitude() {
        let outputs: Vec<(String, String)> =
            ["c.rms_1Hz", "c.overshoot", "c.magnitude_1Hz"].iter().map(|n| (n.to_string(), String::new())).collect();
        let mut rows: Vec<Row> = (0..10).map(|i| row(i, i as f64, 10.0, -(i as f64))).collect();
        rows[2].outputs[1] = 60.0; // overshoot past 50 %
        rows[3].outputs[2] = 3.9; // a resonance
        rows[4].error = "diverged".into();
        let t = tail(&rows, &outputs, "c", &Thresholds::default());
        // RMS > 5 deg: rows 6..9; overshoot: row 2; failed: row 4.
        assert_eq!(t.failures, vec![2, 4, 6, 7, 8, 9]);
        // The failed row has no RMS; the rest, worst first.
        assert_eq!(t.worst.iter().map(|w| w.row).collect::<Vec<_>>(), vec![9, 8, 7, 6, 5]);
        assert!((t.worst[0].rms_deg - 9.0).abs() < 1e-12 && t.worst[0].overshoot == 10.0);
        assert_eq!((t.resonance.n, t.resonance.max), (1, 3.9));
        // Attenuation over the rows below 0 dB: not row 0 (at 0 dB), not the
        // resonance (a failed point's metrics are NaN in a sweep; here row 4
        // keeps its -4 dB and counts).
        assert_eq!(t.attenuation.n, 8);
        assert_eq!(t.attenuation.max, 9.0);
    }
}
