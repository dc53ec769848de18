//! The declaration of a co-simulation system, read from a small TOML file
//! (one per system, in `systems/`): its FMUs in execution order, their
//! connections, the parameter sets each component offers, the reference
//! signals and the inputs they drive, named experiments (signal shapes and
//! parameter values) and named variants (for example the controller modes
//! a paper compares).
//!
//! The packager writes the system's .ssp from it; the master wires its runs
//! from it. Nothing here names a system: the systems are data.
//!
//! Values are SI numbers, or strings with a unit (`"-15 deg"`, `"7.6 bar"`,
//! `"40 ms"`) converted with the SI catalogue of `fmi2-schema`.
#![forbid(unsafe_code)]

use fmi2_schema::units::{parse_quantity, si};
use serde::Deserialize;
use signals::Shape;
use std::collections::BTreeMap;

mod error;
pub mod names;
pub use error::{Error, Result};

/// The file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: String,
    description: String,
    #[serde(default)]
    paper: String,
    step_size: Quantity,
    components: Vec<ComponentSpec>,
    #[serde(default)]
    connections: Vec<ConnectionSpec>,
    #[serde(default)]
    signals: Vec<SignalSpec>,
    #[serde(default)]
    experiments: BTreeMap<String, ExperimentFile>,
    #[serde(default)]
    variants: Vec<VariantFile>,
    #[serde(default)]
    tracking: Vec<TrackingSpec>,
    #[serde(default = "default_reference_fmu")]
    reference_fmu: String,
}

fn default_reference_fmu() -> String {
    "ReferenceSignals".into()
}

/// A number, or a string with a unit.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
enum Quantity {
    Number(f64),
    Text(String),
}

impl Quantity {
    fn si(&self) -> Result<f64> {
        match self {
            Quantity::Number(v) => Ok(*v),
            Quantity::Text(t) => parse_quantity(t, si::ALL).map_err(Error::Invalid),
        }
    }
}

#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ComponentSpec {
    /// The instance name.
    pub name: String,
    /// The FMU's modelIdentifier.
    pub fmu: String,
    /// Named parameter sets of the FMU the system offers; the first is the
    /// default.
    #[serde(default)]
    pub parameter_sets: Vec<String>,
}

/// An output connected to an input, both as `instance.variable`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    pub from: String,
    pub to: String,
}

/// A reference signal and the inputs its value and derivatives drive.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SignalSpec {
    pub name: String,
    pub value: String,
    #[serde(default)]
    pub derivative: Option<String>,
    #[serde(default)]
    pub second_derivative: Option<String>,
}

/// What the loop must follow: a true-state output against its reference
/// (a declared signal, or another output). Sweeps measure the error.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrackingSpec {
    /// The metric's name in tables (`theta`).
    pub name: String,
    /// The true state, `instance.variable` (`plant.theta`, not a sensor).
    pub output: String,
    /// A declared signal's name or `instance.variable`.
    pub reference: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ExperimentFile {
    #[serde(default)]
    description: String,
    stop_time: Quantity,
    #[serde(default)]
    default: bool,
    #[serde(default)]
    signals: BTreeMap<String, toml::Table>,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct VariantFile {
    key: String,
    label: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
}

/// A parameter value as declared.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A Real (SI), or an Integer where the variable is one: integral
    /// numbers are kept as written so that either type can take them.
    Number(f64),
    Boolean(bool),
    Text(String),
}

impl Value {
    fn from_toml(v: &toml::Value, what: &str) -> Result<Value> {
        Ok(match v {
            toml::Value::Integer(i) => Value::Number(*i as f64),
            toml::Value::Float(f) => Value::Number(*f),
            toml::Value::Boolean(b) => Value::Boolean(*b),
            toml::Value::String(s) => match parse_quantity(s, si::ALL) {
                Ok(x) => Value::Number(x),
                // Not a quantity: a String parameter (a file name, say).
                Err(_) if !s.trim_start().starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.') => {
                    Value::Text(s.clone())
                }
                Err(e) => return Err(Error::Invalid(format!("{what}: {e}"))),
            },
            other => return Err(Error::Invalid(format!("{what}: `{other}` is not a number, Boolean or string"))),
        })
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            Value::Boolean(b) => Some(if *b { 1.0 } else { 0.0 }),
            Value::Text(_) => None,
        }
    }
}

