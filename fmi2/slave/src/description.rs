//! modelDescription.xml from a model's declaration, and back.
//!
//! [`model_description`] fills the schema types of `fmi2-schema` from a
//! [`ModelInfo`]; the capability flags state what the boundary and the
//! instance really do. [`model_info`] builds a `ModelInfo` from a parsed
//! modelDescription, for a model whose interface comes with its FMU (the
//! bench proxy).

use crate::guid;
use crate::log;
use crate::model::ModelInfo;
use crate::units::{self, DisplayUnit, Unit};
use crate::variables::{Causality, Initial, Kind, Variability, Variable, check_declaration};
use fmi2_schema::BaseUnit;
use fmi2_schema::model_description as md;
use parameters::{Choice, Choices};

/// How selectors (variables with [`Variable::choices`]) are declared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selectors {
    /// As FMI Enumerations of their own types: what the standard offers
    /// and what tools show by name.
    Enumeration,
    /// As plain Integers with their range, for masters that ignore
    /// Enumeration variables (libcosim 0.x and ecos skip them, so a
    /// selector could not be set there at all). The binary is the same:
    /// both are read and written with fmi2Get/SetInteger, and the GUID does
    /// not depend on the choice.
    Integer,
}

fn scalar_variable(v: &Variable, selectors: Selectors) -> md::ScalarVariable {
    let choices = v.choices.filter(|_| selectors == Selectors::Enumeration);
    let as_int = |x: Option<f64>| x.map(|f| f as i32);
    md::ScalarVariable {
        name: v.name.into(),
        value_reference: v.vr,
        description: Some(v.description.into()),
        causality: v.causality.name().into(),
        variability: v.variability.name().into(),
        initial: v.initial.map(|i| i.name().into()),
        real: (v.kind == Kind::Real).then(|| md::RealAttributes {
            unit: v.unit.map(Into::into),
            display_unit: v.display_unit.map(Into::into),
            min: v.min,
            max: v.max,
            nominal: v.nominal,
            start: v.start,
        }),
        integer: (v.kind == Kind::Integer && choices.is_none()).then(|| md::IntegerAttributes {
            min: as_int(v.min),
            max: as_int(v.max),
            start: as_int(v.start),
        }),
        boolean: (v.kind == Kind::Boolean).then(|| md::BooleanAttributes { start: v.start.map(|s| s != 0.0) }),
        string: (v.kind == Kind::String).then(|| md::StringAttributes { start: v.start_text.map(Into::into) }),
        enumeration: choices.map(|c| md::EnumerationAttributes {
            declared_type: c.type_name.into(),
            min: as_int(v.min),
            max: as_int(v.max),
            start: as_int(v.start),
        }),
    }
}

/// One SimpleType per enumeration the variables use, in the order of first
/// use (`check_declaration` has made sure each name means one type).
fn type_definitions(vars: &[Variable]) -> Option<md::TypeDefinitions> {
    let mut used: Vec<&'static Choices> = Vec::new();
    for c in vars.iter().filter_map(|v| v.choices) {
        if !used.iter().any(|u| u.type_name == c.type_name) {
            used.push(c);
        }
    }
    let simple = |c: &Choices| md::SimpleType {
        name: c.type_name.into(),
        description: Some(c.description.into()),
        enumeration: Some(md::EnumerationType {
            items: c.items.iter().map(|i| md::Item { name: i.name.into(), value: i.value, description: Some(i.label.into()) }).collect(),
        }),
    };
    (!used.is_empty()).then(|| md::TypeDefinitions { types: used.into_iter().map(simple).collect() })
}

/// The items of a parsed Enumeration type, kept for the life of the process.
fn choices_of(d: &md::ModelDescription, v: &md::ScalarVariable) -> Result<&'static Choices, String> {
    let e = v.enumeration.as_ref().ok_or("not an enumeration")?;
    let t = d
        .type_definitions
        .iter()
        .flat_map(|t| &t.types)
        .find(|t| t.name == e.declared_type)
        .ok_or_else(|| format!("variable `{}`: its type `{}` is not defined", v.name, e.declared_type))?;
    let items = t.enumeration.as_ref().ok_or_else(|| format!("type `{}` is not an Enumeration", t.name))?;
    let items = items
        .items
        .iter()
        .map(|i| Choice { value: i.value, name: leak(&i.name), label: leak(i.description.as_deref().unwrap_or(&i.name)) })
        .collect();
    Ok(crate::boundary::kept::keep(Choices {
        type_name: leak(&t.name),
        description: leak(t.description.as_deref().unwrap_or("")),
        items: crate::boundary::kept::keep_slice(items),
    }))
}

