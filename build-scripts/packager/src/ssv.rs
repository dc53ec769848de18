//! SSP parameter files (.ssv) of a model's parameter values, typed and
//! range-checked against its declaration.

use crate::Error;
use fmi2_schema::ssv::{self, Parameter, ParameterValue};
use fmi2_slave::variables::{Causality, Kind};
use fmi2_slave::{ModelInfo, units};
use system_spec::Value;

/// A value of a declared variable as the .ssv needs it; fails if the name
/// is not a parameter of the model, the type does not fit, or the value is
/// outside the declared range.
fn typed(info: &ModelInfo, name: &str, value: &Value, set: &str) -> Result<(ParameterValue, Option<&'static str>), Error> {
    let id = info.model_identifier;
    let v = info.variable(name).ok_or_else(|| Error::Invalid(format!("{set}: `{name}` is not a variable of {id}")))?;
    if v.causality != Causality::Parameter {
        return Err(Error::Invalid(format!("{set}: `{name}` is not a parameter of {id}")));
    }
    if let Some(x) = value.as_f64() {
        if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
            return Err(Error::Invalid(format!("{set}: `{name}` = {x} is outside its declared range")));
        }
    }
    let bad = || Error::Invalid(format!("{set}: `{name}` = {value:?} does not fit type {}", v.kind.name()));
    Ok(match (v.kind, value) {
        (Kind::Real, Value::Number(x)) => (ParameterValue::Real(*x), v.unit),
        (Kind::Integer, Value::Number(x)) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => (ParameterValue::Integer(*x as i32), None),
        // An enumeration item by name. The .ssv holds its code as an
        // ssv:Integer: fmpy's SSP reader (0.3) converts every value of an
        // Enumeration variable with int(), so ssv:Enumeration's item name
        // would fail there.
        (Kind::Integer, Value::Text(t)) => match v.choices.and_then(|c| c.by_name(t)) {
            Some(c) => (ParameterValue::Integer(c.value), None),
            None => {
                let items = v.choices.map_or("none: it is not an enumeration".to_owned(), |c| c.listing());
                return Err(Error::Invalid(format!("{set}: `{name}` has no item `{t}` (its items: {items})")));
            }
        },
        (Kind::Boolean, Value::Boolean(b)) => (ParameterValue::Boolean(*b), None),
        // A declared set holds a Boolean as 0 or 1 (parameters::flag!).
        (Kind::Boolean, Value::Number(x)) if *x == 0.0 || *x == 1.0 => (ParameterValue::Boolean(*x == 1.0), None),
        (Kind::String, Value::Text(t)) => (ParameterValue::String(t.clone()), None),
        _ => return Err(bad()),
    })
}

/// Parameters for one .ssv file, gathered from one or more models.
#[derive(Default)]
pub struct Collected {
    parameters: Vec<Parameter>,
    units: Vec<ssv::Unit>,
}

impl Collected {
    /// Adds `values` of `info`'s variables, with every name as `prefix` +
    /// name (for system-level sets of an SSP, e.g. "plant.beta_e"); `set`
    /// names the file in errors.
    pub fn add(&mut self, info: &ModelInfo, values: &[(String, Value)], prefix: &str, set: &str) -> Result<(), Error> {
        for (n, value) in values {
            let (v, unit) = typed(info, n, value, set)?;
            // A Boolean at its start value false is left out: fmpy (0.3)
            // reads every ssv:Boolean as true (it compares the text with 0.0),
            // so writing `false` would switch the parameter on there. Any
            // master that starts from the FMU's defaults gets the same set.
            let start_false = info.variable(n).is_some_and(|d| d.start == Some(0.0));
            if v == ParameterValue::Boolean(false) && start_false {
                continue;
            }
            // SSP requires a BaseUnit for every Unit, with integer
            // exponents; a unit with none (c_v's m3/(s.V.Pa0.5) has a half
            // power) is left out, and its parameters are written without a
            // unit: their values are in the FMU's declared unit.
            let base = unit.and_then(|u| units::find(info.units, u)).and_then(|d| d.base).map(fmi2_schema::BaseUnit::of);
            let unit = unit.filter(|_| base.is_some());
            if let (Some(u), Some(base)) = (unit, base) {
                if !self.units.iter().any(|x| x.name == u) {
                    self.units.push(ssv::Unit { name: u.into(), base: Some(base) });
                }
            }
            self.parameters.push(Parameter::new(format!("{prefix}{n}"), v, unit.map(Into::into)));
        }
        Ok(())
    }

    pub fn into_file(self, name: &str, description: &str) -> Result<String, Error> {
        fmi2_schema::to_xml(&ssv::ParameterSet::new(name, Some(description.into()), self.parameters, self.units)).map_err(Error::Invalid)
    }
}

/// The .ssv text of `values` for `info`, every name as `prefix` + name.
pub fn parameter_file(info: &ModelInfo, name: &str, description: &str, values: &[(String, Value)], prefix: &str) -> Result<String, Error> {
    let mut c = Collected::default();
    c.add(info, values, prefix, name)?;
    c.into_file(name, description)
}

/// The values of a model's named parameter set.
pub fn set_values(set: &fmi2_slave::ParameterSet) -> Vec<(String, Value)> {
    set.values().into_iter().map(|(n, v)| (n.to_owned(), Value::Number(v))).collect()
}