/// An experiment: how long it runs, the shape of each signal, and
/// parameter values (`instance.variable` → value).
#[derive(Clone, Debug, PartialEq)]
pub struct ExperimentSpec {
    pub name: String,
    pub description: String,
    pub stop_time: f64,
    pub default: bool,
    pub signals: Vec<(String, Shape)>,
    pub parameters: Vec<(String, Value)>,
}

/// A named variant of the system (`instance.variable` → value), such as a
/// controller mode.
#[derive(Clone, Debug, PartialEq)]
pub struct VariantSpec {
    pub key: String,
    pub label: String,
    pub description: String,
    pub parameters: Vec<(String, Value)>,
}

/// A system, checked for its internal consistency.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemSpec {
    pub name: String,
    pub description: String,
    pub paper: String,
    pub step_size: f64,
    pub components: Vec<ComponentSpec>,
    pub connections: Vec<ConnectionSpec>,
    pub signals: Vec<SignalSpec>,
    pub experiments: Vec<ExperimentSpec>,
    pub variants: Vec<VariantSpec>,
    /// What the closed loop must follow.
    pub tracking: Vec<TrackingSpec>,
    /// The FMU that produces the signals in the .ssp, for masters without a
    /// signal generator.
    pub reference_fmu: String,
}

/// The instance name of the reference component in the .ssp.
pub const REFERENCE_COMPONENT: &str = "reference";

/// Splits `instance.variable`.
pub fn split(path: &str) -> Result<(&str, &str)> {
    path.split_once('.').filter(|(a, b)| !a.is_empty() && !b.is_empty()).ok_or_else(|| Error::NotAPath { path: path.to_owned() })
}

fn parameters(map: &BTreeMap<String, toml::Value>, what: &str) -> Result<Vec<(String, Value)>> {
    map.iter().map(|(k, v)| Ok((k.clone(), Value::from_toml(v, &format!("{what}: `{k}`"))?))).collect()
}

fn shape(table: &toml::Table, what: &str) -> Result<Shape> {
    // Numbers with units become SI numbers; `kind` and `file` stay text.
    let mut converted = toml::Table::new();
    for (k, v) in table {
        let v = match (k.as_str(), v) {
            ("kind" | "file", _) => v.clone(),
            (_, toml::Value::String(s)) => {
                toml::Value::Float(parse_quantity(s, si::ALL).map_err(|e| Error::Invalid(format!("{what}: `{k}`: {e}")))?)
            }
            (_, toml::Value::Integer(i)) => toml::Value::Float(*i as f64),
            _ => v.clone(),
        };
        converted.insert(k.clone(), v);
    }
    let shape: Shape = toml::Value::Table(converted).try_into().map_err(|e| Error::Invalid(format!("{what}: {e}")))?;
    shape.check().map_err(|e| Error::Invalid(format!("{what}: {e}")))?;
    Ok(shape)
}