fn unit_definition(u: &Unit) -> md::Unit {
    md::Unit {
        name: u.name.into(),
        base: u.base.map(BaseUnit::of),
        display_units: u.display.iter().map(|d| md::DisplayUnit { name: d.name.into(), factor: d.factor, offset: d.offset }).collect(),
    }
}

/// The units the variables use, in the order of first use.
pub fn used_units(info: &ModelInfo) -> Vec<&'static Unit> {
    let mut used: Vec<&'static Unit> = Vec::new();
    for v in info.variables {
        if let Some(u) = v.unit.and_then(|n| units::find(info.units, n)) {
            if !used.iter().any(|x| x.name == u.name) {
                used.push(u);
            }
        }
    }
    used
}

/// The modelDescription of `info`, as schema types. Fails if the
/// declaration breaks a rule of the standard or of this layer.
pub fn describe(info: &ModelInfo) -> Result<md::ModelDescription, String> {
    describe_as(info, Selectors::Enumeration)
}

/// [`describe`], with the selectors declared as `selectors` says.
pub fn describe_as(info: &ModelInfo, selectors: Selectors) -> Result<md::ModelDescription, String> {
    check_declaration(info.variables, info.units)?;
    let vars = info.variables;
    let input_indices: Vec<String> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Input).map(|(i, _)| (i + 1).to_string()).collect();
    let output_deps = if info.outputs_depend_on_inputs { input_indices.join(" ") } else { String::new() };
    let unknowns = |keep: &dyn Fn(&Variable) -> bool, deps: Option<&str>| md::Unknowns {
        unknowns: vars
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .map(|(i, _)| md::Unknown { index: i + 1, dependencies: deps.map(Into::into) })
            .collect(),
    };
    Ok(md::ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_identifier.into(),
        guid: guid::guid(info),
        description: Some(info.description.into()),
        author: Some(info.author.into()),
        version: Some(env!("CARGO_PKG_VERSION").into()),
        copyright: (!info.copyright.is_empty()).then(|| info.copyright.into()),
        license: (!info.license.is_empty()).then(|| info.license.into()),
        generation_tool: Some(format!("fmi2-slave {} (Rust)", env!("CARGO_PKG_VERSION"))),
        generation_date_and_time: None,
        variable_naming_convention: Some("flat".into()),
        number_of_event_indicators: Some(0),
        co_simulation: Some(md::CoSimulation {
            model_identifier: info.model_identifier.into(),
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
        }),
        unit_definitions: Some(md::UnitDefinitions { units: used_units(info).into_iter().map(unit_definition).collect() }),
        type_definitions: if selectors == Selectors::Enumeration { type_definitions(vars) } else { None },
        log_categories: Some(md::LogCategories {
            categories: log::category_names()
                .map(|(name, description)| md::Category { name: name.into(), description: Some(description.into()) })
                .collect(),
        }),
        default_experiment: Some(md::DefaultExperiment {
            start_time: Some(info.default_start_time),
            stop_time: Some(info.default_stop_time),
            tolerance: None,
            step_size: Some(info.default_step_size),
        }),
        model_variables: md::ModelVariables { variables: vars.iter().map(|v| scalar_variable(v, selectors)).collect() },
        model_structure: md::ModelStructure {
            outputs: Some(unknowns(&|v| v.causality == Causality::Output, Some(&output_deps))),
            // Outputs and calculated parameters computed during
            // initialization (FMI 2.0 §2.2.8); they may depend on every
            // parameter and input.
            initial_unknowns: Some(unknowns(
                &|v| {
                    (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                        || v.causality == Causality::CalculatedParameter
                },
                None,
            )),
        },
    })
}

/// modelDescription.xml of `info`.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    fmi2_schema::to_xml(&describe(info)?)
}

/// Kept until the library is unloaded (see `boundary::kept`).
fn leak(s: &str) -> &'static str {
    crate::boundary::kept::keep_str(s.to_owned())
}

fn causality(name: &str) -> Result<Causality, String> {
    Ok(match name {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        other => return Err(format!("causality `{other}` is not supported")),
    })
}

