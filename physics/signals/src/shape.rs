//! Signals as data. A [`Shape`] is what a system declaration says
//! (`kind = "smooth_step", from = ..., to = ...`); the ReferenceSignals FMU
//! holds the same as parameters of a channel (`kind`, `offset`,
//! `amplitude`, ...). [`Waveform`] is either, built and ready to evaluate.

use crate::{Chirp, Constant, Ramp, Signal, Sine, SmoothStep, Step, Table};
use parameters::{Choice, Choices};
use serde::{Deserialize, Serialize};

/// A signal as declared. Values are SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Shape {
    Constant {
        value: f64,
    },
    Step {
        from: f64,
        to: f64,
        t0: f64,
    },
    SmoothStep {
        from: f64,
        to: f64,
        t0: f64,
        tau: f64,
    },
    Ramp {
        from: f64,
        to: f64,
        t0: f64,
        duration: f64,
    },
    Sine {
        offset: f64,
        amplitude: f64,
        frequency: f64,
        #[serde(default)]
        phase: f64,
    },
    Chirp {
        offset: f64,
        amplitude: f64,
        f0: f64,
        f1: f64,
        duration: f64,
    },
    /// A CSV file of `time,value` lines.
    Table {
        file: String,
    },
}

/// A channel parameter's value: a number, or the table's file name.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValue {
    Integer(i32),
    Real(f64),
    Text(String),
}

/// The codes of the `kind` parameter of a reference channel; the item
/// names are those of [`Shape::kind`].
pub const KINDS: Choices = Choices {
    type_name: "SignalKind",
    description: "Shape of a reference channel's signal",
    items: &[
        Choice { value: 0, name: "constant", label: "constant (offset)" },
        Choice { value: 1, name: "step", label: "step" },
        Choice { value: 2, name: "smooth_step", label: "smooth step (Eq. 9 of Meller 2018)" },
        Choice { value: 3, name: "ramp", label: "ramp" },
        Choice { value: 4, name: "sine", label: "sine" },
        Choice { value: 5, name: "chirp", label: "chirp" },
        Choice { value: 6, name: "table", label: "table (CSV file)" },
    ],
};

