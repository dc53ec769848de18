//! The declaration of an FMU's variables: the one source from which value
//! references, access checks, units and modelDescription.xml are derived.
//!
//! A model declares a `static` array of [`Variable`] built with the `const`
//! builder methods below. The value reference of a variable is its index in
//! that array; [`check_declaration`] enforces this and the standard's rules on
//! causality, variability, initial and start.

use crate::state::State;
use parameters::Choices;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    pub const fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub const fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub const fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub const fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// One scalar variable. Integer and Boolean start/min/max are stored as f64
/// (exact for every i32) so that one struct serves all kinds; a String
/// variable's start is `start_text`.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` writes no `initial` attribute (inputs, and where the standard's
    /// default applies).
    pub initial: Option<Initial>,
    pub description: &'static str,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub start: Option<f64>,
    /// Start value of a String variable.
    pub start_text: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// Provenance of the default value (paper, spec section); documentation only.
    pub source: &'static str,
    /// The items of an Integer selector: declared as an FMI Enumeration of
    /// this type, read and written with fmi2Get/SetInteger (FMI 2.0 §2.2.3).
    pub choices: Option<&'static Choices>,
}

impl Variable {
    const fn new(vr: u32, name: &'static str, kind: Kind) -> Variable {
        Variable {
            name,
            vr,
            kind,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            description: "",
            unit: None,
            display_unit: None,
            start: None,
            start_text: None,
            min: None,
            max: None,
            nominal: None,
            source: "",
            choices: None,
        }
    }

    pub const fn real(vr: u32, name: &'static str) -> Variable {
        Variable::new(vr, name, Kind::Real)
    }
    pub const fn integer(vr: u32, name: &'static str) -> Variable {
        Variable::new(vr, name, Kind::Integer).discrete()
    }
    /// A selector: an Integer whose values are the codes of `choices`,
    /// declared as an Enumeration.
    pub const fn enumeration(vr: u32, name: &'static str, choices: &'static Choices) -> Variable {
        let (lo, hi) = choices.bounds();
        let mut v = Variable::integer(vr, name).range(lo as f64, hi as f64);
        v.choices = Some(choices);
        v
    }
    pub const fn boolean(vr: u32, name: &'static str) -> Variable {
        Variable::new(vr, name, Kind::Boolean).discrete()
    }
    /// A fixed String parameter with its default (a file name, say).
    pub const fn string_parameter(vr: u32, name: &'static str, start: &'static str) -> Variable {
        let mut v = Variable::new(vr, name, Kind::String).discrete();
        v.causality = Causality::Parameter;
        v.variability = Variability::Fixed;
        v.initial = Some(Initial::Exact);
        v.start_text = Some(start);
        v
    }

