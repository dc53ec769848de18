//! Reading SSP parameter files (.ssv): name → value, Real values in SI.

use serde::Deserialize;

#[derive(Deserialize)]
struct ParameterSet {
    #[serde(rename = "Parameters")]
    parameters: Parameters,
}

#[derive(Deserialize)]
struct Parameters {
    #[serde(rename = "Parameter", default)]
    parameter: Vec<Parameter>,
}

#[derive(Deserialize)]
struct Parameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real")]
    real: Option<Value<f64>>,
    #[serde(rename = "Integer")]
    integer: Option<Value<i64>>,
}

#[derive(Deserialize)]
struct Value<T> {
    #[serde(rename = "@value")]
    value: T,
}

/// A parameter value from an .ssv file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParameterValue {
    Real(f64),
    Integer(i64),
}

/// The parameters of an .ssv file. quick-xml matches element names without
/// their namespace prefix, so ssv:Parameter and Parameter both work.
pub fn read(text: &str) -> Result<Vec<(String, ParameterValue)>, String> {
    let set: ParameterSet = quick_xml::de::from_str(text).map_err(|e| format!(".ssv: {e}"))?;
    set.parameters
        .parameter
        .into_iter()
        .map(|p| match (p.real, p.integer) {
            (Some(r), None) => Ok((p.name, ParameterValue::Real(r.value))),
            (None, Some(i)) => Ok((p.name, ParameterValue::Integer(i.value))),
            _ => Err(format!(".ssv: parameter `{}` must have one Real or Integer value", p.name)),
        })
        .collect()
}