fn variability(name: &str) -> Result<Variability, String> {
    Ok(match name {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => return Err(format!("variability `{other}` is not supported")),
    })
}

fn initial(name: &str) -> Result<Initial, String> {
    Ok(match name {
        "exact" => Initial::Exact,
        "approx" => Initial::Approx,
        "calculated" => Initial::Calculated,
        other => return Err(format!("initial `{other}` is not supported")),
    })
}

/// A [`ModelInfo`] from a parsed modelDescription: the interface of a model
/// that comes with its FMU. Strings are leaked (the caller keeps one info
/// per FMU for the life of the process). Round trip: `model_info(describe(i))`
/// has the GUID of `i`.
pub fn model_info(d: &md::ModelDescription) -> Result<&'static ModelInfo, String> {
    let cs = d.co_simulation.as_ref().ok_or("not a co-simulation FMU")?;
    let mut variables = Vec::new();
    for v in d.variables() {
        let mut var = match (&v.real, &v.integer, &v.boolean, &v.string) {
            (Some(_), ..) => Variable::real(v.value_reference, leak(&v.name)),
            (_, Some(_), ..) => Variable::integer(v.value_reference, leak(&v.name)),
            _ if v.enumeration.is_some() => Variable::enumeration(v.value_reference, leak(&v.name), choices_of(d, v)?),
            (_, _, Some(_), _) => Variable::boolean(v.value_reference, leak(&v.name)),
            (_, _, _, Some(s)) => Variable::string_parameter(v.value_reference, leak(&v.name), leak(s.start.as_deref().unwrap_or(""))),
            _ => return Err(format!("variable `{}` has a type this layer does not support", v.name)),
        };
        var.causality = causality(&v.causality)?;
        var.variability = variability(&v.variability)?;
        var.initial = v.initial.as_deref().map(initial).transpose()?;
        var.description = leak(v.description.as_deref().unwrap_or(""));
        if let Some(r) = &v.real {
            var.unit = r.unit.as_deref().map(leak);
            var.display_unit = r.display_unit.as_deref().map(leak);
            var.min = r.min;
            var.max = r.max;
            var.nominal = r.nominal;
            var.start = r.start;
        }
        if let Some(i) = &v.integer {
            var.min = i.min.map(f64::from);
            var.max = i.max.map(f64::from);
            var.start = i.start.map(f64::from);
        }
        if let Some(e) = &v.enumeration {
            var.min = e.min.map(f64::from).or(var.min);
            var.max = e.max.map(f64::from).or(var.max);
            var.start = e.start.map(f64::from);
        }
        if let Some(b) = &v.boolean {
            var.start = b.start.map(|b| if b { 1.0 } else { 0.0 });
        }
        variables.push(var);
    }
    let units: Vec<Unit> = d
        .unit_definitions
        .iter()
        .flat_map(|u| &u.units)
        .map(|u| Unit {
            name: leak(&u.name),
            base: u.base.map(|b| [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad]),
            display: crate::boundary::kept::keep_slice(
                u.display_units.iter().map(|x| DisplayUnit { name: leak(&x.name), factor: x.factor, offset: x.offset }).collect(),
            ),
        })
        .collect();
    let experiment = d.default_experiment.clone().unwrap_or_default();
    let info = ModelInfo {
        model_identifier: leak(&cs.model_identifier),
        description: leak(d.description.as_deref().unwrap_or("")),
        author: leak(d.author.as_deref().unwrap_or("")),
        copyright: leak(d.copyright.as_deref().unwrap_or("")),
        license: leak(d.license.as_deref().unwrap_or("")),
        variables: crate::boundary::kept::keep_slice(variables),
        units: crate::boundary::kept::keep_slice(units),
        default_start_time: experiment.start_time.unwrap_or(0.0),
        default_stop_time: experiment.stop_time.unwrap_or(1.0),
        default_step_size: experiment.step_size.unwrap_or(1e-3),
        can_interpolate_inputs: cs.can_interpolate_inputs,
        outputs_depend_on_inputs: d
            .model_structure
            .outputs
            .as_ref()
            .is_some_and(|o| o.unknowns.iter().any(|u| u.dependencies.as_deref() != Some(""))),
    };
    check_declaration(info.variables, info.units)?;
    Ok(crate::boundary::kept::keep(info))
}
