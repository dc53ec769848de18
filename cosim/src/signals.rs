//! Reference signals a master drives inputs with: each gives a value and
//! its time derivative (for inputs such as theta_ref_der).

use std::f64::consts::PI;

pub trait Signal: Send + Sync {
    fn value(&self, t: f64) -> f64;
    fn derivative(&self, t: f64) -> f64;
}

/// from + (to − from)·(1 + tanh((t − t0)/tau))/2; Meller's Eq. 9 is
/// from = −15°, to = −5°, t0 = 5 s, tau = 0.04 s (MODEL_SPEC.md §2.5).
#[derive(Clone, Copy, Debug)]
pub struct SmoothStep {
    pub from: f64,
    pub to: f64,
    pub t0: f64,
    pub tau: f64,
}

impl SmoothStep {
    pub fn meller_eq9() -> SmoothStep {
        SmoothStep { from: -15f64.to_radians(), to: -5f64.to_radians(), t0: 5.0, tau: 0.04 }
    }
    fn arg(&self, t: f64) -> f64 {
        ((t - self.t0) / self.tau).clamp(-50.0, 50.0)
    }
}

impl Signal for SmoothStep {
    fn value(&self, t: f64) -> f64 {
        self.from + (self.to - self.from) * 0.5 * (1.0 + self.arg(t).tanh())
    }
    fn derivative(&self, t: f64) -> f64 {
        let c = self.arg(t).cosh();
        (self.to - self.from) * 0.5 / (self.tau * c * c)
    }
}

/// A step at t0 (derivative 0 everywhere: the hard set-point step of the
/// tuning procedure).
#[derive(Clone, Copy, Debug)]
pub struct Step {
    pub from: f64,
    pub to: f64,
    pub t0: f64,
}

impl Signal for Step {
    fn value(&self, t: f64) -> f64 {
        if t >= self.t0 { self.to } else { self.from }
    }
    fn derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

/// offset + amplitude·sin(2π f t).
#[derive(Clone, Copy, Debug)]
pub struct Sine {
    pub offset: f64,
    pub amplitude: f64,
    pub frequency: f64,
}

impl Signal for Sine {
    fn value(&self, t: f64) -> f64 {
        self.offset + self.amplitude * (2.0 * PI * self.frequency * t).sin()
    }
    fn derivative(&self, t: f64) -> f64 {
        self.amplitude * 2.0 * PI * self.frequency * (2.0 * PI * self.frequency * t).cos()
    }
}

/// Linear chirp from f0 to f1 over `duration`, then held at f1.
#[derive(Clone, Copy, Debug)]
pub struct Chirp {
    pub offset: f64,
    pub amplitude: f64,
    pub f0: f64,
    pub f1: f64,
    pub duration: f64,
}

impl Chirp {
    /// Phase and instantaneous angular frequency at t.
    fn phase(&self, t: f64) -> (f64, f64) {
        let k = (self.f1 - self.f0) / self.duration;
        if t <= self.duration {
            (2.0 * PI * (self.f0 * t + 0.5 * k * t * t), 2.0 * PI * (self.f0 + k * t))
        } else {
            let end = 2.0 * PI * (self.f0 * self.duration + 0.5 * k * self.duration * self.duration);
            (end + 2.0 * PI * self.f1 * (t - self.duration), 2.0 * PI * self.f1)
        }
    }
}

impl Signal for Chirp {
    fn value(&self, t: f64) -> f64 {
        self.offset + self.amplitude * self.phase(t).0.sin()
    }
    fn derivative(&self, t: f64) -> f64 {
        let (ph, w) = self.phase(t);
        self.amplitude * w * ph.cos()
    }
}

/// Piecewise-linear table (from a CSV file with columns time, value).
#[derive(Clone, Debug)]
pub struct Table {
    time: Vec<f64>,
    value: Vec<f64>,
}

impl Table {
    pub fn new(time: Vec<f64>, value: Vec<f64>) -> Result<Table, String> {
        if time.len() != value.len() || time.is_empty() {
            return Err("a table needs as many values as times, at least one".into());
        }
        if time.windows(2).any(|w| w[1] < w[0]) {
            return Err("table times must not decrease".into());
        }
        Ok(Table { time, value })
    }