impl SystemSpec {
    /// Parses and checks a declaration; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<SystemSpec> {
        let f: File = toml::from_str(text).map_err(|e| Error::Toml { origin: origin.to_owned(), source: Box::new(e) })?;
        let err = |e: Error| Error::Declaration { origin: origin.to_owned(), source: Box::new(e) };
        let mut experiments = Vec::new();
        for (name, e) in &f.experiments {
            let what = format!("experiment `{name}`");
            let signals = e
                .signals
                .iter()
                .map(|(s, t)| Ok((s.clone(), shape(t, &format!("{what}, signal `{s}`"))?)))
                .collect::<Result<Vec<_>>>()
                .map_err(err)?;
            experiments.push(ExperimentSpec {
                name: name.clone(),
                description: e.description.clone(),
                stop_time: e.stop_time.si().map_err(|e| err(Error::Invalid(format!("{what}: stop_time: {e}"))))?,
                default: e.default,
                signals,
                parameters: parameters(&e.parameters, &what).map_err(err)?,
            });
        }
        let variants = f
            .variants
            .iter()
            .map(|v| {
                Ok(VariantSpec {
                    key: v.key.clone(),
                    label: v.label.clone(),
                    description: v.description.clone(),
                    parameters: parameters(&v.parameters, &format!("variant `{}`", v.key))?,
                })
            })
            .collect::<Result<Vec<_>>>()
            .map_err(err)?;
        let spec = SystemSpec {
            name: f.name,
            description: f.description,
            paper: f.paper,
            step_size: f.step_size.si().map_err(|e| err(Error::Invalid(format!("step_size: {e}"))))?,
            components: f.components,
            connections: f.connections,
            signals: f.signals,
            experiments,
            variants,
            tracking: f.tracking,
            reference_fmu: f.reference_fmu,
        };
        spec.check().map_err(err)?;
        Ok(spec)
    }

    /// Consistency that needs no FMU: unique names, known instances, every
    /// experiment shapes every signal.
    fn check(&self) -> Result<()> {
        if !(self.step_size > 0.0 && self.step_size.is_finite()) {
            return Err(Error::Invalid(format!("step_size = {} must be a positive number", self.step_size)));
        }
        for (i, c) in self.components.iter().enumerate() {
            if c.name == REFERENCE_COMPONENT || self.components[..i].iter().any(|d| d.name == c.name) {
                return Err(Error::Invalid(format!("component name `{}` is used twice or reserved", c.name)));
            }
        }
        let known = |path: &str| -> Result<()> {
            let (inst, _) = split(path)?;
            self.component(inst).map(|_| ()).ok_or_else(|| Error::Invalid(format!("`{path}`: no component `{inst}`")))
        };
        for c in &self.connections {
            known(&c.from)?;
            known(&c.to)?;
            if split(&c.from)?.0 == split(&c.to)?.0 {
                return Err(Error::Invalid(format!("connection {} -> {}: an FMU's output to its own input", c.from, c.to)));
            }
        }
        for s in &self.signals {
            for t in [Some(&s.value), s.derivative.as_ref(), s.second_derivative.as_ref()].into_iter().flatten() {
                known(t)?;
            }
        }
        if self.experiments.iter().filter(|e| e.default).count() > 1 {
            return Err(Error::Invalid("more than one experiment is the default".into()));
        }
        for e in &self.experiments {
            if !(e.stop_time > 0.0 && e.stop_time.is_finite()) {
                return Err(Error::Invalid(format!("experiment `{}`: stop_time = {} must be a positive number", e.name, e.stop_time)));
            }
            for s in &self.signals {
                if !e.signals.iter().any(|(n, _)| *n == s.name) {
                    return Err(Error::Invalid(format!("experiment `{}` gives no shape for signal `{}`", e.name, s.name)));
                }
            }
            for (n, _) in &e.signals {
                if !self.signals.iter().any(|s| s.name == *n) {
                    return Err(Error::Invalid(format!("experiment `{}`: `{n}` is not a declared signal", e.name)));
                }
            }
            for (p, _) in &e.parameters {
                known(p)?;
            }
        }
        for (i, t) in self.tracking.iter().enumerate() {
            if self.tracking[..i].iter().any(|u| u.name == t.name) {
                return Err(Error::Invalid(format!("tracking name `{}` is used twice", t.name)));
            }
            known(&t.output)?;
            if !self.signals.iter().any(|s| s.name == t.reference) {
                known(&t.reference).map_err(|_| {
                    Error::Invalid(format!(
                        "tracking `{}`: reference `{}` is neither a declared signal nor a component's variable",
                        t.name, t.reference
                    ))
                })?;
            }
        }
        for (i, v) in self.variants.iter().enumerate() {
            if self.variants[..i].iter().any(|w| w.key == v.key) {
                return Err(Error::Invalid(format!("variant key `{}` is used twice", v.key)));
            }
            for (p, _) in &v.parameters {
                known(p)?;
            }
        }
        Ok(())
    }

    pub fn component(&self, name: &str) -> Option<&ComponentSpec> {
        self.components.iter().find(|c| c.name == name)
    }

    pub fn experiment(&self, name: &str) -> Result<&ExperimentSpec> {
        self.experiments.iter().find(|e| e.name == name).ok_or_else(|| {
            let has = self.experiments.iter().map(|e| e.name.clone()).collect();
            Error::NoExperiment { system: self.name.clone(), name: name.to_owned(), has }
        })
    }

    /// The experiment marked `default`, or the first.
    pub fn default_experiment(&self) -> Option<&ExperimentSpec> {
        self.experiments.iter().find(|e| e.default).or(self.experiments.first())
    }

    pub fn variant(&self, key: &str) -> Result<&VariantSpec> {
        self.variants.iter().find(|v| v.key == key).ok_or_else(|| {
            let keys = self.variants.iter().map(|v| v.key.clone()).collect();
            Error::NoVariant { system: self.name.clone(), key: key.to_owned(), keys }
        })
    }

    /// The component's default parameter set, and whether `set` is one it
    /// offers (`None`: the default).
    pub fn parameter_set<'a>(&'a self, component: &str, set: Option<&'a str>) -> Result<Option<&'a str>> {
        let c = self.component(component).ok_or_else(|| Error::NoComponent { component: component.to_owned() })?;
        match set {
            None => Ok(c.parameter_sets.first().map(String::as_str)),
            Some(s) if c.parameter_sets.iter().any(|x| x == s) => Ok(Some(s)),
            Some(s) => Err(Error::NoParameterSet { component: c.name.clone(), set: s.to_owned(), offered: c.parameter_sets.clone() }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXAMPLE: &str = r#"
        name = "Loop"
        description = "a test"
        step_size = "1 ms"
        [[components]]
        name = "c"
        fmu = "C"
        [[components]]
        name = "p"
        fmu = "P"
        parameter_sets = ["A", "B"]
        [[connections]]
        from = "p.y"
        to = "c.y"
        [[signals]]
        name = "r"
        value = "c.r"
        derivative = "c.r_der"
        [experiments.step]
        stop_time = 20
        default = true
        signals.r = { kind = "smooth_step", from = "-15 deg", to = "-5 deg", t0 = "5 s", tau = "40 ms" }
        parameters = { "p.start" = "-15 deg", "c.mode" = 2 }
        [[variants]]
        key = "pi"
        label = "PI"
        parameters = { "c.mode" = 1 }
    "#;

    #[test]
    fn a_declaration_reads_in_si() {
        let s = SystemSpec::parse(EXAMPLE, "example").unwrap();
        assert_eq!(s.step_size, 1e-3);
        let e = s.default_experiment().unwrap();
        let deg = std::f64::consts::PI / 180.0;
        assert_eq!(e.signals[0].1, Shape::SmoothStep { from: -15.0 * deg, to: -5.0 * deg, t0: 5.0, tau: 0.04 });
        assert!(e.parameters.contains(&("p.start".into(), Value::Number(-15.0 * deg))));
        assert_eq!(s.variant("pi").unwrap().parameters, vec![("c.mode".into(), Value::Number(1.0))]);
        assert_eq!(s.parameter_set("p", None).unwrap(), Some("A"));
        let e = s.parameter_set("p", Some("X")).unwrap_err();
        assert!(e.to_string().contains("choose from: A, B"), "{e}");
        assert!(s.variant("nope").unwrap_err().to_string().contains("choose from: pi"));
    }

    #[test]
    fn inconsistencies_are_named() {
        let cases = [
            (EXAMPLE.replace("to = \"c.y\"", "to = \"q.y\""), "no component `q`"),
            (EXAMPLE.replace("to = \"c.y\"", "to = \"p.u\""), "its own input"),
            (EXAMPLE.replace("signals.r =", "signals.s ="), "gives no shape for signal `r`"),
            (EXAMPLE.replace("tau = \"40 ms\"", "tau = \"0 s\""), "`tau` = 0"),
            (EXAMPLE.replace("\"-15 deg\", to", "\"-15 furlong\", to"), "unknown unit `furlong`"),
            (EXAMPLE.replace("step_size = \"1 ms\"", "step_size = -1"), "step_size"),
            (EXAMPLE.replace("name = \"p\"", "name = \"c\""), "used twice"),
        ];
        for (text, words) in cases {
            let e = SystemSpec::parse(&text, "example").unwrap_err();
            assert!(e.to_string().contains(words), "{e} does not say {words}");
        }
    }
}
