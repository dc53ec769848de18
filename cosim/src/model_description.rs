//! Reading modelDescription.xml of any FMI 2.0 FMU (serde + quick-xml).
//! Only what a co-simulation master needs; unknown elements are ignored.

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", default)]
    pub unit_definitions: UnitDefinitions,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
}

#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default = "one")]
    pub factor: f64,
    #[serde(rename = "@offset", default)]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@causality", default = "local")]
    pub causality: String,
    #[serde(rename = "@variability", default = "continuous")]
    pub variability: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "Real")]
    pub real: Option<RealAttributes>,
    #[serde(rename = "Integer")]
    integer: Option<Start>,
    #[serde(rename = "Boolean")]
    boolean: Option<Start>,
    #[serde(rename = "String")]
    string: Option<Start>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<Start>,
}

fn local() -> String {
    "local".into()
}
fn continuous() -> String {
    "continuous".into()
}

#[derive(Debug, Clone, Deserialize)]
pub struct RealAttributes {
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
struct Start {
    #[serde(rename = "@start")]
    #[allow(dead_code)]
    start: Option<String>,
}

impl ScalarVariable {
    pub fn kind(&self) -> Type {
        if self.real.is_some() {
            Type::Real
        } else if self.integer.is_some() {
            Type::Integer
        } else if self.boolean.is_some() {
            Type::Boolean
        } else if self.enumeration.is_some() {
            Type::Enumeration
        } else {
            let _ = &self.string;
            Type::String
        }
    }
    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref().and_then(|r| r.unit.as_deref())
    }
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// Converts `value` given in `unit` (a display unit of the variable's
    /// unit, or the unit itself) to the variable's SI value.
    pub fn to_si(&self, var: &ScalarVariable, value: f64, unit: &str) -> Result<f64, String> {
        let base = var.unit().unwrap_or("");
        if unit.is_empty() || unit == base {
            return Ok(value);
        }
        let def = self.unit_definitions.units.iter().find(|u| u.name == base);
        match def.and_then(|d| d.display_units.iter().find(|du| du.name == unit)) {
            Some(du) => Ok((value - du.offset) / du.factor),
            None => Err(format!(
                "`{}` has unit `{base}`; `{unit}` is not one of its display units",
                var.name
            )),
        }
    }

    /// An SI value in the variable's display unit, for reports: (value, unit).
    pub fn to_display(&self, var: &ScalarVariable, si: f64) -> (f64, String) {
        let base = var.unit().unwrap_or("").to_owned();
        let shown = var.real.as_ref().and_then(|r| r.display_unit.clone());
        let def = self.unit_definitions.units.iter().find(|u| u.name == base);
        match (shown, def) {
            (Some(d), Some(u)) => match u.display_units.iter().find(|du| du.name == d) {
                Some(du) => (du.factor * si + du.offset, d),
                None => (si, base),
            },
            _ => (si, base),
        }
    }
}
