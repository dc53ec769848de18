//! modelDescription.xml, generated from the model's declaration with serde
//! and quick-xml. Field order follows the element order of the FMI 2.0 XSD
//! (fmi2ModelDescription.xsd).

use crate::guid;
use crate::log;
use crate::model::ModelInfo;
use crate::units;
use crate::variables::{Causality, Initial, Kind, Variable, check_declaration};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct ModelDescriptionXml<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulationXml<'a>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitionsXml,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategoriesXml,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariablesXml<'a>,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructureXml,
}

/// The capability flags. Each one states what `abi` and `instance` really do.
#[derive(Serialize)]
struct CoSimulationXml<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitionsXml {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none")]
    base: Option<BaseUnitXml>,
    #[serde(rename = "DisplayUnit")]
    display: Vec<DisplayUnitXml>,
}

/// The BaseUnit element, shared with SSP files (same attributes); zero
/// exponents are left out (their default).
#[derive(Serialize)]
pub struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "is_zero")]
    mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "is_zero")]
    cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

impl From<units::Exponents> for BaseUnitXml {
    fn from(e: units::Exponents) -> BaseUnitXml {
        BaseUnitXml { kg: e[0], m: e[1], s: e[2], a: e[3], k: e[4], mol: e[5], cd: e[6], rad: e[7] }
    }
}

#[derive(Serialize)]
struct DisplayUnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: f64,
    #[serde(rename = "@offset", skip_serializing_if = "is_zero_f")]
    offset: f64,
}

fn is_zero_f(v: &f64) -> bool {
    *v == 0.0
}

#[derive(Serialize)]
struct LogCategoriesXml {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml>,
}

#[derive(Serialize)]
struct CategoryXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariablesXml<'a> {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariableXml<'a>>,
}

#[derive(Serialize)]
struct ScalarVariableXml<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@causality")]
    causality: &'a str,
    #[serde(rename = "@variability")]
    variability: &'a str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'a str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml<'a>>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerXml>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<BooleanXml>,
}

#[derive(Serialize)]
struct RealXml<'a> {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'a str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'a str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<f64>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
}

#[derive(Serialize)]
struct IntegerXml {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct BooleanXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct ModelStructureXml {
    #[serde(rename = "Outputs")]
    outputs: UnknownsXml,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: UnknownsXml,
}

#[derive(Serialize)]
struct UnknownsXml {
    #[serde(rename = "Unknown")]
    unknowns: Vec<UnknownXml>,
}

#[derive(Serialize)]
struct UnknownXml {
    #[serde(rename = "@index")]
    index: usize,
    /// `Some("")`: depends on no input at the same instant (no direct
    /// feedthrough). `None`: attribute omitted, i.e. may depend on all knowns.
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

fn scalar_variable(v: &Variable) -> ScalarVariableXml<'_> {
    let as_int = |x: Option<f64>| x.map(|f| f as i32);
    ScalarVariableXml {
        name: v.name,
        value_reference: v.vr,
        description: v.description,
        causality: v.causality.name(),
        variability: v.variability.name(),
        initial: v.initial.map(Initial::name),
        real: (v.kind == Kind::Real).then_some(RealXml {
            unit: v.unit,
            display_unit: v.display_unit,
            min: v.min,
            max: v.max,
            nominal: v.nominal,
            start: v.start,
        }),
        integer: (v.kind == Kind::Integer).then(|| IntegerXml {
            min: as_int(v.min),
            max: as_int(v.max),
            start: as_int(v.start),
        }),
        boolean: (v.kind == Kind::Boolean).then_some(BooleanXml { start: v.start.map(|s| s != 0.0) }),
    }
}

/// Generates modelDescription.xml for `info`. Fails if the declaration breaks
/// a rule of the standard.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    check_declaration(info.variables, units::is_known)?;
    let vars = info.variables;
    let mut used_units: Vec<&'static units::Unit> = Vec::new();
    for v in vars {
        if let Some(u) = v.unit.and_then(units::find) {
            if !used_units.iter().any(|x| x.name == u.name) {
                used_units.push(u);
            }
        }
    }
    let input_indices: Vec<String> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let output_deps = if info.outputs_depend_on_inputs { input_indices.join(" ") } else { String::new() };

    let doc = ModelDescriptionXml {
        fmi_version: "2.0",
        model_name: info.model_identifier,
        guid: guid::guid(info),
        description: info.description,
        author: info.author,
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: format!("fmi2-slave {} (Rust)", env!("CARGO_PKG_VERSION")),
        variable_naming_convention: "flat",
        number_of_event_indicators: 0,
        co_simulation: CoSimulationXml {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: info.can_interpolate_inputs,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        unit_definitions: UnitDefinitionsXml {
            units: used_units
                .iter()
                .map(|u| UnitXml {
                    name: u.name,
                    base: u.base.map(BaseUnitXml::from),
                    display: u
                        .display
                        .iter()
                        .map(|d| DisplayUnitXml { name: d.name, factor: d.factor, offset: d.offset })
                        .collect(),
                })
                .collect(),
        },
        log_categories: LogCategoriesXml {
            categories: log::category_names().map(|(name, description)| CategoryXml { name, description }).collect(),
        },
        default_experiment: DefaultExperimentXml {
            start_time: info.default_start_time,
            stop_time: info.default_stop_time,
            step_size: info.default_step_size,
        },
        model_variables: ModelVariablesXml { variables: vars.iter().map(scalar_variable).collect() },
        model_structure: ModelStructureXml {
            outputs: UnknownsXml {
                unknowns: vars
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.causality == Causality::Output)
                    .map(|(i, _)| UnknownXml { index: i + 1, dependencies: Some(output_deps.clone()) })
                    .collect(),
            },
            // Outputs and calculated parameters computed during initialization
            // (FMI 2.0 §2.2.8); they may depend on every parameter and input.
            initial_unknowns: UnknownsXml {
                unknowns: vars
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| {
                        (v.causality == Causality::Output
                            && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                            || v.causality == Causality::CalculatedParameter
                    })
                    .map(|(i, _)| UnknownXml { index: i + 1, dependencies: None })
                    .collect(),
            },
        },
    };

    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser).map_err(|e| format!("XML serialisation failed: {e}"))?;
    Ok(format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"))
}
