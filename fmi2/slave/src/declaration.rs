//! Building an FMU's variable table in a const: the one declaration style
//! of every FMU. Variables and tables of physical parameters (`parameters`)
//! are added in value-reference order, and the build stops if a variable's
//! value reference is not its position, so the named constants a model
//! indexes its values with cannot drift from the table.

use crate::values::Vr;
use crate::variables::{Kind, Variable};
use parameters::{Meta, Parameter};

/// A table of `N` variables under construction.
#[derive(Debug)]
pub struct Declaration<const N: usize> {
    vars: [Variable; N],
    next: usize,
}

/// A placeholder for the slots not yet filled.
const EMPTY: Variable = Variable::real(0, "");

impl<const N: usize> Declaration<N> {
    pub const fn new() -> Self {
        Declaration { vars: [EMPTY; N], next: 0 }
    }

    /// The value reference the next variable gets.
    pub const fn next(&self) -> Vr {
        self.next as Vr
    }

    /// Appends `vars`; each one's value reference must be its position.
    pub const fn variables(mut self, vars: &[Variable]) -> Self {
        let mut i = 0;
        while i < vars.len() {
            assert!(vars[i].vr as usize == self.next, "a variable's value reference is not its position in the declaration");
            self.vars[self.next] = vars[i];
            self.next += 1;
            i += 1;
        }
        self
    }

    /// Appends every parameter of `table` as a fixed parameter, numbered on.
    pub const fn parameters<P>(mut self, table: &[Parameter<P>]) -> Self {
        let mut i = 0;
        while i < table.len() {
            self.vars[self.next] = Variable::declared(self.next as Vr, &table[i]);
            self.next += 1;
            i += 1;
        }
        self
    }

    /// The table; every slot must be filled.
    pub const fn done(self) -> [Variable; N] {
        assert!(self.next == N, "the declaration's length is not the number of variables added");
        self.vars
    }
}

impl<const N: usize> Default for Declaration<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl Variable {
    /// The fixed parameter `p` at value reference `vr`.
    pub const fn declared<P>(vr: Vr, p: &Parameter<P>) -> Variable {
        Variable::from_meta(vr, &p.meta, p.start)
    }

    /// A fixed parameter with declaration `m` and default `start`.
    pub const fn from_meta(vr: Vr, m: &Meta, start: f64) -> Variable {
        let mut v = match m.kind {
            parameters::Kind::Real => Variable::real(vr, m.name),
            parameters::Kind::Integer => Variable::integer(vr, m.name),
            parameters::Kind::Boolean => Variable::boolean(vr, m.name),
        };
        v = v.parameter(start).describe(m.description).source(m.source);
        v.choices = m.choices;
        if matches!(v.kind, Kind::Boolean) {
            return v; // FMI gives a Boolean no range, unit or nominal
        }
        if m.min.is_finite() {
            v = v.min(m.min);
        }
        if m.max.is_finite() {
            v = v.max(m.max);
        }
        if let Some(u) = m.unit {
            if matches!(v.kind, Kind::Real) {
                v = v.unit(u);
            }
        }
        if let Some(d) = m.display {
            v = v.display(d);
        }
        if let Some(n) = m.nominal {
            v = v.nominal(n);
        }
        v
    }
}