impl Shape {
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Constant { .. } => "constant",
            Shape::Step { .. } => "step",
            Shape::SmoothStep { .. } => "smooth_step",
            Shape::Ramp { .. } => "ramp",
            Shape::Sine { .. } => "sine",
            Shape::Chirp { .. } => "chirp",
            Shape::Table { .. } => "table",
        }
    }

    /// The value at the start of the experiment (t = 0), for starting a
    /// plant where its reference starts.
    pub fn initial_value(&self, resolve: &dyn Fn(&str) -> Result<String, String>) -> Result<f64, String> {
        Ok(self.build(resolve)?.value(0.0))
    }

    /// The values of a reference channel's parameters (names without the
    /// channel number) that reproduce this shape in the ReferenceSignals FMU:
    /// `offset` is the start and `amplitude` the height of steps and ramps.
    pub fn channel_parameters(&self) -> Vec<(&'static str, ParameterValue)> {
        use ParameterValue::{Integer, Real, Text};
        let code = KINDS.by_name(self.kind()).map_or(0, |c| c.value);
        let mut p = vec![("kind", Integer(code))];
        match self {
            Shape::Constant { value } => p.push(("offset", Real(*value))),
            Shape::Step { from, to, t0 } => p.extend([("offset", Real(*from)), ("amplitude", Real(to - from)), ("t0", Real(*t0))]),
            Shape::SmoothStep { from, to, t0, tau } => {
                p.extend([("offset", Real(*from)), ("amplitude", Real(to - from)), ("t0", Real(*t0)), ("tau", Real(*tau))])
            }
            Shape::Ramp { from, to, t0, duration } => {
                p.extend([("offset", Real(*from)), ("amplitude", Real(to - from)), ("t0", Real(*t0)), ("duration", Real(*duration))])
            }
            Shape::Sine { offset, amplitude, frequency, phase } => p.extend([
                ("offset", Real(*offset)),
                ("amplitude", Real(*amplitude)),
                ("frequency", Real(*frequency)),
                ("phase", Real(*phase)),
            ]),
            Shape::Chirp { offset, amplitude, f0, f1, duration } => p.extend([
                ("offset", Real(*offset)),
                ("amplitude", Real(*amplitude)),
                ("frequency", Real(*f0)),
                ("f1", Real(*f1)),
                ("duration", Real(*duration)),
            ]),
            Shape::Table { file } => p.push(("table", Text(file.clone()))),
        }
        p
    }

    /// Checks the numbers (finite, positive time scales).
    pub fn check(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v > 0.0 && v.is_finite() { Ok(()) } else { Err(format!("{} signal: `{name}` = {v} must be a positive number", self.kind())) }
        };
        let finite = |name: &str, v: f64| {
            if v.is_finite() { Ok(()) } else { Err(format!("{} signal: `{name}` = {v} is not a finite number", self.kind())) }
        };
        match *self {
            Shape::Constant { value } => finite("value", value),
            Shape::Step { from, to, t0 } => finite("from", from).and(finite("to", to)).and(finite("t0", t0)),
            Shape::SmoothStep { from, to, t0, tau } => {
                finite("from", from).and(finite("to", to)).and(finite("t0", t0)).and(positive("tau", tau))
            }
            Shape::Ramp { from, to, t0, duration } => {
                finite("from", from).and(finite("to", to)).and(finite("t0", t0)).and(positive("duration", duration))
            }
            Shape::Sine { offset, amplitude, frequency, phase } => finite("offset", offset)
                .and(finite("amplitude", amplitude))
                .and(positive("frequency", frequency))
                .and(finite("phase", phase)),
            Shape::Chirp { offset, amplitude, f0, f1, duration } => finite("offset", offset)
                .and(finite("amplitude", amplitude))
                .and(positive("f0", f0))
                .and(positive("f1", f1))
                .and(positive("duration", duration)),
            Shape::Table { ref file } => {
                if file.is_empty() {
                    Err("table signal: `file` is empty".into())
                } else {
                    Ok(())
                }
            }
        }
    }

    /// The signal; `resolve` reads a table's file.
    pub fn build(&self, resolve: &dyn Fn(&str) -> Result<String, String>) -> Result<Waveform, String> {
        self.check()?;
        Ok(match *self {
            Shape::Constant { value } => Waveform::Constant(Constant(value)),
            Shape::Step { from, to, t0 } => Waveform::Step(Step { from, to, t0 }),
            Shape::SmoothStep { from, to, t0, tau } => Waveform::SmoothStep(SmoothStep::between(from, to, t0, tau)),
            Shape::Ramp { from, to, t0, duration } => Waveform::Ramp(Ramp::between(from, to, t0, duration)),
            Shape::Sine { offset, amplitude, frequency, phase } => Waveform::Sine(Sine { offset, amplitude, frequency, phase }),
            Shape::Chirp { offset, amplitude, f0, f1, duration } => Waveform::Chirp(Chirp { offset, amplitude, f0, f1, duration }),
            Shape::Table { ref file } => Waveform::Table(Table::from_csv(&resolve(file)?).map_err(|e| format!("table {file}: {e}"))?),
        })
    }
}

/// A signal ready to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub enum Waveform {
    Constant(Constant),
    Step(Step),
    SmoothStep(SmoothStep),
    Ramp(Ramp),
    Sine(Sine),
    Chirp(Chirp),
    Table(Table),
}

impl Default for Waveform {
    fn default() -> Self {
        Waveform::Constant(Constant(0.0))
    }
}

impl Waveform {
    /// From the parameters of a reference channel: `kind` (see [`KINDS`]),
    /// `real(name)` for the numbers, `table` the table's text (read by the
    /// caller). Steps and ramps go from `offset` by `amplitude`.
    pub fn from_channel(kind: i32, real: impl Fn(&str) -> f64, table: impl FnOnce() -> Result<String, String>) -> Result<Waveform, String> {
        let shape_check = |s: Shape| s.check();
        let (o, a, t0) = (real("offset"), real("amplitude"), real("t0"));
        Ok(match kind {
            0 => Waveform::Constant(Constant(o)),
            1 => {
                shape_check(Shape::Step { from: o, to: o + a, t0 })?;
                Waveform::Step(Step { from: o, to: o + a, t0 })
            }
            2 => {
                let tau = real("tau");
                shape_check(Shape::SmoothStep { from: o, to: o + a, t0, tau })?;
                Waveform::SmoothStep(SmoothStep { base: o, height: a, t0, tau })
            }
            3 => {
                let duration = real("duration");
                shape_check(Shape::Ramp { from: o, to: o + a, t0, duration })?;
                Waveform::Ramp(Ramp { base: o, height: a, t0, duration })
            }
            4 => {
                let (frequency, phase) = (real("frequency"), real("phase"));
                shape_check(Shape::Sine { offset: o, amplitude: a, frequency, phase })?;
                Waveform::Sine(Sine { offset: o, amplitude: a, frequency, phase })
            }
            5 => {
                let (f0, f1, duration) = (real("frequency"), real("f1"), real("duration"));
                shape_check(Shape::Chirp { offset: o, amplitude: a, f0, f1, duration })?;
                Waveform::Chirp(Chirp { offset: o, amplitude: a, f0, f1, duration })
            }
            6 => Waveform::Table(Table::from_csv(&table()?)?),
            k => return Err(format!("kind = {k} is not a signal kind (0 ... 6)")),
        })
    }
}

