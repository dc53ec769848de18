//! What a parameter is, apart from the field it sets.

use crate::Choices;

/// The FMI type the parameter is declared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    /// Integral values only (a count, or the code of an alternative).
    Integer,
    /// A switch: 0 (false) or 1 (true).
    Boolean,
}

/// A parameter's declaration: everything but its value and field. A
/// physics crate declares it once; every struct that holds the parameter
/// binds the same `Meta` to its own field ([`Meta::of`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meta {
    /// The name in every interface (the paper's symbol).
    pub name: &'static str,
    pub kind: Kind,
    /// The SI unit (`None`: an Integer without unit).
    pub unit: Option<&'static str>,
    /// The unit tools show it in.
    pub display: Option<&'static str>,
    /// The physical range, inclusive; `above_min` excludes `min` itself
    /// (a parameter that must be positive, though no smallest value is
    /// physical).
    pub min: f64,
    pub max: f64,
    pub above_min: bool,
    pub nominal: Option<f64>,
    pub description: &'static str,
    /// Where the value comes from: the paper and place, or `[ASSUMED]`,
    /// `[DERIVED]`, `[CAL]` with the reason.
    pub source: &'static str,
    /// The alternatives of a selector (an Integer whose codes name laws or
    /// devices); `None` for a count or a plain number.
    pub choices: Option<&'static Choices>,
}

impl Meta {
    /// A Real in SI `unit`, unbounded until [`Meta::range`].
    pub const fn real(name: &'static str, unit: &'static str) -> Meta {
        Meta {
            name,
            kind: Kind::Real,
            unit: Some(unit),
            display: None,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            above_min: false,
            nominal: None,
            description: "",
            source: "",
            choices: None,
        }
    }

    /// An Integer (no unit).
    pub const fn integer(name: &'static str) -> Meta {
        Meta { kind: Kind::Integer, unit: None, ..Meta::real(name, "") }
    }

    /// A selector: an Integer whose codes are the items of `choices`.
    pub const fn choice(name: &'static str, choices: &'static Choices) -> Meta {
        let (lo, hi) = choices.bounds();
        Meta { choices: Some(choices), ..Meta::integer(name).range(lo as f64, hi as f64) }
    }

    /// A Boolean (no unit), held as 0 or 1; its field is a `bool` (see
    /// [`crate::flag!`]).
    pub const fn boolean(name: &'static str) -> Meta {
        Meta { kind: Kind::Boolean, unit: None, ..Meta::real(name, "") }.range(0.0, 1.0)
    }

    pub const fn display(mut self, unit: &'static str) -> Meta {
        self.display = Some(unit);
        self
    }

    pub const fn range(mut self, min: f64, max: f64) -> Meta {
        self.min = min;
        self.max = max;
        self
    }

    /// Range `(min, max]`: `min` itself is refused.
    pub const fn above(mut self, min: f64, max: f64) -> Meta {
        self = self.range(min, max);
        self.above_min = true;
        self
    }

    pub const fn nominal(mut self, n: f64) -> Meta {
        self.nominal = Some(n);
        self
    }

    pub const fn describe(mut self, text: &'static str) -> Meta {
        self.description = text;
        self
    }

    pub const fn source(mut self, text: &'static str) -> Meta {
        self.source = text;
        self
    }

    /// This parameter as field `field` of `P` (see [`crate::field!`]).
    pub const fn of<P>(self, field: crate::Field<P>) -> crate::Parameter<P> {
        crate::Parameter { meta: self, start: field.0, get: field.1, set: field.2 }
    }

    /// Why `x` is not a value of this parameter, if it is not.
    pub fn violation(&self, x: f64) -> Option<String> {
        if x.is_nan() {
            Some("must be a number".to_owned())
        } else if self.above_min && x <= self.min {
            Some(format!("must be > {}", self.min))
        } else if x < self.min {
            Some(format!("must be >= {}", self.min))
        } else if x > self.max {
            Some(format!("must be <= {}", self.max))
        } else if self.kind == Kind::Integer && x.fract() != 0.0 {
            Some("must be an integer".to_owned())
        } else if self.kind == Kind::Boolean && x != 0.0 && x != 1.0 {
            Some("must be false (0) or true (1)".to_owned())
        } else {
            self.choices.filter(|c| c.by_value(x as i32).is_none()).map(|c| format!("must be {}", c.listing()))
        }
    }
}
