//! modelDescription.xml of FMI 2.0 (fmi2ModelDescription.xsd), the parts a
//! co-simulation FMU and its master use. Field order is the XSD's element
//! order, so that what is written validates; unknown elements and
//! attributes are ignored when reading, so any FMU's file can be read.

use crate::BaseUnit;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(rename = "@copyright", default, skip_serializing_if = "Option::is_none")]
    pub copyright: Option<String>,
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    #[serde(rename = "@generationTool", default, skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    #[serde(rename = "@generationDateAndTime", default, skip_serializing_if = "Option::is_none")]
    pub generation_date_and_time: Option<String>,
    #[serde(rename = "@variableNamingConvention", default, skip_serializing_if = "Option::is_none")]
    pub variable_naming_convention: Option<String>,
    #[serde(rename = "@numberOfEventIndicators", default, skip_serializing_if = "Option::is_none")]
    pub number_of_event_indicators: Option<u32>,
    #[serde(rename = "CoSimulation", default, skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", default, skip_serializing_if = "Option::is_none")]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories", default, skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment", default, skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// The co-simulation capability flags.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

/// display value = factor · SI value + offset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default = "one")]
    pub factor: f64,
    #[serde(rename = "@offset", default, skip_serializing_if = "is_zero")]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// The declared types. Only Enumeration types are written and read here;
/// a SimpleType of another kind (a Real with a quantity, say) is kept
/// with no items and ignored.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub types: Vec<SimpleType>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<EnumerationType>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Item {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default, skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// The type of a scalar variable, from the element it carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// FMI 2.0 default when absent: local.
    #[serde(rename = "@causality", default = "local")]
    pub causality: String,
    /// FMI 2.0 default when absent: continuous.
    #[serde(rename = "@variability", default = "continuous")]
    pub variability: String,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<String>,
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<RealAttributes>,
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<IntegerAttributes>,
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanAttributes>,
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringAttributes>,
    #[serde(rename = "Enumeration", default, skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<EnumerationAttributes>,
}

fn local() -> String {
    "local".into()
}

fn continuous() -> String {
    "continuous".into()
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealAttributes {
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", default, skip_serializing_if = "Option::is_none")]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<f64>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerAttributes {
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BooleanAttributes {
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringAttributes {
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationAttributes {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: String,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", default, skip_serializing_if = "Option::is_none")]
    pub initial_unknowns: Option<Unknowns>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
    /// `Some("")`: depends on no input at the same instant (no direct
    /// feedthrough). `None`: attribute absent, may depend on all knowns.
    #[serde(rename = "@dependencies", default, skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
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
            Type::String
        }
    }

    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref().and_then(|r| r.unit.as_deref())
    }

    /// The start value as a number (Real, Integer, Boolean as 0/1,
    /// Enumeration), if it has one.
    pub fn numeric_start(&self) -> Option<f64> {
        match self.kind() {
            Type::Real => self.real.as_ref().and_then(|r| r.start),
            Type::Integer => self.integer.as_ref().and_then(|i| i.start).map(f64::from),
            Type::Boolean => self.boolean.as_ref().and_then(|b| b.start).map(|b| if b { 1.0 } else { 0.0 }),
            Type::Enumeration => self.enumeration.as_ref().and_then(|e| e.start).map(f64::from),
            Type::String => None,
        }
    }
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        crate::from_xml(xml, "modelDescription.xml")
    }

    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation.as_ref().map(|c| c.model_identifier.as_str())
    }

    pub fn variables(&self) -> &[ScalarVariable] {
        &self.model_variables.variables
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// The items of an Enumeration variable's type (`None` for any other
    /// variable, or a type this file does not define).
    pub fn items(&self, var: &ScalarVariable) -> Option<&[Item]> {
        let e = var.enumeration.as_ref()?;
        let t = self.type_definitions.as_ref()?.types.iter().find(|t| t.name == e.declared_type)?;
        Some(&t.enumeration.as_ref()?.items)
    }

    /// The code of item `name` of an Enumeration variable.
    pub fn item_value(&self, var: &ScalarVariable, name: &str) -> Option<i32> {
        self.items(var)?.iter().find(|i| i.name == name).map(|i| i.value)
    }

    /// The item of an Enumeration variable that has code `value`.
    pub fn item_of(&self, var: &ScalarVariable, value: i32) -> Option<&Item> {
        self.items(var)?.iter().find(|i| i.value == value)
    }

    fn unit_definition(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.as_ref()?.units.iter().find(|u| u.name == name)
    }

    /// The display units the variable's unit defines, by name.
    pub fn display_units(&self, var: &ScalarVariable) -> Vec<&str> {
        let base = var.unit().unwrap_or("");
        self.unit_definition(base).map_or(Vec::new(), |d| d.display_units.iter().map(|u| u.name.as_str()).collect())
    }

    /// Converts `value` given in `unit` (a display unit of the variable's
    /// unit, or the unit itself, or empty for SI) to the variable's SI value.
    pub fn to_si(&self, var: &ScalarVariable, value: f64, unit: &str) -> Result<f64, String> {
        let base = var.unit().unwrap_or("");
        if unit.is_empty() || unit == base {
            return Ok(value);
        }
        match self.unit_definition(base).and_then(|d| d.display_units.iter().find(|du| du.name == unit)) {
            Some(du) => Ok(crate::units::display_to_si(value, du.factor, du.offset)),
            None => {
                let mut accepted = vec![if base.is_empty() { "(none: a plain number)".to_owned() } else { base.to_owned() }];
                accepted.extend(self.display_units(var).into_iter().map(str::to_owned));
                Err(format!("`{}` has unit `{base}`; `{unit}` is not one of its units (accepted: {})", var.name, accepted.join(", ")))
            }
        }
    }

    /// An SI value in `unit`, one of the display units of the variable's
    /// unit (the inverse of [`ModelDescription::to_si`]); `None` if it is not one.
    pub fn in_unit(&self, var: &ScalarVariable, si: f64, unit: &str) -> Option<f64> {
        let du = self.unit_definition(var.unit().unwrap_or(""))?.display_units.iter().find(|du| du.name == unit)?;
        Some(du.factor * si + du.offset)
    }

    /// An SI value in the variable's display unit, for reports: (value, unit).
    pub fn to_display(&self, var: &ScalarVariable, si: f64) -> (f64, String) {
        let base = var.unit().unwrap_or("").to_owned();
        let shown = var.real.as_ref().and_then(|r| r.display_unit.clone());
        match (shown, self.unit_definition(&base)) {
            (Some(d), Some(u)) => match u.display_units.iter().find(|du| du.name == d) {
                Some(du) => (du.factor * si + du.offset, d),
                None => (si, base),
            },
            _ => (si, base),
        }
    }
}
