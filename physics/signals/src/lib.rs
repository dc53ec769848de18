//! Reference signals with their first and second time derivatives: what a
//! master drives inputs with, and what the ReferenceSignals FMU outputs.
//! Both evaluate the same code, so a reference computed in a master and one
//! computed in the FMU agree to the bit.
//!
//! - [`Signal`]: value, derivative and second derivative at t
//! - the kinds: [`Constant`], [`Step`], [`SmoothStep`] (tanh),
//!   [`Ramp`], [`Sine`], [`Chirp`], [`Table`], and [`Pulse`] (for a master
//!   only: it has no [`Shape`])
//! - [`Shape`]: a signal as data (a declaration in a system file, or the
//!   parameters of a reference channel), and [`Waveform`], a built shape
#![forbid(unsafe_code)]

pub mod shape;

pub use shape::{Shape, Waveform};

use std::f64::consts::PI;

pub trait Signal: Send + Sync {
    fn value(&self, t: f64) -> f64;
    fn derivative(&self, t: f64) -> f64;
    fn second_derivative(&self, t: f64) -> f64;
}

/// A constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constant(pub f64);

impl Signal for Constant {
    fn value(&self, _t: f64) -> f64 {
        self.0
    }
    fn derivative(&self, _t: f64) -> f64 {
        0.0
    }
    fn second_derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

/// base + height·(1 + tanh((t − t0)/tau))/2, the argument clipped to ±50
/// (10–90 % rise time 2·tau·atanh(0.8)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothStep {
    pub base: f64,
    pub height: f64,
    pub t0: f64,
    pub tau: f64,
}

impl SmoothStep {
    /// From `from` to `to`; the height is `to − from`, computed here once.
    pub fn between(from: f64, to: f64, t0: f64, tau: f64) -> SmoothStep {
        SmoothStep { base: from, height: to - from, t0, tau }
    }
    fn arg(&self, t: f64) -> f64 {
        ((t - self.t0) / self.tau).clamp(-50.0, 50.0)
    }
}

/// Where tanh is ±1 in f64 (|x| above about 19.06), the value is exactly
/// constant, so the derivatives reported are exactly 0 too, not the
/// 1e-17…1e-300 that sech² still gives: the signal and its derivatives
/// agree, and a master sees a plain 0 before and after the step.
fn saturated(x: f64) -> bool {
    x.tanh().abs() == 1.0
}

impl Signal for SmoothStep {
    fn value(&self, t: f64) -> f64 {
        self.base + self.height * 0.5 * (1.0 + self.arg(t).tanh())
    }
    fn derivative(&self, t: f64) -> f64 {
        let x = self.arg(t);
        if saturated(x) {
            return 0.0;
        }
        let c = x.cosh();
        self.height * 0.5 / (self.tau * c * c)
    }
    fn second_derivative(&self, t: f64) -> f64 {
        let s = self.arg(t);
        if saturated(s) {
            return 0.0;
        }
        let c = s.cosh();
        -self.height * s.tanh() / (self.tau * self.tau * c * c)
    }
}

/// A jump from `from` to `to` at t0 (derivatives 0 everywhere: the hard
/// set-point step of a tuning experiment).
#[derive(Clone, Copy, Debug, PartialEq)]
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
    fn second_derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

/// `height` over [t0, t0 + width), 0 elsewhere: a rectangular pulse, such
/// as a short disturbance torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pulse {
    pub height: f64,
    pub t0: f64,
    pub width: f64,
}

impl Signal for Pulse {
    fn value(&self, t: f64) -> f64 {
        if t >= self.t0 && t < self.t0 + self.width { self.height } else { 0.0 }
    }
    fn derivative(&self, _t: f64) -> f64 {
        0.0
    }
    fn second_derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

/// base + height·clamp((t − t0)/duration, 0, 1): a ramp over `duration`,
/// then held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ramp {
    pub base: f64,
    pub height: f64,
    pub t0: f64,
    pub duration: f64,
}

impl Ramp {
    pub fn between(from: f64, to: f64, t0: f64, duration: f64) -> Ramp {
        Ramp { base: from, height: to - from, t0, duration }
    }
}

