//! One declaration per physical parameter.
//!
//! A physics crate declares each parameter of its parameter struct once, as
//! a [`Meta`] (name, unit, display unit, range, description, source) bound
//! to the struct field it reads and writes ([`Parameter`]). A struct lists
//! its parameters in a table ([`Declared::PARAMETERS`]), and everything that
//! used to repeat the names is derived from it:
//!
//! - an FMU's variables (the FMI layer turns each entry into a Variable; the
//!   value references follow the table's order);
//! - the lookup by name ([`Declared::from_lookup`]);
//! - the values of a named set ([`Declared::values`]), which the packager
//!   writes as SSP parameter files;
//! - the range validation ([`Declared::check`]);
//! - the parameter tables of the documentation.
//!
//! The crate knows neither FMI nor any model. [`testing::check_table`]
//! proves a table complete and consistent with its struct.
#![forbid(unsafe_code)]

mod choice;
mod meta;
pub mod testing;

pub use choice::{Choice, Choices};
pub use meta::{Kind, Meta};

/// A parameter bound to the field of `P` it stands for.
pub struct Parameter<P: 'static> {
    pub meta: Meta,
    /// The value in [`Declared::DEFAULTS`]: a constant, because a const
    /// context cannot call `get` (a test checks that the two agree).
    pub start: f64,
    pub get: fn(&P) -> f64,
    pub set: fn(&mut P, f64),
}

// By hand: derive would require `P: Copy`, though only fn pointers to P
// are stored.
impl<P> Clone for Parameter<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for Parameter<P> {}

impl<P> std::fmt::Debug for Parameter<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Parameter").field("name", &self.meta.name).field("start", &self.start).finish()
    }
}

/// The start value, reader and writer of one field, as [`field!`] writes
/// them.
pub type Field<P> = (f64, fn(&P) -> f64, fn(&mut P, f64));

/// `field!(DEFAULTS, path.to.field)`: the [`Field`] of a numeric field,
/// its start read from the constant `DEFAULTS`. Integer fields are
/// converted with `as` both ways (their range keeps them integral).
#[macro_export]
macro_rules! field {
    ($defaults:expr, $($path:tt)+) => {
        ($defaults.$($path)+ as f64, |p| p.$($path)+ as f64, |p, x| p.$($path)+ = x as _)
    };
}

/// `flag!(DEFAULTS, path.to.field)`: the [`Field`] of a `bool` field (a
/// [`Meta::boolean`]), as 0 or 1.
#[macro_export]
macro_rules! flag {
    ($defaults:expr, $($path:tt)+) => {
        ($defaults.$($path)+ as u8 as f64, |p| f64::from(u8::from(p.$($path)+)), |p, x| p.$($path)+ = x != 0.0)
    };
}

/// A parameter outside its declared range.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    pub name: &'static str,
    pub value: f64,
    /// The bound it violates, for example "must be > 0".
    pub limit: String,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter `{}` = {} is invalid: {}", self.name, self.value, self.limit)
    }
}

/// A parameter struct with its one declaration.
///
/// A struct that holds other declared structs (the arm's geometry inside
/// the plant's parameters) declares only its own fields in its table and
/// overrides the three provided methods to take its parts along, with the
/// `own_*` functions for its own table.
pub trait Declared: Sized + 'static {
    /// The values the declared starts are taken from.
    const DEFAULTS: Self;
    /// Every parameter of the struct's own fields, in the order an FMU
    /// numbers them.
    const PARAMETERS: &'static [Parameter<Self>];

    /// The parameters from their names (an FMU's variables, or a model
    /// description with a parameter set); an unknown name is `get`'s error.
    fn from_lookup(get: impl Fn(&str) -> Result<f64, String>) -> Result<Self, String> {
        own_from_lookup(&get)
    }

    /// (name, value) of every parameter: a named set.
    fn values(&self) -> Vec<(&'static str, f64)> {
        own_values(self)
    }

    /// The first parameter outside its declared range, if any.
    fn check(&self) -> Result<(), Violation> {
        own_check(self)
    }
}

/// [`Declared::DEFAULTS`] with every entry of the own table read by name.
pub fn own_from_lookup<P: Declared>(get: &impl Fn(&str) -> Result<f64, String>) -> Result<P, String> {
    let mut p = P::DEFAULTS;
    for par in P::PARAMETERS {
        (par.set)(&mut p, get(par.meta.name)?);
    }
    Ok(p)
}

/// (name, value) of the own table's entries, in table order.
pub fn own_values<P: Declared>(p: &P) -> Vec<(&'static str, f64)> {
    P::PARAMETERS.iter().map(|par| (par.meta.name, (par.get)(p))).collect()
}

/// The first entry of the own table outside its range.
pub fn own_check<P: Declared>(p: &P) -> Result<(), Violation> {
    for par in P::PARAMETERS {
        let x = (par.get)(p);
        if let Some(limit) = par.meta.violation(x) {
            return Err(Violation { name: par.meta.name, value: x, limit });
        }
    }
    Ok(())
}

/// The entry named `name` (a const lookup, for FMUs that declare only some
/// of a table's parameters); a missing name stops the build.
pub const fn find<P>(table: &[Parameter<P>], name: &str) -> Parameter<P> {
    table[position(table, name)]
}

/// The entries of `table` before the one named `name`, and from it on: for
/// an FMU whose own parameters sit between a table's entries (added after
/// them, their value references kept).
pub const fn split<'a, P>(table: &'a [Parameter<P>], name: &str) -> (&'a [Parameter<P>], &'a [Parameter<P>]) {
    table.split_at(position(table, name))
}

/// The index of the entry named `name` in `table`.
pub const fn position<P>(table: &[Parameter<P>], name: &str) -> usize {
    let mut i = 0;
    while i < table.len() {
        if same(table[i].meta.name, name) {
            return i;
        }
        i += 1;
    }
    panic!("no parameter of that name in the table")
}

/// `a == b`, by hand because `==` on strings cannot be called in a const.
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
