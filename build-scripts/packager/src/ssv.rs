//! SSP 1.0 parameter files (.ssv) for a model's named parameter sets.

use fmi2_slave::variables::{Causality, Kind};
use fmi2_slave::{ModelInfo, ParameterSet};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "ssv:ParameterSet")]
struct ParameterSetXml<'a> {
    #[serde(rename = "@xmlns:ssv")]
    ns_ssv: &'a str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "ssv:Parameters")]
    parameters: ParametersXml<'a>,
    #[serde(rename = "ssv:Units")]
    units: UnitsXml<'a>,
}

#[derive(Serialize)]
struct ParametersXml<'a> {
    #[serde(rename = "ssv:Parameter")]
    parameter: Vec<ParameterXml<'a>>,
}

#[derive(Serialize)]
struct ParameterXml<'a> {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml<'a>>,
    #[serde(rename = "ssv:Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerXml>,
}

#[derive(Serialize)]
struct RealXml<'a> {
    #[serde(rename = "@value")]
    value: f64,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'a str>,
}

#[derive(Serialize)]
struct IntegerXml {
    #[serde(rename = "@value")]
    value: i32,
}

#[derive(Serialize)]
struct UnitsXml<'a> {
    #[serde(rename = "ssc:Unit")]
    unit: Vec<UnitXml<'a>>,
}

#[derive(Serialize)]
struct UnitXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "ssc:BaseUnit", skip_serializing_if = "Option::is_none")]
    base: Option<fmi2_slave::xml::BaseUnitXml>,
}

/// The .ssv text of `set`; fails if a name is not a parameter of the model
/// or a value is outside its declared range.
pub fn parameter_file(info: &ModelInfo, set: &ParameterSet) -> Result<String, String> {
    parameter_file_with_prefix(info, set.name, set.description, set.values, "")
}

/// As `parameter_file` for the values given, with every name as `prefix` +
/// name (for system-level parameter sets of an SSP, e.g. "plant.beta_e").
pub fn parameter_file_with_prefix(
    info: &ModelInfo,
    name: &str,
    description: &str,
    values: &[(&str, f64)],
    prefix: &str,
) -> Result<String, String> {
    let set_name = name;
    let mut params = Vec::new();
    let mut units: Vec<&str> = Vec::new();
    for &(name, value) in values {
        let v = info
            .variables
            .iter()
            .find(|v| v.name == name)
            .ok_or(format!("{set_name}: `{name}` is not a variable of {}", info.model_identifier))?;
        if v.causality != Causality::Parameter {
            return Err(format!("{set_name}: `{name}` is not a parameter"));
        }
        if v.min.is_some_and(|lo| value < lo) || v.max.is_some_and(|hi| value > hi) {
            return Err(format!("{set_name}: `{name}` = {value} is outside its declared range"));
        }
        let (real, integer) = match v.kind {
            Kind::Real => (Some(RealXml { value, unit: v.unit }), None),
            Kind::Integer if value.fract() == 0.0 => (None, Some(IntegerXml { value: value as i32 })),
            _ => return Err(format!("{set_name}: `{name}` = {value} does not fit type {}", v.kind.name())),
        };
        if let Some(u) = v.unit {
            if !units.contains(&u) {
                units.push(u);
            }
        }
        params.push(ParameterXml { name: format!("{prefix}{name}"), real, integer });
    }
    let doc = ParameterSetXml {
        ns_ssv: "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
        ns_ssc: "http://ssp-standard.org/SSP1/SystemStructureCommon",
        version: "1.0",
        name: set_name,
        description,
        parameters: ParametersXml { parameter: params },
        units: UnitsXml {
            unit: units
                .iter()
                .map(|&u| UnitXml {
                    name: u,
                    base: fmi2_slave::units::find(u).and_then(|d| d.base).map(Into::into),
                })
                .collect(),
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser).map_err(|e| e.to_string())?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}