impl Signal for Waveform {
    fn value(&self, t: f64) -> f64 {
        match self {
            Waveform::Constant(s) => s.value(t),
            Waveform::Step(s) => s.value(t),
            Waveform::SmoothStep(s) => s.value(t),
            Waveform::Ramp(s) => s.value(t),
            Waveform::Sine(s) => s.value(t),
            Waveform::Chirp(s) => s.value(t),
            Waveform::Table(s) => s.value(t),
        }
    }
    fn derivative(&self, t: f64) -> f64 {
        match self {
            Waveform::Constant(s) => s.derivative(t),
            Waveform::Step(s) => s.derivative(t),
            Waveform::SmoothStep(s) => s.derivative(t),
            Waveform::Ramp(s) => s.derivative(t),
            Waveform::Sine(s) => s.derivative(t),
            Waveform::Chirp(s) => s.derivative(t),
            Waveform::Table(s) => s.derivative(t),
        }
    }
    fn second_derivative(&self, t: f64) -> f64 {
        match self {
            Waveform::Constant(s) => s.second_derivative(t),
            Waveform::Step(s) => s.second_derivative(t),
            Waveform::SmoothStep(s) => s.second_derivative(t),
            Waveform::Ramp(s) => s.second_derivative(t),
            Waveform::Sine(s) => s.second_derivative(t),
            Waveform::Chirp(s) => s.second_derivative(t),
            Waveform::Table(s) => s.second_derivative(t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_file(_: &str) -> Result<String, String> {
        Err("no files here".into())
    }

    #[test]
    fn a_declared_shape_and_its_channel_parameters_give_the_same_bits() {
        let deg = std::f64::consts::PI / 180.0;
        let shapes = [
            Shape::SmoothStep { from: -15.0 * deg, to: -5.0 * deg, t0: 5.0, tau: 0.04 },
            Shape::Sine { offset: -10.0 * deg, amplitude: 5.0 * deg, frequency: 0.25, phase: 0.0 },
            Shape::Ramp { from: 0.0, to: 20.0 * deg, t0: 0.0, duration: 10.0 },
            Shape::Chirp { offset: 0.0, amplitude: 1.0, f0: 0.5, f1: 40.0, duration: 10.0 },
            Shape::Constant { value: 0.3 },
        ];
        for shape in shapes {
            let built = shape.build(&no_file).unwrap();
            let params = shape.channel_parameters();
            let get = |name: &str| match params.iter().find(|(n, _)| *n == name) {
                Some((_, ParameterValue::Real(v))) => *v,
                _ => 0.0,
            };
            let kind = match params[0].1 {
                ParameterValue::Integer(k) => k,
                _ => unreachable!(),
            };
            let channel = Waveform::from_channel(kind, get, || no_file("")).unwrap();
            for k in 0..2000 {
                let t = k as f64 * 7e-3;
                assert_eq!(built.value(t).to_bits(), channel.value(t).to_bits(), "{shape:?} at {t}");
                assert_eq!(built.derivative(t).to_bits(), channel.derivative(t).to_bits(), "{shape:?} at {t}");
            }
        }
    }

    #[test]
    fn bad_numbers_are_refused_with_their_name() {
        let e = Shape::SmoothStep { from: 0.0, to: 1.0, t0: 0.0, tau: 0.0 }.build(&no_file).unwrap_err();
        assert!(e.contains("`tau` = 0"), "{e}");
        let e = Waveform::from_channel(4, |n| if n == "frequency" { f64::NAN } else { 1.0 }, || no_file("")).unwrap_err();
        assert!(e.contains("`frequency` = NaN"), "{e}");
        assert!(Waveform::from_channel(9, |_| 1.0, || no_file("")).is_err());
    }
}