impl Signal for Ramp {
    fn value(&self, t: f64) -> f64 {
        self.base + self.height * ((t - self.t0) / self.duration).clamp(0.0, 1.0)
    }
    fn derivative(&self, t: f64) -> f64 {
        if t >= self.t0 && t < self.t0 + self.duration { self.height / self.duration } else { 0.0 }
    }
    fn second_derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

/// offset + amplitude·sin(2π f t + phase).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sine {
    pub offset: f64,
    pub amplitude: f64,
    pub frequency: f64,
    pub phase: f64,
}

impl Sine {
    fn angle(&self, t: f64) -> f64 {
        2.0 * PI * self.frequency * t + self.phase
    }
}

impl Signal for Sine {
    fn value(&self, t: f64) -> f64 {
        self.offset + self.amplitude * self.angle(t).sin()
    }
    fn derivative(&self, t: f64) -> f64 {
        self.amplitude * 2.0 * PI * self.frequency * self.angle(t).cos()
    }
    fn second_derivative(&self, t: f64) -> f64 {
        let w = 2.0 * PI * self.frequency;
        -self.amplitude * w * w * self.angle(t).sin()
    }
}

/// Linear chirp from f0 to f1 over `duration`, then held at f1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chirp {
    pub offset: f64,
    pub amplitude: f64,
    pub f0: f64,
    pub f1: f64,
    pub duration: f64,
}

impl Chirp {
    /// Phase, instantaneous angular frequency and its rate at t.
    fn phase(&self, t: f64) -> (f64, f64, f64) {
        let k = (self.f1 - self.f0) / self.duration;
        if t <= self.duration {
            (2.0 * PI * (self.f0 * t + 0.5 * k * t * t), 2.0 * PI * (self.f0 + k * t), 2.0 * PI * k)
        } else {
            let end = 2.0 * PI * (self.f0 * self.duration + 0.5 * k * self.duration * self.duration);
            (end + 2.0 * PI * self.f1 * (t - self.duration), 2.0 * PI * self.f1, 0.0)
        }
    }
}

impl Signal for Chirp {
    fn value(&self, t: f64) -> f64 {
        self.offset + self.amplitude * self.phase(t).0.sin()
    }
    fn derivative(&self, t: f64) -> f64 {
        let (ph, w, _) = self.phase(t);
        self.amplitude * w * ph.cos()
    }
    fn second_derivative(&self, t: f64) -> f64 {
        let (ph, w, dw) = self.phase(t);
        self.amplitude * (dw * ph.cos() - w * w * ph.sin())
    }
}

/// Piecewise-linear table of (time, value), held before the first and
/// after the last point.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    time: Vec<f64>,
    value: Vec<f64>,
}