    /// An input with its start value (the standard requires one).
    pub const fn input(mut self, start: f64) -> Variable {
        self.causality = Causality::Input;
        self.start = Some(start);
        self.initial = None;
        self
    }
    /// An output computed by the model (initial = calculated, no start).
    pub const fn output(mut self) -> Variable {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self.start = None;
        self
    }
    /// A fixed parameter with its default value.
    pub const fn parameter(mut self, start: f64) -> Variable {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self.start = Some(start);
        self
    }
    /// A parameter that may also be changed between communication steps.
    pub const fn tunable(mut self) -> Variable {
        self.variability = Variability::Tunable;
        self
    }
    pub const fn discrete(mut self) -> Variable {
        self.variability = Variability::Discrete;
        self
    }
    pub const fn describe(mut self, text: &'static str) -> Variable {
        self.description = text;
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Variable {
        self.unit = Some(unit);
        self
    }
    pub const fn display(mut self, display_unit: &'static str) -> Variable {
        self.display_unit = Some(display_unit);
        self
    }
    pub const fn min(mut self, v: f64) -> Variable {
        self.min = Some(v);
        self
    }
    pub const fn max(mut self, v: f64) -> Variable {
        self.max = Some(v);
        self
    }
    pub const fn range(self, min: f64, max: f64) -> Variable {
        self.min(min).max(max)
    }
    pub const fn nominal(mut self, v: f64) -> Variable {
        self.nominal = Some(v);
        self
    }
    pub const fn source(mut self, s: &'static str) -> Variable {
        self.source = s;
        self
    }

    /// Whether the standard lets the master set this variable in `state`
    /// (FMI 2.0 §4.2.4, footnotes on fmi2SetXXX).
    pub fn settable_in(&self, state: State) -> bool {
        let has_start_value = matches!(self.initial, Some(Initial::Exact | Initial::Approx));
        match state {
            State::Instantiated => self.variability != Variability::Constant && (has_start_value || self.causality == Causality::Input),
            State::InitializationMode => {
                self.variability != Variability::Constant && (self.initial == Some(Initial::Exact) || self.causality == Causality::Input)
            }
            State::StepComplete => {
                self.causality == Causality::Input || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    /// A short reason why `settable_in` is false, for the log.
    pub fn why_not_settable(&self, state: State) -> &'static str {
        match (self.causality, self.variability, state) {
            (Causality::Output, _, _) => "it is an output",
            (Causality::CalculatedParameter, _, _) => "it is a calculated parameter",
            (Causality::Local, _, _) => "it is a calculated local variable",
            (_, Variability::Constant, _) => "it is a constant",
            (Causality::Parameter, Variability::Fixed, State::StepComplete) => "it is a fixed parameter and initialization has ended",
            _ => "the standard does not allow it in this state",
        }
    }
}

/// Checks a declaration against the rules this layer and the standard rely
/// on. Called by the tests of every model and by the XML generator.
pub fn check_declaration(vars: &[Variable], units: &[crate::units::Unit]) -> Result<(), String> {
    for (i, v) in vars.iter().enumerate() {
        let here = format!("variable `{}` (index {i})", v.name);
        if v.vr as usize != i {
            return Err(format!("{here}: value reference {} must equal its index", v.vr));
        }
        if v.name.is_empty() || v.description.is_empty() {
            return Err(format!("{here}: needs a name and a description"));
        }
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(format!("{here}: duplicate name"));
        }
        let needs_start = v.causality == Causality::Input
            || matches!(v.initial, Some(Initial::Exact | Initial::Approx))
            || v.causality == Causality::Parameter;
        let has_start = if v.kind == Kind::String { v.start_text.is_some() } else { v.start.is_some() };
        if needs_start != has_start {
            return Err(format!("{here}: start must be given exactly when the standard requires it"));
        }
        // Combinations of FMI 2.0 Table 1 (causality x variability).
        use Variability as Va;
        let ok = match v.causality {
            Causality::Parameter | Causality::CalculatedParameter => matches!(v.variability, Va::Fixed | Va::Tunable),
            Causality::Input => matches!(v.variability, Va::Discrete | Va::Continuous),
            Causality::Output => matches!(v.variability, Va::Constant | Va::Discrete | Va::Continuous),
            Causality::Local => true,
        };
        if !ok {
            return Err(format!("{here}: causality {} with variability {} is not allowed", v.causality.name(), v.variability.name()));
        }
        if v.kind != Kind::Real && v.variability == Variability::Continuous {
            return Err(format!("{here}: only Real variables can be continuous"));
        }
        if v.kind != Kind::Real && (v.unit.is_some() || v.nominal.is_some()) {
            return Err(format!("{here}: unit and nominal are Real attributes"));
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                return Err(format!("{here}: min {lo} > max {hi}"));
            }
        }
        if let Some(s) = v.start {
            if v.min.is_some_and(|lo| s < lo) || v.max.is_some_and(|hi| s > hi) {
                return Err(format!("{here}: start {s} outside [min, max]"));
            }
            if v.kind != Kind::Real && s.fract() != 0.0 {
                return Err(format!("{here}: start {s} is not an integer"));
            }
        }
        if let Some(c) = v.choices {
            if v.kind != Kind::Integer {
                return Err(format!("{here}: only an Integer can be an enumeration"));
            }
            if let Some(d) = c.defect() {
                return Err(format!("{here}: {d}"));
            }
            if vars.iter().any(|w| w.name == c.type_name) {
                return Err(format!("{here}: its type `{}` has the name of a variable", c.type_name));
            }
            let clash = vars[..i].iter().filter_map(|w| w.choices).any(|d| d.type_name == c.type_name && d != c);
            if clash {
                return Err(format!("{here}: another enumeration is also named `{}`", c.type_name));
            }
            if let Some(s) = v.start.filter(|&s| c.by_value(s as i32).is_none()) {
                return Err(format!("{here}: start {s} is not one of its items ({})", c.listing()));
            }
        }
        if v.display_unit.is_some() && v.unit.is_none() {
            return Err(format!("{here}: a display unit needs a unit"));
        }
        if let Some(u) = v.unit {
            if !crate::units::is_known(units, u, v.display_unit) {
                return Err(format!("{here}: unit `{u}` (display {:?}) is not in the model's unit list", v.display_unit));
            }
        }
    }
    Ok(())
}