    /// Reads `time,value` lines; a first line that is not numeric is a header.
    pub fn from_csv(text: &str) -> Result<Table, String> {
        let (mut t, mut v) = (Vec::new(), Vec::new());
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut cols = line.split(',').map(str::trim);
            let (a, b) = (cols.next().unwrap_or(""), cols.next().unwrap_or(""));
            match (a.parse::<f64>(), b.parse::<f64>()) {
                (Ok(x), Ok(y)) => {
                    t.push(x);
                    v.push(y);
                }
                _ if n == 0 => continue,
                _ => return Err(format!("line {}: expected `time,value`, found `{line}`", n + 1)),
            }
        }
        Table::new(t, v)
    }

    fn segment(&self, t: f64) -> usize {
        self.time.partition_point(|&x| x <= t).saturating_sub(1).min(self.time.len().saturating_sub(2))
    }
}

impl Signal for Table {
    fn value(&self, t: f64) -> f64 {
        if self.time.len() == 1 || t <= self.time[0] {
            return self.value[0];
        }
        if t >= *self.time.last().expect("non-empty") {
            return *self.value.last().expect("non-empty");
        }
        let i = self.segment(t);
        let (t0, t1) = (self.time[i], self.time[i + 1]);
        if t1 == t0 {
            return self.value[i + 1];
        }
        self.value[i] + (self.value[i + 1] - self.value[i]) * (t - t0) / (t1 - t0)
    }
    fn derivative(&self, t: f64) -> f64 {
        if self.time.len() < 2 || t < self.time[0] || t >= *self.time.last().expect("non-empty") {
            return 0.0;
        }
        let i = self.segment(t);
        let dt = self.time[i + 1] - self.time[i];
        if dt == 0.0 { 0.0 } else { (self.value[i + 1] - self.value[i]) / dt }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_derivative(s: &dyn Signal, t: f64) {
        let h = 1e-6;
        let fd = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
        assert!((s.derivative(t) - fd).abs() <= 1e-5 * fd.abs().max(1.0), "{t}: {} vs {fd}", s.derivative(t));
    }

    #[test]
    fn eq9_step_matches_spec_2_5() {
        let s = SmoothStep::meller_eq9();
        assert!((s.value(0.0).to_degrees() + 15.0).abs() < 1e-12);
        assert!((s.value(5.0).to_degrees() + 10.0).abs() < 1e-12);
        assert!((s.value(20.0).to_degrees() + 5.0).abs() < 1e-12);
        // 10-90 % rise 2*0.04*atanh(0.8) = 0.0879 s; peak speed 125 deg/s.
        let rise = 2.0 * 0.04 * 0.8f64.atanh();
        assert!((rise - 0.0879).abs() < 1e-4);
        assert!((s.derivative(5.0).to_degrees() - 125.0).abs() < 1e-9);
        for t in [4.9, 5.0, 5.03, 5.2] {
            check_derivative(&s, t);
        }
    }

    #[test]
    fn sine_chirp_and_table_derivatives() {
        let sine = Sine { offset: -0.17, amplitude: 0.087, frequency: 0.25 };
        let chirp = Chirp { offset: 0.0, amplitude: 1.0, f0: 0.1, f1: 2.0, duration: 10.0 };
        for t in [0.3, 1.7, 9.0, 12.0] {
            check_derivative(&sine, t);
            check_derivative(&chirp, t);
        }
        let table = Table::from_csv("time,value\n0,0\n1,2\n3,2\n").unwrap();
        assert_eq!(table.value(0.5), 1.0);
        assert_eq!(table.derivative(0.5), 2.0);
        assert_eq!(table.value(2.0), 2.0);
        assert_eq!(table.value(9.0), 2.0);
        assert!(Table::from_csv("0,1\nx,y\n").is_err());
    }
}