impl Table {
    pub fn new(time: Vec<f64>, value: Vec<f64>) -> Result<Table, String> {
        if time.len() != value.len() || time.is_empty() {
            return Err("a table needs as many values as times, at least one".into());
        }
        if let Some(i) = time.iter().chain(&value).position(|x| !x.is_finite()) {
            let what = if i < time.len() { "time" } else { "value" };
            return Err(format!("a table {what} is not a finite number"));
        }
        if time.windows(2).any(|w| w[1] < w[0]) {
            return Err("table times must not decrease".into());
        }
        // The derivative is the slope of a segment: it must be a number.
        for (k, (t, v)) in time.windows(2).zip(value.windows(2)).enumerate() {
            if t[1] > t[0] && !((v[1] - v[0]) / (t[1] - t[0])).is_finite() {
                return Err(format!("the slope between table rows {} and {} is not a finite number", k + 1, k + 2));
            }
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

    fn last(&self) -> f64 {
        self.time[self.time.len() - 1]
    }
}

#[cfg(test)]
mod table_tests {
    use super::*;

    #[test]
    fn a_table_whose_slope_overflows_is_refused() {
        let e = Table::new(vec![0.0, 1e-300], vec![0.0, 1e300]).unwrap_err();
        assert!(e.contains("slope between table rows 1 and 2"), "{e}");
        assert!(Table::new(vec![0.0, 1.0, 1.0], vec![0.0, 1.0, 5.0]).is_ok(), "a jump at one time is a step, not a slope");
    }
}

impl Signal for Table {
    fn value(&self, t: f64) -> f64 {
        if self.time.len() == 1 || t <= self.time[0] {
            return self.value[0];
        }
        if t >= self.last() {
            return self.value[self.value.len() - 1];
        }
        let i = self.segment(t);
        let (t0, t1) = (self.time[i], self.time[i + 1]);
        if t1 == t0 {
            return self.value[i + 1];
        }
        self.value[i] + (self.value[i + 1] - self.value[i]) * (t - t0) / (t1 - t0)
    }
    fn derivative(&self, t: f64) -> f64 {
        if self.time.len() < 2 || t < self.time[0] || t >= self.last() {
            return 0.0;
        }
        let i = self.segment(t);
        let dt = self.time[i + 1] - self.time[i];
        if dt == 0.0 { 0.0 } else { (self.value[i + 1] - self.value[i]) / dt }
    }
    fn second_derivative(&self, _t: f64) -> f64 {
        0.0
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_pulse_is_its_height_over_its_width_only() {
        use super::{Pulse, Signal};
        let p = Pulse { height: 5.0, t0: 1.0, width: 0.02 };
        assert_eq!([p.value(0.999), p.value(1.0), p.value(1.019), p.value(1.02)], [0.0, 5.0, 5.0, 0.0]);
        assert_eq!(p.derivative(1.01), 0.0);
    }

    use super::*;

    fn check_derivatives(s: &dyn Signal, t: f64) {
        let h = 1e-6;
        let fd = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
        assert!((s.derivative(t) - fd).abs() <= 1e-5 * fd.abs().max(1.0), "{t}: {} vs {fd}", s.derivative(t));
        let fd2 = (s.derivative(t + h) - s.derivative(t - h)) / (2.0 * h);
        assert!((s.second_derivative(t) - fd2).abs() <= 1e-4 * fd2.abs().max(1.0), "{t}: {} vs {fd2}", s.second_derivative(t));
    }

    const DEG: f64 = PI / 180.0;

    #[test]
    fn a_smooth_step_of_10_degrees() {
        let s = SmoothStep::between(-15.0 * DEG, -5.0 * DEG, 5.0, 0.04);
        assert!((s.value(0.0) / DEG + 15.0).abs() < 1e-12);
        assert!((s.value(5.0) / DEG + 10.0).abs() < 1e-12);
        assert!((s.value(20.0) / DEG + 5.0).abs() < 1e-12);
        // 10-90 % rise 2*0.04*atanh(0.8) = 0.0879 s; peak speed 125 deg/s.
        let rise = 2.0 * 0.04 * 0.8f64.atanh();
        assert!((rise - 0.0879).abs() < 1e-4);
        assert!((s.derivative(5.0) / DEG - 125.0).abs() < 1e-9);
        // Away from the step the value is constant in f64, and so exactly
        // are the derivatives (not 3.2e-43).
        for t in [0.0, 3.0, 4.2, 5.8, 7.0, 20.0] {
            assert_eq!((s.derivative(t), s.second_derivative(t)), (0.0, 0.0), "t = {t}");
        }
        assert!(s.derivative(4.3) > 0.0, "still rising where tanh is not yet -1");
        for t in [4.9, 5.0, 5.03, 5.2] {
            check_derivatives(&s, t);
        }
    }

    #[test]
    fn sine_chirp_ramp_and_table_derivatives() {
        let sine = Sine { offset: -0.17, amplitude: 0.087, frequency: 0.25, phase: 0.3 };
        let chirp = Chirp { offset: 0.0, amplitude: 1.0, f0: 0.1, f1: 2.0, duration: 10.0 };
        for t in [0.3, 1.7, 9.0, 12.0] {
            check_derivatives(&sine, t);
            check_derivatives(&chirp, t);
        }
        let ramp = Ramp::between(0.0, 20.0 * DEG, 1.0, 10.0);
        assert_eq!(ramp.value(0.5), 0.0);
        assert!((ramp.value(6.0) - 10.0 * DEG).abs() < 1e-15);
        assert_eq!(ramp.value(30.0), 20.0 * DEG);
        check_derivatives(&ramp, 4.0);
        let table = Table::from_csv("time,value\n0,0\n1,2\n3,2\n").unwrap();
        assert_eq!(table.value(0.5), 1.0);
        assert_eq!(table.derivative(0.5), 2.0);
        assert_eq!(table.value(2.0), 2.0);
        assert_eq!(table.value(9.0), 2.0);
        assert!(Table::from_csv("0,1\nx,y\n").is_err());
        assert!(Table::from_csv("0,1\n1,nan\n").is_err());
    }
}
